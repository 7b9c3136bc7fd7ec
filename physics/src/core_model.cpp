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
std::vector<VolumePoint> slicePoints(double r, double z0, double z1, int angles, int min_panels, double u0 = 0,
                                     double u1 = 1)
{
    const double l = z1 - z0;
    const int panels = std::clamp(int(std::ceil(l / (0.35 * r))), min_panels, 400);
    std::vector<VolumePoint> out;
    out.reserve(std::size_t(panels) * 4 * 6 * std::size_t(angles));
    for (int p = 0; p < panels; ++p)
        for (int i = 0; i < 4; ++i) {
            const double z = z0 + l * (p + 0.5 + 0.5 * kX4[i]) / panels, wz = 0.5 * kW4[i] / panels;
            for (int j = 0; j < 6; ++j) {
                // u = rho^2 / r^2 over [u0, u1]: an annulus (equal areas in u).
                const double u = u1 == 1 && u0 == 0 ? 0.5 + 0.5 * kX6[j] : u0 + (u1 - u0) * (0.5 + 0.5 * kX6[j]);
                const double wr = 0.5 * kW6[j];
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
                                       const LoopOptions& loops, int slices, int annuli)
    : winding(realWinding(spec)), pair(makePair(arrangement, realWinding(spec), gap_m, 1.0)), ferrite(ferriteOf(spec))
{
    const double r = winding.core_radius_m, l = winding.core_length_m;
    const std::vector<Sheet> wind = windingSheets(winding, 1.0);
    saturation_A_m_ = ferrite.saturation_A_m();
    double loop_length = 0;
    const LoopStack rs = rodStack(winding, &loop_length);
    const std::vector<int> cuts = gradedSliceCuts(rs.count, slices);
    const int ns = int(cuts.size()) - 1, na = std::clamp(annuli, 1, 16), n = ns * na;
    const auto sn = std::size_t(n);
    for (int c : cuts) slice_cuts_m.push_back(-0.5 * l + c * loop_length);
    // Annulus a (1 .. na) of each slice spans [radii[a - 1], radii[a]], finer towards the surface,
    // where the flux leaves the rod. Unknown u = slice * na + a - 1.
    annulus_radii_m.assign(std::size_t(na) + 1, 0.0);
    for (int a = 1; a <= na; ++a) annulus_radii_m[std::size_t(a)] = a == na ? r : r * std::sin(0.5 * kPi * a / na);
    const std::vector<double>& rad = annulus_radii_m;
    auto unknown = [na](int slice, int a) { return std::size_t(slice * na + a - 1); };
    // Rod 2's slice j carries rod 1's slice partner(j): the half-turn about the line midway between
    // the axes (side by side) keeps z, the mirror midway between the rods (end to end) reverses it.
    const bool coaxial = arrangement == Arrangement::Coaxial;
    auto partner = [&](int j) { return coaxial ? ns - 1 - j : j; };
    const Vec3 offset = pair.pose2.center - pair.pose1.center;
    const double axial = dot(offset, pair.pose1.axis), lateral = norm(offset - pair.pose1.axis * axial);

    slice_weight.resize(sn);
    slice_h_per_A.resize(sn);
    slice_coupling.assign(sn * sn, 0.0);
    std::vector<double> h_own(sn), h_other(sn);
    for (int i = 0; i < ns; ++i)
        for (int a = 1; a <= na; ++a) {
            const double z0 = slice_cuts_m[std::size_t(i)], z1 = slice_cuts_m[std::size_t(i) + 1];
            const double u0 = rad[std::size_t(a) - 1] * rad[std::size_t(a) - 1] / (r * r),
                         u1 = a == na ? 1 : rad[std::size_t(a)] * rad[std::size_t(a)] / (r * r);
            const std::size_t u = unknown(i, a);
            slice_weight[u] = (z1 - z0) / l * (u1 - u0);
            const int min_panels = ns == 1 ? 8 : 2;
            h_own[u] = averageH(wind, pair.pose1, pair.pose1, slicePoints(r, z0, z1, 1, min_panels, u0, u1));
            h_other[u] = averageH(wind, pair.pose2, pair.pose1,
                                  slicePoints(r, z0, z1, lateral > 0 ? 16 : 1, min_panels, u0, u1));
            slice_h_per_A[u] = h_own[u] + h_other[u];
        }
    // Annuli: the discs' mutual potentials at whole loops (own rod) and at the other rod's offset (end
    // to end), by inclusion-exclusion over the radii; one annulus keeps the closed forms.
    using Tables = std::vector<std::vector<std::vector<double>>>; // [a][b][k], radius index 0: no disc
    const auto sc = std::size_t(rs.count), sa1 = std::size_t(na) + 1;
    Tables g_own, g_far;
    if (na > 1) {
        g_own.assign(sa1, std::vector<std::vector<double>>(sa1, std::vector<double>(sc + 1, 0.0)));
        if (coaxial) g_far.assign(sa1, std::vector<std::vector<double>>(sa1, std::vector<double>(2 * sc + 1, 0.0)));
        for (std::size_t a = 1; a < sa1; ++a)
            for (std::size_t b = a; b < sa1; ++b) {
                g_own[a][b] = g_own[b][a] = coaxialDiscPotentialTable(rad[a], rad[b], loop_length, rs.count);
                if (coaxial)
                    g_far[a][b] = g_far[b][a] = coaxialDiscPotentialTable(rad[a], rad[b], loop_length, 2 * rs.count,
                                                                          axial - rs.count * loop_length);
            }
    }
    // N of annulus a of cuts [ia0, ia1] from annulus b of cuts [jb0, jb1]; `far`: the other rod's,
    // its cuts moved by the axis distance (table index: loops of offset plus rs.count).
    auto annuliFactor = [&](int a, int ia0, int ia1, int b, int jb0, int jb1, bool far) {
        const auto& gt = far ? g_far : g_own;
        auto w = [&](int k) {
            const std::size_t kk = far ? std::size_t(k + rs.count) : std::size_t(std::abs(k));
            const auto sa = std::size_t(a), sb = std::size_t(b);
            return gt[sa][sb][kk] - gt[sa][sb - 1][kk] - gt[sa - 1][sb][kk] + gt[sa - 1][sb - 1][kk];
        };
        // Far: the distance from a target face to a source face is axial + (jb - ia) loops, all > 0.
        const double num = far ? w(jb1 - ia1) - w(jb0 - ia1) - w(jb1 - ia0) + w(jb0 - ia0)
                               : w(ia1 - jb1) - w(ia1 - jb0) - w(ia0 - jb1) + w(ia0 - jb0);
        const double area =
            kPi * (rad[std::size_t(a)] * rad[std::size_t(a)] - rad[std::size_t(a) - 1] * rad[std::size_t(a) - 1]);
        return num / (area * (ia1 - ia0) * loop_length);
    };
    // The other rod's slice j on slice i: end to end both are coaxial segments (of one radius:
    // coaxialDemagnetizingFactor); side by side the four end terms' integrals over slice i, per
    // target disc and source sheet radius, an annulus being a disc less a disc.
    Tables tau(sa1, std::vector<std::vector<double>>(sa1));
    if (!coaxial) {
        Tables disc = tau;
        for (int p = 1; p <= na; ++p)
            for (int q = 1; q <= na; ++q)
                disc[std::size_t(p)][std::size_t(q)] =
                    endTermIntegral(rad[std::size_t(p)], rad[std::size_t(q)], lateral, loop_length, rs.count);
        for (int a = 1; a <= na; ++a)
            for (int b = 1; b <= na; ++b) {
                auto& t = tau[std::size_t(a)][std::size_t(b)];
                if (na == 1) {
                    t = disc[1][1];
                    continue;
                }
                const double pa = rad[std::size_t(a)] * rad[std::size_t(a)],
                             pb = rad[std::size_t(a) - 1] * rad[std::size_t(a) - 1];
                t.assign(std::size_t(rs.count) + 1, 0.0);
                for (std::size_t k = 0; k <= std::size_t(rs.count); ++k) {
                    auto d = [&](int p, int q) {
                        return p > 0 && q > 0 ? disc[std::size_t(p)][std::size_t(q)][k] : 0.0;
                    };
                    t[k] = (pa * (d(a, b) - d(a, b - 1)) - pb * (d(a - 1, b) - d(a - 1, b - 1))) / (pa - pb);
                }
            }
    }
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < ns; ++j)
            for (int a = 1; a <= na; ++a)
                for (int b = 1; b <= na; ++b) {
                    const double a0 = slice_cuts_m[std::size_t(i)], a1 = slice_cuts_m[std::size_t(i) + 1];
                    const double b0 = slice_cuts_m[std::size_t(j)], b1 = slice_cuts_m[std::size_t(j) + 1];
                    const int ia0 = cuts[std::size_t(i)], ia1 = cuts[std::size_t(i) + 1];
                    const int jb0 = cuts[std::size_t(j)], jb1 = cuts[std::size_t(j) + 1];
                    double other = 0, own = 0;
                    if (coaxial)
                        other = na == 1 ? -coaxialDemagnetizingFactor(r, a0, a1, axial + b0, axial + b1)
                                        : -annuliFactor(a, ia0, ia1, b, jb0, jb1, true);
                    else {
                        const auto& tt = tau[std::size_t(a)][std::size_t(b)];
                        auto t = [&](int ka, int kb) { return tt[std::size_t(std::abs(ka - kb))]; };
                        other = (t(ia1, jb0) - t(ia0, jb0) - t(ia1, jb1) + t(ia0, jb1)) / (a1 - a0);
                    }
                    own = na == 1 ? coaxialDemagnetizingFactor(r, a0, a1, b0, b1)
                                  : annuliFactor(a, ia0, ia1, b, jb0, jb1, false);
                    const std::size_t u = unknown(i, a);
                    slice_coupling[u * sn + unknown(j, b)] -= own;
                    slice_coupling[u * sn + unknown(partner(j), b)] += other;
                    h_other_rod_per_M += slice_weight[u] * other;
                }
    demagnetizing_factor = coaxialDemagnetizingFactor(r, -0.5 * l, 0.5 * l, -0.5 * l, 0.5 * l);
    for (std::size_t u = 0; u < sn; ++u) {
        h_own_per_A += slice_weight[u] * h_own[u];
        h_other_winding_per_A += slice_weight[u] * h_other[u];
    }

    // Forces. The rod's currents are sheets at the annuli's outer radii: sheet a carries
    // M(slice, a) - M(slice, a + 1) (the outermost M itself), so unknown (i, a) drives sheet a with
    // +1 and sheet a - 1 with -1.
    LoopOptions lo = loops;
    f_ww_N = loopMethodForce(pair, lo).force_on_2_N;
    lo.include_axial_current = false;
    std::vector<int> group(std::size_t(rs.count));
    for (int i = 0; i < ns; ++i)
        for (int c = cuts[std::size_t(i)]; c < cuts[std::size_t(i) + 1]; ++c) group[std::size_t(c)] = i;
    std::vector<LoopStack> sheets;
    for (int a = 1; a <= na; ++a) {
        LoopStack st = rs;
        st.radius_m = rad[std::size_t(a)];
        sheets.push_back(st);
    }
    auto drives = [&](int a, auto&& f) { // f(sheet index 0-based, sign)
        f(a - 1, 1.0);
        if (a > 1) f(a - 2, -1.0);
    };
    const auto sns = std::size_t(ns);
    std::vector<std::vector<Vec3>> ws_sheet(static_cast<std::size_t>(na), std::vector<Vec3>(sns)); // [sheet][slice]
    for (const LoopStack& w : windingStacks(winding)) {
        const std::vector<int> one(std::size_t(w.count), 0);
        for (int s = 0; s < na; ++s) {
            // Winding 1 on rod 2's slice j (which carries rod 1's partner(j)), and rod 1's slice i on winding 2.
            const LoopStack& st = sheets[std::size_t(s)];
            const std::vector<Vec3> on_rod = loopStackGroupForces(w, pair.pose1, one, 1, st, pair.pose2, group, ns, lo);
            const std::vector<Vec3> from_rod =
                loopStackGroupForces(st, pair.pose1, group, ns, w, pair.pose2, one, 1, lo);
            for (int i = 0; i < ns; ++i)
                ws_sheet[std::size_t(s)][std::size_t(partner(i))] += on_rod[std::size_t(i)] * loop_length;
            for (int i = 0; i < ns; ++i)
                ws_sheet[std::size_t(s)][std::size_t(i)] += from_rod[std::size_t(i)] * loop_length;
        }
    }
    slice_f_ws_N.assign(sn, {});
    for (int i = 0; i < ns; ++i)
        for (int a = 1; a <= na; ++a)
            drives(a, [&](int s, double sign) {
                slice_f_ws_N[unknown(i, a)] += ws_sheet[std::size_t(s)][std::size_t(i)] * sign;
            });
    slice_f_ss_N.assign(sn * sn, {});
    for (int s1 = 0; s1 < na; ++s1)
        for (int s2 = 0; s2 < na; ++s2) {
            const std::vector<Vec3> ss = loopStackGroupForces(sheets[std::size_t(s1)], pair.pose1, group, ns,
                                                              sheets[std::size_t(s2)], pair.pose2, group, ns, lo);
            // Rod 1's sheet s1 slice i against rod 2's sheet s2 slice j (rod 1's partner(j)).
            for (int a = 1; a <= na; ++a)
                for (int b = 1; b <= na; ++b) {
                    double sign = 0;
                    drives(a, [&](int s, double sa) {
                        if (s == s1) drives(b, [&](int t, double sb) { sign += t == s2 ? sa * sb : 0; });
                    });
                    if (sign == 0) continue;
                    for (int i = 0; i < ns; ++i)
                        for (int j = 0; j < ns; ++j)
                            slice_f_ss_N[unknown(i, a) * sn + unknown(partner(j), b)] +=
                                ss[std::size_t(i) * sns + std::size_t(j)] * (sign * loop_length * loop_length);
                }
        }
    for (const Vec3& f : slice_f_ws_N) f_ws_N += f;
    for (const Vec3& f : slice_f_ss_N) f_ss_N += f;
}

std::vector<double> MagnetizedCorePair::sliceMagnetizations_A_m(double current_A,
                                                                const std::vector<double>* start) const
{
    const double ms = saturation_A_m_, chi = ferrite.mu_initial - 1;
    const int n = segments();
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
