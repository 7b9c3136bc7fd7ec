#include "evmc/physics/core_model.h"

#include "evmc/physics/loop_force.h"
#include "evmc/physics/solenoid_field.h"
#include "evmc/physics/vec3.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace evmc::physics {

double demagnetizingFactor(double m)
{
    if (!(m > 1.0000001)) return 1.0 / 3.0;
    const double s = std::sqrt(m * m - 1);
    return (m * std::log(m + s) / s - 1) / (m * m - 1);
}

double apparentPermeability(double mu_i, double n) { return mu_i / (1 + n * (mu_i - 1)); }

double FerriteCurve::saturation_A_m() const
{
    // Ms tanh(chi H_ref / Ms) grows with Ms towards chi H_ref: bisection between M_ref and the
    // largest Ms that is still meaningful.
    const double chi = mu_initial - 1, m_ref = b_ref_T / kMu0 - h_ref_A_m;
    if (!(m_ref > 0) || !(chi * h_ref_A_m > m_ref))
        return std::max(m_ref, 1.0); // never linear enough: treat B_ref as saturation
    double lo = m_ref, hi = 1e3 * m_ref;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (mid * std::tanh(chi * h_ref_A_m / mid) < m_ref ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double FerriteCurve::magnetization_A_m(double h) const
{
    const double ms = saturation_A_m();
    return ms * std::tanh((mu_initial - 1) * h / ms);
}

FerriteCurve ferriteOf(const CoilSpec& spec)
{
    FerriteCurve f;
    f.mu_initial = spec.core_mu_initial;
    f.b_ref_T = spec.core_saturation_T;
    return f;
}

CoilSpec realWinding(const CoilSpec& spec)
{
    if (spec.layers > 1 || spec.pitch_m > 0) return spec;
    CoilSpec s = spec;
    const CoilDerived d = derive(spec);
    const int fit = std::max(1, int(std::floor(d.winding_length_m / d.wire_outer_diameter_m * (1 + 1e-12))));
    s.layers = std::min(s.turns, (s.turns + fit - 1) / fit);
    return s; // pitch: the winding length over the turns of a full layer (derive())
}

namespace {

// Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kX4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kW4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
constexpr double kX6[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                           0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
constexpr double kW6[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                           0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

struct VolumePoint {
    double rho, phi, z, weight; // weights sum to 1 (a volume average)
};

// Points over a cylinder of radius r from z0 to z1 on its axis: axial composite Gauss (panels of
// about a third of the radius, where the end fields change, at least min_panels), radial Gauss in
// rho^2 (equal areas), `angles` equally spaced angles (1 for an axisymmetric integrand).
std::vector<VolumePoint> slicePoints(double r, double z0, double z1, int angles, int min_panels)
{
    const double l = z1 - z0;
    const int panels = std::clamp(int(std::ceil(l / (0.35 * r))), min_panels, 400);
    std::vector<VolumePoint> out;
    out.reserve(std::size_t(panels) * 4 * 6 * std::size_t(angles));
    for (int p = 0; p < panels; ++p)
        for (int i = 0; i < 4; ++i) {
            const double z = z0 + l * (p + 0.5 + 0.5 * kX4[i]) / panels, wz = 0.5 * kW4[i] / panels;
            for (int j = 0; j < 6; ++j) {
                const double u = 0.5 + 0.5 * kX6[j], wr = 0.5 * kW6[j];
                for (int a = 0; a < angles; ++a)
                    out.push_back({r * std::sqrt(u), 2 * kPi * (a + 0.5) / angles, z, wz * wr / angles});
            }
        }
    return out;
}

std::vector<VolumePoint> rodPoints(double r, double l, int angles)
{
    return slicePoints(r, -0.5 * l, 0.5 * l, angles, 8);
}

struct Sheet {
    double radius_m, half_length_m, current_A_m; // centred on its coil's centre
};

std::vector<Sheet> windingSheets(const CoilSpec& winding, double per_A)
{
    const CoilDerived d = derive(winding);
    std::vector<Sheet> out;
    for (int k = 0; k < d.layers; ++k)
        out.push_back({d.layerRadius_m(k), 0.5 * d.turnsInLayer(k) * d.pitch_m, per_A / d.pitch_m});
    return out;
}

// Axial field (H = B / mu0 along `axis`) of the sheets of a coil at `pose`, averaged over the points
// (given in the frame of a rod at `rod`).
double averageH(const std::vector<Sheet>& sheets, const CoilPose& pose, const CoilPose& rod,
                const std::vector<VolumePoint>& points)
{
    const Vec3 u = rod.reference, v = cross(rod.axis, rod.reference);
    double sum = 0;
    for (const VolumePoint& p : points) {
        const Vec3 x = rod.center + u * (p.rho * std::cos(p.phi)) + v * (p.rho * std::sin(p.phi)) + rod.axis * p.z;
        const Vec3 q = x - pose.center;
        const double z = dot(q, pose.axis);
        const Vec3 radial = q - pose.axis * z;
        const double rho = norm(radial);
        Vec3 b;
        for (const Sheet& s : sheets) {
            const SheetField f = sheetField(s.radius_m, s.half_length_m, s.current_A_m, rho, z);
            b += pose.axis * f.b_z_T;
            if (rho > 0) b += radial * (f.b_rho_T / rho);
        }
        sum += p.weight * dot(b, rod.axis);
    }
    return sum / kMu0;
}

std::vector<LoopStack> windingStacks(const CoilSpec& winding)
{
    const CoilDerived d = derive(winding);
    std::vector<LoopStack> out;
    for (int k = 0; k < d.layers; ++k) {
        const int n = d.turnsInLayer(k);
        out.push_back({d.layerRadius_m(k), -0.5 * n * d.pitch_m + 0.5 * d.pitch_m, d.pitch_m, n});
    }
    return out;
}

// The rod's sheet cut into loops at the winding's pitch (so every stack shares one pitch); each
// loop carries M times its share of the length.
LoopStack rodStack(const CoilSpec& winding, double* loop_length_m)
{
    const CoilDerived d = derive(winding);
    const int n = std::max(1, int(std::lround(winding.core_length_m / d.pitch_m)));
    const double pitch = winding.core_length_m / n;
    *loop_length_m = pitch;
    return {winding.core_radius_m, -0.5 * winding.core_length_m + 0.5 * pitch, pitch, n};
}

// tau(u) = integral from 0 to u of t(v), t the axial H averaged over the cross-section of a rod from one
// end term (sheetEnd, 1 A/m) of a parallel sheet of radius a at lateral distance d, v along the axis
// from that end; tabulated at u = k h for k = 0 .. count by 4-point Gauss per step. t is odd, tau even.
std::vector<double> endTermIntegral(double rod_radius_m, double a, double d, double h, int count)
{
    std::vector<std::pair<double, double>> section; // (rho from the sheet's axis, weight)
    const int angles = 16;
    for (int j = 0; j < 6; ++j)
        for (int k = 0; k < angles / 2; ++k) {
            // Half the circle: the mirror through the plane of both axes.
            const double rho = rod_radius_m * std::sqrt(0.5 + 0.5 * kX6[j]), phi = 2 * kPi * (k + 0.5) / angles;
            section.push_back({std::hypot(d + rho * std::cos(phi), rho * std::sin(phi)), kW6[j] / angles});
        }
    std::vector<double> tau(std::size_t(count) + 1, 0.0);
    for (int k = 0; k < count; ++k) {
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            const double v = h * (k + 0.5 + 0.5 * kX4[i]);
            double t = 0;
            for (const auto& [rho, w] : section) t += w * sheetEnd(a, 1.0, rho, v).b_z_T;
            sum += 0.5 * h * kW4[i] * t / kMu0;
        }
        tau[std::size_t(k) + 1] = tau[std::size_t(k)] + sum;
    }
    return tau;
}

} // namespace

double cylinderDemagnetizingFactor(double r, double l)
{
    const std::vector<Sheet> own{{r, 0.5 * l, 1.0}};
    return 1 - averageH(own, {}, {}, rodPoints(r, l, 1));
}

double cylinderDemagnetizingFactorClosedForm(double r, double l)
{
    if (!(l > 0)) return 1;
    const double d = 2 * r, k = d / std::hypot(d, l), kp = l / std::hypot(d, l);
    const EllipticKE ke = ellipticKE(k);
    return 1 - 4 / (3 * kPi * kp) * (kp * kp / (k * k) * (ke.K - ke.E) + ke.E - k);
}

double coaxialDemagnetizingFactor(double r, double a0, double a1, double b0, double b1)
{
    auto f = [r](double x) {
        x = std::fabs(x);
        return x * cylinderDemagnetizingFactorClosedForm(r, x);
    };
    return (f(a1 - b0) + f(a0 - b1) - f(a1 - b1) - f(a0 - b0)) / (2 * (a1 - a0));
}

namespace {

// U''_pq(t) over mu0's role: the mutual inductance of coaxial loops of radii p, q at distance t, per mu0.
double loopMutualPerMu0(double p, double q, double t)
{
    const double k = std::sqrt(4 * p * q / ((p + q) * (p + q) + t * t));
    const EllipticKE ke = ellipticKE(k);
    return std::sqrt(p * q) * ((2 / k - k) * ke.K - (2 / k) * ke.E);
}

constexpr double kX10[10] = {-0.9739065285171717, -0.8650633666889845, -0.6794095682990244, -0.4333953941292472,
                             -0.1488743389816312, 0.1488743389816312,  0.4333953941292472,  0.6794095682990244,
                             0.8650633666889845,  0.9739065285171717};
constexpr double kW10[10] = {0.0666713443086881, 0.1494513491505806, 0.2190863625159820, 0.2692667193099963,
                             0.2955242247147529, 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                             0.1494513491505806, 0.0666713443086881};

struct Moments {
    double m0 = 0, m1 = 0; // integrals of m and of t m
};

Moments gauss10(double p, double q, double t0, double t1)
{
    Moments out;
    for (int i = 0; i < 10; ++i) {
        const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * kX10[i], w = 0.5 * (t1 - t0) * kW10[i];
        const double m = loopMutualPerMu0(p, q, t);
        out.m0 += w * m;
        out.m1 += w * t * m;
    }
    return out;
}

// Adaptive: halves until the two halves agree with the whole to `tol` (absolute, in m0, per piece:
// m is smooth for p != q, so a few halvings near t = 0, where it peaks within |p - q|, suffice).
Moments adaptiveMoments(double p, double q, double t0, double t1, const Moments& whole, double tol, int depth)
{
    const double mid = 0.5 * (t0 + t1);
    const Moments a = gauss10(p, q, t0, mid), b = gauss10(p, q, mid, t1);
    Moments sum{a.m0 + b.m0, a.m1 + b.m1};
    if (depth >= 24 || std::fabs(sum.m0 - whole.m0) <= tol) return sum;
    const Moments l = adaptiveMoments(p, q, t0, mid, a, tol, depth + 1);
    const Moments r = adaptiveMoments(p, q, mid, t1, b, tol, depth + 1);
    return {l.m0 + r.m0, l.m1 + r.m1};
}

} // namespace

std::vector<double> coaxialDiscPotentialTable(double p, double q, double h, int count)
{
    std::vector<double> g(std::size_t(std::max(count, 0)) + 1, 0.0);
    if (!(p > 0) || !(q > 0)) return g; // a disc of no area
    if (p == q) {
        for (int k = 1; k <= count; ++k)
            g[std::size_t(k)] = -0.5 * kPi * p * p * (k * h) * cylinderDemagnetizingFactorClosedForm(p, k * h);
        return g;
    }
    const double lo = std::min(p, q), scale = 0.5 * kPi * lo * lo; // the integral of m over [0, infinity)
    Moments acc;
    for (int k = 1; k <= count; ++k) {
        const double t0 = (k - 1) * h, t1 = k * h;
        const Moments step = adaptiveMoments(p, q, t0, t1, gauss10(p, q, t0, t1), 1e-15 * scale, 0);
        acc.m0 += step.m0;
        acc.m1 += step.m1;
        g[std::size_t(k)] = -scale * t1 + t1 * acc.m0 - acc.m1;
    }
    return g;
}

double coaxialDiscPotential(double p, double q, double x)
{
    x = std::fabs(x);
    if (x == 0) return 0;
    return coaxialDiscPotentialTable(p, q, x, 1)[1];
}

double coaxialAnnuliDemagnetizingFactor(double p0, double p1, double a0, double a1, double q0, double q1, double b0,
                                        double b1)
{
    auto w = [&](double x) {
        return coaxialDiscPotential(p1, q1, x) - coaxialDiscPotential(p1, q0, x) - coaxialDiscPotential(p0, q1, x) +
               coaxialDiscPotential(p0, q0, x);
    };
    return (w(a1 - b1) - w(a1 - b0) - w(a0 - b1) + w(a0 - b0)) / (kPi * (p1 * p1 - p0 * p0) * (a1 - a0));
}

std::vector<int> gradedSliceCuts(int loops, int slices)
{
    slices = std::clamp(slices, 1, std::max(1, loops));
    std::vector<int> cuts(std::size_t(slices) + 1);
    cuts.back() = loops;
    // The first half, mirrored: symmetric cuts, except for an odd number of loops in an even number
    // of slices (the middle cut then lies half a loop off centre).
    for (int k = 1; 2 * k < slices; ++k) {
        const int c = int(std::lround(0.5 * loops * (1 - std::cos(kPi * k / slices))));
        // At least one loop per slice, and room for the slices still to come.
        cuts[std::size_t(k)] = std::clamp(c, cuts[std::size_t(k) - 1] + 1, loops - (slices - k));
        cuts[std::size_t(slices - k)] = loops - cuts[std::size_t(k)];
    }
    if (slices % 2 == 0) {
        const int k = slices / 2;
        cuts[std::size_t(k)] =
            std::clamp(int(std::lround(0.5 * loops)), cuts[std::size_t(k) - 1] + 1, cuts[std::size_t(k) + 1] - 1);
    }
    return cuts;
}

double windingFieldOnRod_A_m_per_A(const CoilSpec& winding)
{
    return averageH(windingSheets(winding, 1.0), {}, {}, rodPoints(winding.core_radius_m, winding.core_length_m, 1));
}

PhysicalCore::PhysicalCore(const CoilSpec& spec)
{
    demagnetizing_factor = cylinderDemagnetizingFactor(spec.core_radius_m, spec.core_length_m);
    apparent_mu = apparentPermeability(spec.core_mu_initial, demagnetizing_factor);
    saturation_A_m = ferriteOf(spec).saturation_A_m();
}

MagnetizedCorePair::MagnetizedCorePair(const CoilSpec& spec, Arrangement arrangement, double gap_m,
                                       const LoopOptions& loops, int slices)
    : winding(realWinding(spec)), pair(makePair(arrangement, realWinding(spec), gap_m, 1.0)), ferrite(ferriteOf(spec))
{
    const double r = winding.core_radius_m, l = winding.core_length_m;
    const std::vector<Sheet> wind = windingSheets(winding, 1.0);
    saturation_A_m_ = ferrite.saturation_A_m();
    double loop_length = 0;
    const LoopStack rs = rodStack(winding, &loop_length);
    const std::vector<int> cuts = gradedSliceCuts(rs.count, slices);
    const int n = int(cuts.size()) - 1;
    const auto sn = std::size_t(n);
    for (int c : cuts) slice_cuts_m.push_back(-0.5 * l + c * loop_length);
    // Rod 2's slice j carries rod 1's slice partner(j): the half-turn about the line midway between
    // the axes (side by side) keeps z, the mirror midway between the rods (end to end) reverses it.
    const bool coaxial = arrangement == Arrangement::Coaxial;
    auto partner = [&](int j) { return coaxial ? n - 1 - j : j; };
    const Vec3 offset = pair.pose2.center - pair.pose1.center;
    const double axial = dot(offset, pair.pose1.axis), lateral = norm(offset - pair.pose1.axis * axial);

    slice_weight.resize(sn);
    slice_h_per_A.resize(sn);
    slice_coupling.assign(sn * sn, 0.0);
    std::vector<double> h_own(sn), h_other(sn);
    for (int i = 0; i < n; ++i) {
        const double z0 = slice_cuts_m[std::size_t(i)], z1 = slice_cuts_m[std::size_t(i) + 1];
        slice_weight[std::size_t(i)] = (z1 - z0) / l;
        const int min_panels = n == 1 ? 8 : 2;
        h_own[std::size_t(i)] = averageH(wind, pair.pose1, pair.pose1, slicePoints(r, z0, z1, 1, min_panels));
        h_other[std::size_t(i)] =
            averageH(wind, pair.pose2, pair.pose1, slicePoints(r, z0, z1, lateral > 0 ? 16 : 1, min_panels));
        slice_h_per_A[std::size_t(i)] = h_own[std::size_t(i)] + h_other[std::size_t(i)];
    }
    // The other rod's slice j on slice i: end to end both are coaxial segments of one radius
    // (coaxialDemagnetizingFactor); side by side the four end terms' integrals over slice i.
    std::vector<double> tau;
    if (!coaxial) tau = endTermIntegral(r, r, lateral, loop_length, rs.count);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double a0 = slice_cuts_m[std::size_t(i)], a1 = slice_cuts_m[std::size_t(i) + 1];
            const double b0 = slice_cuts_m[std::size_t(j)], b1 = slice_cuts_m[std::size_t(j) + 1];
            double other = 0;
            const int pj = partner(j);
            if (coaxial) {
                other = -coaxialDemagnetizingFactor(r, a0, a1, axial + b0, axial + b1);
            } else {
                auto t = [&](int ka, int kb) { return tau[std::size_t(std::abs(ka - kb))]; };
                const int ia0 = cuts[std::size_t(i)], ia1 = cuts[std::size_t(i) + 1];
                const int jb0 = cuts[std::size_t(j)], jb1 = cuts[std::size_t(j) + 1];
                other = (t(ia1, jb0) - t(ia0, jb0) - t(ia1, jb1) + t(ia0, jb1)) / (a1 - a0);
            }
            slice_coupling[std::size_t(i) * sn + std::size_t(j)] -= coaxialDemagnetizingFactor(r, a0, a1, b0, b1);
            slice_coupling[std::size_t(i) * sn + std::size_t(pj)] += other;
            h_other_rod_per_M += slice_weight[std::size_t(i)] * other;
        }
    demagnetizing_factor = coaxialDemagnetizingFactor(r, -0.5 * l, 0.5 * l, -0.5 * l, 0.5 * l);
    for (int i = 0; i < n; ++i) {
        h_own_per_A += slice_weight[std::size_t(i)] * h_own[std::size_t(i)];
        h_other_winding_per_A += slice_weight[std::size_t(i)] * h_other[std::size_t(i)];
    }

    LoopOptions lo = loops;
    f_ww_N = loopMethodForce(pair, lo).force_on_2_N;
    lo.include_axial_current = false;
    std::vector<int> group(std::size_t(rs.count));
    for (int i = 0; i < n; ++i)
        for (int c = cuts[std::size_t(i)]; c < cuts[std::size_t(i) + 1]; ++c) group[std::size_t(c)] = i;
    slice_f_ws_N.assign(sn, {});
    for (const LoopStack& w : windingStacks(winding)) {
        const std::vector<int> one(std::size_t(w.count), 0);
        // Winding 1 on rod 2's slice j (which carries rod 1's partner(j)), and rod 1's slice i on winding 2.
        const std::vector<Vec3> on_rod = loopStackGroupForces(w, pair.pose1, one, 1, rs, pair.pose2, group, n, lo);
        const std::vector<Vec3> from_rod = loopStackGroupForces(rs, pair.pose1, group, n, w, pair.pose2, one, 1, lo);
        for (int i = 0; i < n; ++i) slice_f_ws_N[std::size_t(partner(i))] += on_rod[std::size_t(i)] * loop_length;
        for (int i = 0; i < n; ++i) slice_f_ws_N[std::size_t(i)] += from_rod[std::size_t(i)] * loop_length;
    }
    const std::vector<Vec3> ss = loopStackGroupForces(rs, pair.pose1, group, n, rs, pair.pose2, group, n, lo);
    slice_f_ss_N.assign(sn * sn, {});
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            slice_f_ss_N[std::size_t(i) * sn + std::size_t(partner(j))] +=
                ss[std::size_t(i) * sn + std::size_t(j)] * (loop_length * loop_length);
    for (const Vec3& f : slice_f_ws_N) f_ws_N += f;
    for (const Vec3& f : slice_f_ss_N) f_ss_N += f;
}

std::vector<double> MagnetizedCorePair::sliceMagnetizations_A_m(double current_A,
                                                                const std::vector<double>* start) const
{
    const double ms = saturation_A_m_, chi = ferrite.mu_initial - 1;
    const int n = slices();
    const auto sn = std::size_t(n);
    if (!(chi > 0)) return std::vector<double>(sn, 0.0);                // no core (mu_i = 1): nothing to magnetize
    Eigen::Map<const Eigen::MatrixXd> c_t(slice_coupling.data(), n, n); // column-major view: the transpose
    const Eigen::MatrixXd c = c_t.transpose();
    Eigen::VectorXd drive(n);
    for (int i = 0; i < n; ++i) drive[i] = current_A * slice_h_per_A[std::size_t(i)];
    // Newton on M - Ms tanh(chi H / Ms) = 0, a step halved until the residual falls. From M = 0 the
    // linear region's steps overshoot far beyond Ms (some 50 halved steps per current), so it starts
    // from the unsaturated rod's M (the linear solution) clipped to +-Ms.
    auto residual = [&](const Eigen::VectorXd& m, Eigen::VectorXd* slope) {
        const Eigen::VectorXd h = drive + c * m;
        Eigen::VectorXd r(n);
        for (int i = 0; i < n; ++i) {
            const double t = std::tanh(chi * h[i] / ms);
            r[i] = m[i] - ms * t;
            if (slope) (*slope)[i] = chi * (1 - t * t);
        }
        return r;
    };
    const Eigen::MatrixXd linear = Eigen::MatrixXd::Identity(n, n) / chi - c;
    Eigen::VectorXd m = linear.partialPivLu().solve(drive).cwiseMax(-ms).cwiseMin(ms), slope(n);
    Eigen::VectorXd r = residual(m, &slope);
    if (start && start->size() == sn) {
        // A neighbouring current's solution, when it is the better start.
        const Eigen::VectorXd guess = Eigen::Map<const Eigen::VectorXd>(start->data(), n);
        Eigen::VectorXd slope_guess(n);
        const Eigen::VectorXd r_guess = residual(guess, &slope_guess);
        if (r_guess.lpNorm<Eigen::Infinity>() < r.lpNorm<Eigen::Infinity>())
            m = guess, r = r_guess, slope = slope_guess;
    }
    for (int iter = 0; iter < 200; ++iter) {
        const Eigen::MatrixXd jac = Eigen::MatrixXd::Identity(n, n) - slope.asDiagonal() * c;
        const Eigen::VectorXd step = jac.partialPivLu().solve(-r);
        const double norm0 = r.lpNorm<Eigen::Infinity>();
        double lambda = 1;
        Eigen::VectorXd next = m + step, r_next = residual(next, nullptr);
        for (int k = 0; k < 60 && !(r_next.lpNorm<Eigen::Infinity>() < norm0); ++k) {
            lambda *= 0.5;
            next = m + lambda * step;
            r_next = residual(next, nullptr);
        }
        const double moved = (next - m).lpNorm<Eigen::Infinity>();
        m = next;
        r = residual(m, &slope);
        if (moved <= 1e-12 * ms || norm0 == 0) break;
    }
    std::vector<double> out(sn);
    for (int i = 0; i < n; ++i) out[std::size_t(i)] = m[i];
    return out;
}

double MagnetizedCorePair::magnetization_A_m(double current_A) const
{
    const std::vector<double> m = sliceMagnetizations_A_m(current_A);
    double mean = 0;
    for (std::size_t i = 0; i < m.size(); ++i) mean += slice_weight[i] * m[i];
    return mean;
}

Vec3 MagnetizedCorePair::force_N(double current_A) const
{
    return forceWith(current_A, sliceMagnetizations_A_m(current_A));
}

std::vector<Vec3> MagnetizedCorePair::forces_N(const std::vector<double>& currents_A) const
{
    std::vector<Vec3> out;
    std::vector<double> m;
    for (double i : currents_A) {
        m = sliceMagnetizations_A_m(i, &m);
        out.push_back(forceWith(i, m));
    }
    return out;
}

Vec3 MagnetizedCorePair::forceWith(double current_A, const std::vector<double>& m) const
{
    const double i = current_A;
    const std::size_t n = m.size();
    Vec3 f = f_ww_N * (i * i);
    for (std::size_t a = 0; a < n; ++a) {
        f += slice_f_ws_N[a] * (i * m[a]);
        for (std::size_t b = 0; b < n; ++b) f += slice_f_ss_N[a * n + b] * (m[a] * m[b]);
    }
    return f;
}

double MagnetizedCorePair::separation_N(double current_A) const
{
    return dot(force_N(current_A), pair.separationDirection());
}

} // namespace evmc::physics
