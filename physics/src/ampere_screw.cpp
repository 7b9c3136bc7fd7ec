// The paper's Ampere sum for two helices on one axis (ampere.h, ampereSumScrew).
//
// Along a single-layer helix of n elements per turn, element i + 1 is element i moved by one screw
// motion S: a turn by theta = 2 pi / n about the axis and an advance of pitch / n along it. When the
// target's elements follow the same S (the other coil of the coaxial preset: the same helix moved
// along the axis, at any helix phase), the pair term of (i + 1, j + 1) is the pair term of (i, j)
// turned by theta, since S moves both elements rigidly. So every pair with i - j = d is a turned copy
// of its first pair, (d, 0) or (0, -d), and the K(d) copies sum to (sum of R^k, k < K) times it:
// K along the axis, (e^{i K theta} - 1) / (e^{i theta} - 1) across it. Nt + Ns - 1 terms replace
// Nt Ns (15,999 instead of 64 M for the paper's D = 8,000).
#include "evmc/physics/ampere.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace evmc::physics {

namespace {

struct Screw {
    Vec3 axis;   // unit
    Vec3 centre; // a point of the axis
    double cos_t = 1, sin_t = 0, advance_m = 0;

    Vec3 turn(const Vec3& v) const // Rodrigues
    {
        return v * cos_t + cross(axis, v) * sin_t + axis * (dot(axis, v) * (1 - cos_t));
    }
    Vec3 move(const Vec3& p) const { return centre + turn(p - centre) + axis * advance_m; }
};

Vec3 mid(const Elements& e, std::size_t i, const Vec3& shift) { return Vec3{e.x[i], e.y[i], e.z[i]} + shift; }
Vec3 dl(const Elements& e, std::size_t i) { return {e.dx[i], e.dy[i], e.dz[i]}; }

// The screw that takes every element of `e` to the next, if there is one. The axis and the advance
// come from the run's shift (one period along the axis, exact from the pose), the centre from three
// midpoints a third of a period apart: from neighbouring elements (a turn of 2 pi / n between them)
// both are ill-conditioned, and at 160 per turn and D = 8,000 the sum missed by 7e-11. The shift
// comes from the pose, not from an element one period on, so a run shorter than two periods (D and
// the turns without a common factor, or one turn: the period is the whole run) has its screw too;
// `follows` checks every element against it.
std::optional<Screw> screwOf(const Elements& e, const ElementRun& run)
{
    if (e.size() < 4 || run.period < 3 || run.count < run.period || !(norm(run.shift_m) > 0)) return std::nullopt;
    const Vec3 d0 = dl(e, 0), d1 = dl(e, 1);
    const Vec3 m0 = mid(e, 0, {}), m1 = mid(e, 1, {});
    Screw s;
    const Vec3 w = normalized(run.shift_m);
    s.axis = dot(w, m1 - m0) < 0 ? -w : w;
    s.advance_m = dot(s.axis, run.shift_m) / double(run.period);
    // The turn from d0 to d1 across the axis.
    const Vec3 a = d0 - s.axis * dot(s.axis, d0), b = d1 - s.axis * dot(s.axis, d1);
    const double na = norm(a), nb = norm(b);
    if (!(na > 0 && nb > 0)) return std::nullopt;
    s.cos_t = dot(a, b) / (na * nb);
    s.sin_t = dot(s.axis, cross(a, b)) / (na * nb);
    // The axis passes through the circumcentre of the midpoints projected across it.
    auto flat = [&](const Vec3& p) { return p - s.axis * dot(s.axis, p - m0); };
    const std::size_t third = run.period / 3;
    const Vec3 p0 = flat(m0), p1 = flat(mid(e, third, {})), p2 = flat(mid(e, 2 * third, {}));
    const Vec3 u = p1 - p0, v = p2 - p0, n = cross(u, v);
    if (!(dot(n, n) > 0)) return std::nullopt;
    s.centre = p0 + cross(n, u) * (dot(v, v) / (2 * dot(n, n))) - cross(n, v) * (dot(u, u) / (2 * dot(n, n)));
    return s;
}

// Whether the screw takes every element of `e` (shifted) to the next, to rounding: one pass with the
// turn as a matrix (this check costs about as much as the sum itself).
bool follows(const Elements& e, const Vec3& shift, const Screw& s)
{
    const Vec3 bx = s.turn({1, 0, 0}), by = s.turn({0, 1, 0}), bz = s.turn({0, 0, 1});
    const Vec3 offset = s.centre - s.turn(s.centre) + s.axis * s.advance_m + shift - s.turn(shift);
    const double scale2 = dot(mid(e, 0, shift) - s.centre, mid(e, 0, shift) - s.centre) +
                          s.advance_m * s.advance_m * double(e.size()) * double(e.size());
    const double len2 = dot(dl(e, 0), dl(e, 0));
    // Whether the screw takes elements [begin, end) to their successors.
    auto holds = [&](std::size_t begin, std::size_t end) {
        double worst_p = 0, worst_d = 0;
        for (std::size_t i = begin; i < end; ++i) {
            const double x = e.x[i], y = e.y[i], z = e.z[i];
            const double px = bx.x * x + by.x * y + bz.x * z + offset.x - e.x[i + 1];
            const double py = bx.y * x + by.y * y + bz.y * z + offset.y - e.y[i + 1];
            const double pz = bx.z * x + by.z * y + bz.z * z + offset.z - e.z[i + 1];
            const double dx = bx.x * e.dx[i] + by.x * e.dy[i] + bz.x * e.dz[i] - e.dx[i + 1];
            const double dy = bx.y * e.dx[i] + by.y * e.dy[i] + bz.y * e.dz[i] - e.dy[i + 1];
            const double dz = bx.z * e.dx[i] + by.z * e.dy[i] + bz.z * e.dz[i] - e.dz[i + 1];
            worst_p = std::max(worst_p, px * px + py * py + pz * pz);
            worst_d = std::max(worst_d, dx * dx + dy * dy + dz * dz);
        }
        return worst_p <= 1e-22 * scale2 && worst_d <= 1e-22 * len2;
    };
    // A few elements first: coils that are no such pair (side by side) miss there, and are spared
    // the full pass (6 % of a side-by-side sum at 160 per turn).
    if (e.size() < 2) return true;
    const std::size_t last = e.size() - 2;
    for (std::size_t i : {std::size_t(0), last / 3, last / 2, last})
        if (!holds(i, i + 1)) return false;
    return holds(0, e.size() - 1);
}

// dl_p x (dl_q x r) / |r|^3, r from source element q to target element p.
Vec3 term(const Vec3& tp, const Vec3& tdl, const Vec3& sq, const Vec3& sdl)
{
    const Vec3 r = tp - sq;
    const double r2 = dot(r, r);
    return (sdl * dot(tdl, r) - r * dot(tdl, sdl)) / (r2 * std::sqrt(r2));
}

} // namespace

std::optional<Vec3> ampereSumScrew(const Discretization& target, const Discretization& source,
                                   const Vec3& target_shift_m)
{
    if (target.runs.size() != 1 || source.runs.size() != 1) return std::nullopt;
    const Elements& t = target.elements;
    const Elements& s = source.elements;
    const auto screw = screwOf(s, source.runs[0]);
    // The target first: a side-by-side coil misses at its first probes, while the source, which
    // gave the screw, always takes the full pass.
    if (!screw || !follows(t, target_shift_m, *screw) || !follows(s, {}, *screw)) return std::nullopt;
    const long nt = long(t.size()), ns = long(s.size());
    // The run repeats after P elements, which make a whole number T of turns: e^{i k theta} depends
    // on k mod P only, with theta = 2 pi T / P exactly. One table of P turns.
    const long period = long(source.runs[0].period);
    const double measured = std::atan2(screw->sin_t, screw->cos_t);
    const double turns = std::round(measured * double(period) / (2 * kPi));
    const double theta = 2 * kPi * turns / double(period);
    if (period < 2 || std::fabs(theta - measured) > 1e-9 || std::fabs(std::remainder(turns, double(period))) < 0.5)
        return std::nullopt; // not a whole-turn period, or no turn at all
    std::vector<double> cos_k(static_cast<std::size_t>(period)), sin_k(static_cast<std::size_t>(period));
    for (long k = 0; k < period; ++k) {
        cos_k[std::size_t(k)] = std::cos(double(k) * theta);
        sin_k[std::size_t(k)] = std::sin(double(k) * theta);
    }
    // sum_k R^k v for k < K: along the axis K v_a; across it the geometric series of the turn,
    // (e^{i K theta} - 1) / (e^{i theta} - 1) as a complex factor in the plane (v_perp, w x v_perp).
    const double den_re = std::cos(theta) - 1, den_im = std::sin(theta), den = den_re * den_re + den_im * den_im;
    auto copies = [&](const Vec3& v, long k) {
        const Vec3& w = screw->axis;
        const Vec3 along = w * dot(w, v), across = v - along;
        const double num_re = cos_k[std::size_t(k % period)] - 1, num_im = sin_k[std::size_t(k % period)];
        const double re = (num_re * den_re + num_im * den_im) / den, im = (num_im * den_re - num_re * den_im) / den;
        return along * double(k) + across * re + cross(w, across) * im;
    };
    Vec3 total;
    for (long d = -(ns - 1); d <= nt - 1; ++d) {
        const long i = d > 0 ? d : 0, j = d > 0 ? 0 : -d;
        const long k = std::min(nt - i, ns - j);
        total += copies(term(mid(t, std::size_t(i), target_shift_m), dl(t, std::size_t(i)), mid(s, std::size_t(j), {}),
                             dl(s, std::size_t(j))),
                        k);
    }
    return total;
}

} // namespace evmc::physics
