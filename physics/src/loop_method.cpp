#include "evmc/physics/loop_method.h"

#include "evmc/physics/loop_force.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>
#include <vector>

namespace evmc::physics {

namespace {

struct Turn {
    double axial_m;
    double radius_m;
};

std::vector<std::vector<Turn>> layersOf(const CoilSpec& coil)
{
    const CoilDerived d = derive(coil);
    std::vector<std::vector<Turn>> out(static_cast<std::size_t>(d.layers));
    for (int k = 0; k < d.layers; ++k) {
        const int n = d.turnsInLayer(k);
        const double half = 0.5 * n * d.pitch_m;
        for (int j = 0; j < n; ++j) out[k].push_back({-half + (j + 0.5) * d.pitch_m, d.layerRadius_m(k)});
    }
    return out;
}

// Runs f(i) for i in [0, n) on `threads` threads, each summing into its own Vec3.
template <class F> Vec3 parallelSum(long n, int threads, F f)
{
    int t = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    t = int(std::min<long>(t, std::max(1L, n / 8)));
    std::vector<Vec3> partial(static_cast<std::size_t>(t));
    std::atomic<long> next{0};
    auto work = [&](int id) {
        // Dynamic chunks: near pairs need many more quadrature points than far ones.
        for (long begin; (begin = next.fetch_add(16)) < n;)
            for (long i = begin; i < std::min(n, begin + 16); ++i) partial[id] += f(i);
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < t; ++i) pool.emplace_back(work, i);
    work(0);
    for (auto& th : pool) th.join();
    Vec3 total;
    for (const auto& p : partial) total += p;
    return total;
}

// Force on loop j of stack 2 from loop i of stack 1 for m = j - i from -(n1 - 1) to n2 - 1 (index
// m + n1 - 1), both stacks on parallel axes pointing the same way at one pitch. The mirror through
// the plane of loop 1 maps axial offset s to -s (same lateral force, opposite axial force), so
// each |offset| is evaluated once.
std::vector<Vec3> differenceForces(const LoopStack& s1, const CoilPose& pose1, double current1_A, const LoopStack& s2,
                                   const CoilPose& pose2, double current2_A, const LoopOptions& o, long* evaluated)
{
    const Vec3 a1 = pose1.axis;
    const Vec3 rel = pose2.center - pose1.center;
    const double rel_axial = dot(rel, a1);
    const Vec3 lateral = rel - a1 * rel_axial;
    const long n1 = s1.count, n2 = s2.count;
    struct Unique {
        double offset;
        Vec3 force;
    };
    std::vector<Unique> unique;
    std::map<double, std::size_t> index;
    std::vector<std::pair<std::size_t, double>> of_m(std::size_t(n1 + n2 - 1)); // (unique index, sign of offset)
    for (long m = -(n1 - 1); m <= n2 - 1; ++m) {
        const double s = rel_axial + s2.first_axial_m - s1.first_axial_m + s1.pitch_m * double(m);
        auto [it, inserted] = index.emplace(std::fabs(s), unique.size());
        if (inserted) unique.push_back({std::fabs(s), {}});
        of_m[std::size_t(m + n1 - 1)] = {it->second, s < 0 ? -1.0 : 1.0};
    }
    *evaluated += long(unique.size());
    parallelSum(long(unique.size()), o.threads, [&](long i) {
        Unique& u = unique[std::size_t(i)];
        const Loop src{{0, 0, 0}, a1, s1.radius_m, current1_A};
        const Loop tgt{lateral + a1 * u.offset, a1, s2.radius_m, current2_A};
        u.force = loopPairForce(src, tgt, o.rel_tol);
        return Vec3{};
    });
    std::vector<Vec3> out(of_m.size());
    for (std::size_t k = 0; k < of_m.size(); ++k) {
        out[k] = unique[of_m[k].first].force;
        if (of_m[k].second < 0) out[k] -= a1 * (2 * dot(out[k], a1));
    }
    return out;
}

// Every stack of coil 1 against every stack of coil 2; a stack's loops are evenly spaced by its pitch.
LoopResult loopsOnly(const std::vector<std::vector<Turn>>& l1, double pitch1_m, const CoilPose& pose1,
                     const std::vector<std::vector<Turn>>& l2, double pitch2_m, const CoilPose& pose2,
                     double current1_A, double current2_A, const LoopOptions& o)
{
    LoopResult out;
    const Vec3 a1 = pose1.axis, a2 = pose2.axis;
    auto loopAt = [](const CoilPose& pose, const Turn& t, double current) {
        return Loop{pose.center + pose.axis * t.axial_m, pose.axis, t.radius_m, current};
    };

    const bool same_axis = norm(a1 - a2) < 1e-12;
    const bool symmetric = o.use_symmetry && same_axis && std::fabs(pitch1_m - pitch2_m) <= 1e-12 * pitch1_m;
    if (!symmetric) {
        // Every turn pair.
        struct Pair {
            const Turn* t1;
            const Turn* t2;
        };
        std::vector<Pair> pairs;
        for (const auto& layer1 : l1)
            for (const auto& layer2 : l2)
                for (const auto& t1 : layer1)
                    for (const auto& t2 : layer2) pairs.push_back({&t1, &t2});
        out.loop_pairs_evaluated = long(pairs.size());
        out.force_on_2_N = parallelSum(long(pairs.size()), o.threads, [&](long i) {
            return loopPairForce(loopAt(pose1, *pairs[i].t1, current1_A), loopAt(pose2, *pairs[i].t2, current2_A),
                                 o.rel_tol);
        });
        return out;
    }

    // Turn j of layer L2 and turn i of layer L1 sit p (j - i) + (c2 - c1) apart along the axis, so
    // the pair force depends on m = j - i alone; it occurs overlap(m) times.
    Vec3 total;
    for (const auto& layer1 : l1)
        for (const auto& layer2 : l2) {
            if (layer1.empty() || layer2.empty()) continue; // a coil's last layers can hold no turns
            const long n1 = long(layer1.size()), n2 = long(layer2.size());
            const std::vector<Vec3> f =
                differenceForces({layer1.front().radius_m, layer1.front().axial_m, pitch1_m, int(n1)}, pose1,
                                 current1_A, {layer2.front().radius_m, layer2.front().axial_m, pitch1_m, int(n2)},
                                 pose2, current2_A, o, &out.loop_pairs_evaluated);
            for (long m = -(n1 - 1); m <= n2 - 1; ++m) {
                const long count = std::min(n1, n2 - m) - std::max(0L, -m);
                if (count > 0) total += f[std::size_t(m + n1 - 1)] * double(count);
            }
        }
    out.force_on_2_N = total;
    return out;
}

// Grassmann force on a straight target segment from a straight source segment (points a + t u,
// t in [0, la] and b + s v, s in [0, lb]), per unit current product and mu0 / (4 pi).
Vec3 segmentForce(const Vec3& a, const Vec3& u, double la, const Vec3& b, const Vec3& v, double lb)
{
    if (norm(cross(u, v)) < 1e-12 && la > 0 && lb > 0) {
        // Parallel: only -r_perp / r^3 survives; its double integral is closed form.
        const Vec3 rel = b - a;
        const double along = dot(rel, u);
        const Vec3 perp = rel - u * along; // from source line to target line
        const double d = norm(perp);
        // On one line (end to end): r is parallel to both elements, so no force at all.
        if (d < 1e-12 * (la + lb)) return {};
        const double sign = dot(u, v) > 0 ? 1.0 : -1.0;
        // Target occupies [along, along + sign lb] on the source's axis coordinate.
        double t0 = along, t1 = along + sign * lb;
        if (t1 < t0) std::swap(t0, t1);
        auto S = [&](double x) { return std::sqrt(d * d + x * x); };
        const double integral = (-S(t1 - la) + S(t1) + S(t0 - la) - S(t0)) / d;
        return perp * (-sign * integral / d);
    }
    // Any other angle: 8 Gauss-Legendre panels of 8 points per segment (the axes of
    // non-overlapping coils stay well apart, so the integrand is smooth).
    static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                 0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
    static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    Vec3 f;
    const int panels = 8;
    for (int i = 0; i < panels * 8; ++i) {
        const double ti = la * ((i / 8) + 0.5 + 0.5 * x8[i % 8]) / panels, wi = la * 0.5 * w8[i % 8] / panels;
        for (int j = 0; j < panels * 8; ++j) {
            const double sj = lb * ((j / 8) + 0.5 + 0.5 * x8[j % 8]) / panels, wj = lb * 0.5 * w8[j % 8] / panels;
            const Vec3 r = (b + v * sj) - (a + u * ti); // from source point to target point
            const double rn = norm(r);
            f += cross(v, cross(u, r)) * (wi * wj / (rn * rn * rn));
        }
    }
    return f;
}

// A helix layer's net axial current, as a line on the coil axis over the layer's length (the
// external field of a uniform axial current sheet), with the sign of its axial advance.
struct AxialLine {
    double start_m;
    double length_m;
    double sign;
};
std::vector<AxialLine> axialLines(const CoilSpec& coil)
{
    const CoilDerived d = derive(coil);
    std::vector<AxialLine> out;
    for (int k = 0; k < d.layers; ++k) {
        const double len = d.turnsInLayer(k) * d.pitch_m;
        out.push_back({-0.5 * len, len, k % 2 == 0 ? 1.0 : -1.0});
    }
    return out;
}

} // namespace

LoopResult loopStacksForce(const std::vector<LoopStack>& coil1, const CoilPose& pose1, double current1_A,
                           const std::vector<LoopStack>& coil2, const CoilPose& pose2, double current2_A,
                           const LoopOptions& o)
{
    auto turns = [](const std::vector<LoopStack>& stacks) {
        std::vector<std::vector<Turn>> out;
        for (const LoopStack& s : stacks) {
            out.emplace_back();
            for (int j = 0; j < s.count; ++j) out.back().push_back({s.first_axial_m + j * s.pitch_m, s.radius_m});
        }
        return out;
    };
    // The index-difference shortcut needs one pitch for every stack.
    double p1 = coil1.empty() ? 0 : coil1.front().pitch_m, p2 = coil2.empty() ? 0 : coil2.front().pitch_m;
    for (const LoopStack& s : coil1)
        if (s.pitch_m != p1) p1 = -1;
    for (const LoopStack& s : coil2)
        if (s.pitch_m != p2) p2 = -2;
    LoopOptions lo = o;
    if (p1 <= 0 || p2 <= 0) lo.use_symmetry = false;
    return loopsOnly(turns(coil1), p1, pose1, turns(coil2), p2, pose2, current1_A, current2_A, lo);
}

std::vector<Vec3> loopStackGroupForces(const LoopStack& s1, const CoilPose& pose1, const std::vector<int>& g1,
                                       int groups1, const LoopStack& s2, const CoilPose& pose2,
                                       const std::vector<int>& g2, int groups2, const LoopOptions& o)
{
    std::vector<Vec3> out(std::size_t(groups1) * std::size_t(groups2));
    const long n1 = s1.count, n2 = s2.count;
    const bool same_axis = norm(pose1.axis - pose2.axis) < 1e-12;
    if (o.use_symmetry && same_axis && std::fabs(s1.pitch_m - s2.pitch_m) <= 1e-12 * s1.pitch_m) {
        long evaluated = 0;
        const std::vector<Vec3> f = differenceForces(s1, pose1, 1.0, s2, pose2, 1.0, o, &evaluated);
        for (long i = 0; i < n1; ++i)
            for (long j = 0; j < n2; ++j)
                out[std::size_t(g1[std::size_t(i)]) * std::size_t(groups2) + std::size_t(g2[std::size_t(j)])] +=
                    f[std::size_t(j - i + n1 - 1)];
        return out;
    }
    std::vector<Vec3> pair(std::size_t(n1 * n2));
    parallelSum(n1 * n2, o.threads, [&](long k) {
        const long i = k / n2, j = k % n2;
        const Loop a{pose1.center + pose1.axis * (s1.first_axial_m + double(i) * s1.pitch_m), pose1.axis, s1.radius_m,
                     1.0};
        const Loop b{pose2.center + pose2.axis * (s2.first_axial_m + double(j) * s2.pitch_m), pose2.axis, s2.radius_m,
                     1.0};
        pair[std::size_t(k)] = loopPairForce(a, b, o.rel_tol);
        return Vec3{};
    });
    for (long k = 0; k < n1 * n2; ++k)
        out[std::size_t(g1[std::size_t(k / n2)]) * std::size_t(groups2) + std::size_t(g2[std::size_t(k % n2)])] +=
            pair[std::size_t(k)];
    return out;
}

LoopResult loopMethodForce(const PairGeometry& pair, const LoopOptions& o)
{
    LoopResult out = loopsOnly(layersOf(pair.coil1), derive(pair.coil1).pitch_m, pair.pose1, layersOf(pair.coil2),
                               derive(pair.coil2).pitch_m, pair.pose2, pair.current1_A, pair.current2_A, o);
    if (!o.include_axial_current) return out;
    for (const AxialLine& s : axialLines(pair.coil1))
        for (const AxialLine& t : axialLines(pair.coil2)) {
            // Both lines run along their coil's axis in the direction of advance.
            const Vec3 u = pair.pose1.axis * s.sign, v = pair.pose2.axis * t.sign;
            const Vec3 a = pair.pose1.center + pair.pose1.axis * (s.sign > 0 ? s.start_m : -s.start_m);
            const Vec3 b = pair.pose2.center + pair.pose2.axis * (t.sign > 0 ? t.start_m : -t.start_m);
            out.force_on_2_N += segmentForce(a, u, s.length_m, b, v, t.length_m) *
                                (kMu0 / (4 * kPi) * pair.current1_A * pair.current2_A);
        }
    return out;
}

} // namespace evmc::physics
