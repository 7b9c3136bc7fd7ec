// The graded (sliced) magnetization of the physical core model: the mutual demagnetizing factors,
// the one-slice limit, an independent boundary-element solve of a perfectly permeable rod, and what
// the grading does to the force against current.
#include "evmc/physics/core_model.h"
#include "evmc/physics/loop_force.h"
#include "evmc/physics/solenoid_field.h"
#include "evmc/physics/vec3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace evmc::physics;

namespace {

constexpr double kR = 1.625e-3, kL = 55.5e-3; // the paper's rod

// A rod of `loops` equal parts cut into `slices` (gradedSliceCuts) in a uniform axial field H0 = 1,
// linear with susceptibility chi: (1 / chi + N) M = 1 solved by Gaussian elimination; the mean M.
double slicedMeanMagnetization(int loops, int slices, double chi)
{
    const std::vector<int> cuts = gradedSliceCuts(loops, slices);
    const int n = int(cuts.size()) - 1;
    const double p = kL / loops;
    std::vector<std::vector<double>> a(std::size_t(n), std::vector<double>(std::size_t(n) + 1, 1.0));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            a[i][j] = coaxialDemagnetizingFactor(kR, cuts[i] * p, cuts[i + 1] * p, cuts[j] * p, cuts[j + 1] * p) +
                      (i == j ? 1 / chi : 0);
    for (int k = 0; k < n; ++k)
        for (int i = k + 1; i < n; ++i) {
            const double f = a[i][k] / a[k][k];
            for (int j = k; j <= n; ++j) a[i][j] -= f * a[k][j];
        }
    std::vector<double> m(static_cast<std::size_t>(n));
    for (int i = n - 1; i >= 0; --i) {
        double s = a[i][n];
        for (int j = i + 1; j < n; ++j) s -= a[i][j] * m[j];
        m[i] = s / a[i][i];
    }
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += m[i] * (cuts[i + 1] - cuts[i]) / double(loops);
    return mean;
}

// The slice model with each slice cut into coaxial annuli (radii 0 = r_0 < r_1 < ... < r_R = kR),
// each uniformly magnetized along the axis, chi -> infinity in a uniform axial field H0 = 1:
// N M = 1 over the S R annular segments (coaxialAnnuliDemagnetizingFactor, from tables at whole
// loops); the volume-weighted mean M.
double annularMeanMagnetization(int loops, int slices, const std::vector<double>& radii, double chi)
{
    const std::vector<int> cuts = gradedSliceCuts(loops, slices);
    const int s = int(cuts.size()) - 1, nr = int(radii.size()) - 1, n = s * nr;
    const double h = kL / loops;
    // g[a][b][k] = G(r_a, r_b) at k loops; W of annuli a, b (1-based outer radii) by inclusion-exclusion.
    std::vector<std::vector<std::vector<double>>> g(radii.size(), std::vector<std::vector<double>>(radii.size()));
    for (std::size_t a = 0; a < radii.size(); ++a)
        for (std::size_t b = 0; b < radii.size(); ++b)
            g[a][b] = b < a ? g[b][a] : coaxialDiscPotentialTable(radii[a], radii[b], h, loops);
    auto w = [&](int a, int b, int k) {
        const std::size_t kk = std::size_t(std::abs(k));
        return g[a][b][kk] - g[a][b - 1][kk] - g[a - 1][b][kk] + g[a - 1][b - 1][kk];
    };
    std::vector<std::vector<double>> m(static_cast<std::size_t>(n),
                                       std::vector<double>(static_cast<std::size_t>(n) + 1, 1.0));
    std::vector<double> volume(static_cast<std::size_t>(n));
    for (int i = 0; i < s; ++i)
        for (int a = 1; a <= nr; ++a) {
            const int row = i * nr + a - 1;
            const double area = kPi * (radii[a] * radii[a] - radii[a - 1] * radii[a - 1]);
            volume[row] = area * (cuts[i + 1] - cuts[i]) * h;
            for (int j = 0; j < s; ++j)
                for (int b = 1; b <= nr; ++b) {
                    const double num = w(a, b, cuts[i + 1] - cuts[j + 1]) - w(a, b, cuts[i + 1] - cuts[j]) -
                                       w(a, b, cuts[i] - cuts[j + 1]) + w(a, b, cuts[i] - cuts[j]);
                    m[row][j * nr + b - 1] = num / volume[row] + (row == j * nr + b - 1 ? 1 / chi : 0);
                }
        }
    for (int k = 0; k < n; ++k)
        for (int i = k + 1; i < n; ++i) {
            const double f = m[i][k] / m[k][k];
            for (int j = k; j <= n; ++j) m[i][j] -= f * m[k][j];
        }
    std::vector<double> x(static_cast<std::size_t>(n));
    double mean = 0, total = 0;
    for (int i = n - 1; i >= 0; --i) {
        double r = m[i][n];
        for (int j = i + 1; j < n; ++j) r -= m[i][j] * x[j];
        x[i] = r / m[i][i];
        mean += x[i] * volume[i];
        total += volume[i];
    }
    return mean / total;
}

// The independent solution: a perfectly permeable cylinder (chi -> infinity) in a uniform axial
// field H0 = 1, by boundary elements. Magnetic surface charge on its side and end faces, constant
// on each ring of a mesh graded towards the edges (where the charge is singular), odd in z; the
// total potential -z + phi_sigma is 0 on the surface at every ring's midpoint (collocation). The
// ring potential is closed form (K), each ring's integral is 8-point Gauss, halved recursively
// towards the collocation point when near it (log singularity on the ring itself). <M> is the
// charges' dipole moment over the volume. No slices, no demagnetizing factors: another
// discretization of the same physics (charge on the real surface, free to vary along it and
// across the end faces, where the slice model keeps M uniform over each cross-section).
struct Ring {
    bool side; // side: s is z at radius kR; else the face at z = face_z, s is rho
    double s0, s1, face_z;
};

double ringPotential(double a, double z0, double rho, double z) // of total charge 1
{
    const double s2 = (rho + a) * (rho + a) + (z - z0) * (z - z0);
    const double k = std::sqrt(std::min(1.0, 4 * a * rho / s2));
    return (2 / kPi) * ellipticKE(k).K / (4 * kPi * std::sqrt(s2));
}

double ringIntegral(const Ring& p, double rho, double z, int depth = 0)
{
    static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                 0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
    static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    const double len = p.s1 - p.s0;
    const double dist = p.side ? std::hypot(rho - kR, z - std::clamp(z, p.s0, p.s1))
                               : std::hypot(rho - std::clamp(rho, p.s0, p.s1), z - p.face_z);
    if (dist < 1.5 * len && depth < 48) {
        Ring a = p, b = p;
        a.s1 = b.s0 = 0.5 * (p.s0 + p.s1);
        return ringIntegral(a, rho, z, depth + 1) + ringIntegral(b, rho, z, depth + 1);
    }
    double sum = 0;
    for (int i = 0; i < 8; ++i) {
        const double s = p.s0 + 0.5 * len * (1 + x8[i]), w = 0.5 * len * w8[i];
        sum += p.side ? w * 2 * kPi * kR * ringPotential(kR, s, rho, z)
                      : w * 2 * kPi * s * ringPotential(s, p.face_z, rho, z);
    }
    return sum;
}

double boundaryElementMeanMagnetization(int side_rings, int face_rings)
{
    std::vector<Ring> rings; // the upper half; the lower half carries the opposite charge
    auto graded = [](int k, int n) { return 1 - std::pow(1.0 - double(k) / n, 3); };
    for (int k = 0; k < side_rings; ++k)
        rings.push_back({true, 0.5 * kL * graded(k, side_rings), 0.5 * kL * graded(k + 1, side_rings), 0});
    for (int k = 0; k < face_rings; ++k)
        rings.push_back({false, kR * graded(k, face_rings), kR * graded(k + 1, face_rings), 0.5 * kL});
    const int n = int(rings.size());
    std::vector<std::vector<double>> a(std::size_t(n), std::vector<double>(std::size_t(n) + 1));
    for (int i = 0; i < n; ++i) {
        const double mid = 0.5 * (rings[i].s0 + rings[i].s1);
        const double rho = rings[i].side ? kR : mid, z = rings[i].side ? mid : rings[i].face_z;
        a[i][n] = z;
        for (int j = 0; j < n; ++j) {
            Ring image = rings[j];
            if (image.side)
                image.s0 = -rings[j].s1, image.s1 = -rings[j].s0;
            else
                image.face_z = -rings[j].face_z;
            a[i][j] = ringIntegral(rings[j], rho, z) - ringIntegral(image, rho, z);
        }
    }
    for (int k = 0; k < n; ++k) { // partial pivoting
        int best = k;
        for (int i = k + 1; i < n; ++i)
            if (std::fabs(a[i][k]) > std::fabs(a[best][k])) best = i;
        std::swap(a[k], a[best]);
        for (int i = k + 1; i < n; ++i) {
            const double f = a[i][k] / a[k][k];
            for (int j = k; j <= n; ++j) a[i][j] -= f * a[k][j];
        }
    }
    std::vector<double> sigma(static_cast<std::size_t>(n));
    for (int i = n - 1; i >= 0; --i) {
        double s = a[i][n];
        for (int j = i + 1; j < n; ++j) s -= a[i][j] * sigma[j];
        sigma[i] = s / a[i][i];
    }
    double moment = 0;
    for (int j = 0; j < n; ++j) {
        const Ring& p = rings[j];
        const double area_moment =
            p.side ? 2 * kPi * kR * 0.5 * (p.s1 * p.s1 - p.s0 * p.s0) : kPi * (p.s1 * p.s1 - p.s0 * p.s0) * p.face_z;
        moment += 2 * sigma[j] * area_moment; // both halves
    }
    return moment / (kPi * kR * kR * kL);
}

} // namespace

TEST(CoreSlices, MutualDemagnetizingFactorsAddUpToTheWholeCylinder)
{
    // The closed form against the quadrature of the sheet field (whose 6 radial points miss the
    // steep field at a thin slice's rim: 2e-4 off at 0.2 mm, 1.6e-6 on the whole rod) and against
    // the tabulated Nagaoka coefficient 0.6884 at length = diameter.
    EXPECT_NEAR(cylinderDemagnetizingFactorClosedForm(kR, 2 * kR), 1 - 0.6884, 1e-4);
    EXPECT_NEAR(cylinderDemagnetizingFactorClosedForm(kR, kL), cylinderDemagnetizingFactor(kR, kL), 2e-6);
    EXPECT_NEAR(cylinderDemagnetizingFactorClosedForm(kR, 3.25e-3), cylinderDemagnetizingFactor(kR, 3.25e-3), 5e-6);
    EXPECT_NEAR(cylinderDemagnetizingFactorClosedForm(kR, 0.2e-3), cylinderDemagnetizingFactor(kR, 0.2e-3), 3e-4);
    EXPECT_DOUBLE_EQ(cylinderDemagnetizingFactorClosedForm(kR, 0), 1.0);
    // Adjacent halves: the self and mutual parts of one half give the whole rod's factor.
    const double h = 0.5 * kL;
    const double self = coaxialDemagnetizingFactor(kR, 0, h, 0, h),
                 mutual = coaxialDemagnetizingFactor(kR, 0, h, h, kL);
    EXPECT_NEAR(self, cylinderDemagnetizingFactorClosedForm(kR, h), 1e-14);
    EXPECT_NEAR(self + mutual, cylinderDemagnetizingFactorClosedForm(kR, kL), 1e-12);
    // Any cuts: the field of all slices averaged over the rod is the whole rod's, and reciprocity
    // (the mutual energy) makes l_A N_AB = l_B N_BA.
    const std::vector<double> cuts{0, 0.2e-3, 1.1e-3, 7e-3, 30e-3, 55.5e-3};
    double whole = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
        for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
            const double nij = coaxialDemagnetizingFactor(kR, cuts[i], cuts[i + 1], cuts[j], cuts[j + 1]);
            const double nji = coaxialDemagnetizingFactor(kR, cuts[j], cuts[j + 1], cuts[i], cuts[i + 1]);
            EXPECT_NEAR((cuts[i + 1] - cuts[i]) * nij, (cuts[j + 1] - cuts[j]) * nji, 1e-15);
            whole += (cuts[i + 1] - cuts[i]) / kL * nij;
        }
    EXPECT_NEAR(whole, cylinderDemagnetizingFactorClosedForm(kR, kL), 1e-12);
    // A segment beyond another's end on its axis lies in its field along M: a negative factor.
    EXPECT_LT(coaxialDemagnetizingFactor(kR, 0, 1e-3, 50e-3, 51e-3), 0);
}

TEST(CoreSlices, CutsAreWholeLoopsFinerAtTheEnds)
{
    EXPECT_EQ(gradedSliceCuts(267, 1), (std::vector<int>{0, 267}));
    const std::vector<int> c = gradedSliceCuts(267, kGradedCoreSlices);
    ASSERT_EQ(int(c.size()), kGradedCoreSlices + 1);
    for (std::size_t i = 1; i < c.size(); ++i) EXPECT_GT(c[i], c[i - 1]);
    EXPECT_EQ(c[1] - c[0], 1);                              // one loop at the end
    EXPECT_GE(c[c.size() / 2] - c[c.size() / 2 - 1], 2);    // more in the middle
    const std::vector<int> all = gradedSliceCuts(267, 400); // at most one slice per loop
    EXPECT_EQ(all.size(), 268u);
}

TEST(CoreSlices, OneSliceIsTheUniformlyMagnetizedRod)
{
    const MagnetizedCorePair one(CoilSpec{}, Arrangement::CubeEdge, 0.5e-3, {}, 1);
    ASSERT_EQ(one.slices(), 1);
    EXPECT_DOUBLE_EQ(one.demagnetizing_factor, cylinderDemagnetizingFactorClosedForm(kR, kL));
    EXPECT_NEAR(one.demagnetizing_factor, cylinderDemagnetizingFactor(kR, kL), 2e-6); // the earlier quadrature
    // The other rod's field over this one (end-term integrals) against a direct average of its
    // sheet field over this rod's volume (Gauss in z, rho^2 and angle).
    const double d = norm(one.pair.pose2.center - one.pair.pose1.center);
    double direct = 0;
    const double x4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    const double w4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    const int panels = 200, angles = 32;
    for (int p = 0; p < panels; ++p)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                for (int a = 0; a < angles; ++a) {
                    const double z = -0.5 * kL + kL * (p + 0.5 + 0.5 * x4[i]) / panels;
                    const double rho = kR * std::sqrt(0.5 + 0.5 * x4[j]), phi = 2 * kPi * (a + 0.5) / angles;
                    const double w = 0.5 * w4[i] / panels * 0.5 * w4[j] / angles;
                    direct += w *
                              sheetField(kR, 0.5 * kL, 1.0, std::hypot(d - rho * std::cos(phi), rho * std::sin(phi)), z)
                                  .b_z_T /
                              kMu0;
                }
    EXPECT_NEAR(one.h_other_rod_per_M, direct, 1e-6 * std::fabs(direct));
    // The force with the one M is the uniform rod's I^2 F_ww + I M F_ws + M^2 F_ss.
    const double i = 0.7, m = one.magnetization_A_m(i);
    const Vec3 f = one.force_N(i), expected = one.f_ww_N * (i * i) + one.f_ws_N * (i * m) + one.f_ss_N * (m * m);
    EXPECT_NEAR(f.x, expected.x, 1e-13 * std::fabs(expected.x));
}

TEST(CoreSlices, OtherRodsSlicesAgainstADirectAverageOfTheirSheets)
{
    // Slice j of the other rod (a sheet from its cuts, 1 A/m) averaged over slice i of this rod by
    // brute-force quadrature, against the pair's coupling less this rod's own part (-N_ij): side by
    // side (end-term integrals) and end to end (the mutual factors, rod 2's slices mirrored).
    const double x4[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    const double w4[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    for (Arrangement a : {Arrangement::CubeEdge, Arrangement::Coaxial}) {
        const MagnetizedCorePair p(CoilSpec{}, a, 0.5e-3, {}, 5);
        const int n = p.slices();
        ASSERT_EQ(n, 5);
        const Vec3 offset = p.pair.pose2.center - p.pair.pose1.center;
        const double axial = offset.z, lateral = std::hypot(offset.x, offset.y);
        const std::vector<double>& cut = p.slice_cuts_m;
        double largest = 0;
        for (double c : p.slice_coupling) largest = std::max(largest, std::fabs(c));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const double centre = axial + 0.5 * (cut[j] + cut[j + 1]), half = 0.5 * (cut[j + 1] - cut[j]);
                const int panels = 40, angles = lateral > 0 ? 16 : 1;
                double direct = 0;
                for (int q = 0; q < panels; ++q)
                    for (int u = 0; u < 4; ++u)
                        for (int v = 0; v < 4; ++v)
                            for (int k = 0; k < angles; ++k) {
                                const double z = cut[i] + (cut[i + 1] - cut[i]) * (q + 0.5 + 0.5 * x4[u]) / panels;
                                const double rho = kR * std::sqrt(0.5 + 0.5 * x4[v]),
                                             phi = 2 * kPi * (k + 0.5) / angles;
                                const double w = 0.5 * w4[u] / panels * 0.5 * w4[v] / angles;
                                const double r2 = std::hypot(lateral - rho * std::cos(phi), rho * std::sin(phi));
                                direct += w * sheetField(kR, half, 1.0, r2, z - centre).b_z_T / kMu0;
                            }
                // Rod 2's slice j carries rod 1's slice P(j).
                const int pj = a == Arrangement::Coaxial ? n - 1 - j : j;
                const double own = coaxialDemagnetizingFactor(kR, cut[i], cut[i + 1], cut[pj], cut[pj + 1]);
                const double coupled = p.slice_coupling[std::size_t(i * n + pj)] + own;
                EXPECT_NEAR(coupled, direct, 1e-7 * largest + 1e-6 * std::fabs(direct))
                    << arrangementName(a) << " slice " << i << " from " << j;
            }
    }
}

TEST(CoreSlices, PerfectlyPermeableRodAgainstABoundaryElementSolve)
{
    // The boundary elements converge (measured 107.9600, 107.9624, 107.9627, 107.9627 at 40/10 ..
    // 320/80 rings).
    const double bem = boundaryElementMeanMagnetization(80, 20), bem_fine = boundaryElementMeanMagnetization(160, 40);
    EXPECT_NEAR(bem, bem_fine, 1e-5 * bem_fine);
    // The slice model (chi -> infinity, one slice per loop, 267 and 534 loops) is a restricted
    // trial of the same energy minimum, so it stays below; it is 10.1 % below, the uniform rod
    // (40.94) 62 % below. Measured: 97.08 (267), 97.15 (534), 97.17 (1,068).
    const double uniform = slicedMeanMagnetization(267, 1, 1e12);
    const double sliced = slicedMeanMagnetization(267, 267, 1e12), finer = slicedMeanMagnetization(534, 534, 1e12);
    EXPECT_NEAR(uniform / bem_fine, 0.379, 0.002);
    EXPECT_NEAR(sliced / bem_fine, 0.899, 0.003);
    EXPECT_LT(sliced, finer);
    EXPECT_LT(finer, bem_fine);
    EXPECT_NEAR(finer, sliced, 1e-3 * sliced); // converged in the slices to 0.06 %
}

namespace {

const MagnetizedCorePair& gradedEdge()
{
    static const MagnetizedCorePair p(CoilSpec{}, Arrangement::CubeEdge, 0.5e-3);
    return p;
}

} // namespace

TEST(CoreSlices, MagnetizationRisesTowardsTheMiddle)
{
    const MagnetizedCorePair& p = gradedEdge();
    ASSERT_EQ(p.slices(), kGradedCoreSlices);
    const double ms = p.ferrite.saturation_A_m();
    for (double i : {0.1, 0.3, 0.6, 1.2}) {
        const std::vector<double> m = p.sliceMagnetizations_A_m(i);
        const std::size_t n = m.size();
        for (std::size_t k = 0; k < n; ++k) {
            EXPECT_NEAR(m[k], m[n - 1 - k], 1e-9 * ms) << i << " " << k; // side by side: symmetric in z
            if (k > 0 && k <= n / 2) {
                EXPECT_GE(m[k], m[k - 1] - 1e-9 * ms) << i << " " << k;
            }
        }
        // The slices solve M = Ms tanh(chi H / Ms) with their own H.
        for (std::size_t k = 0; k < n; ++k) {
            double h = i * p.slice_h_per_A[k];
            for (std::size_t j = 0; j < n; ++j) h += p.slice_coupling[k * n + j] * m[j];
            EXPECT_NEAR(m[k], ms * std::tanh((p.ferrite.mu_initial - 1) * h / ms), 1e-9 * ms);
        }
        EXPECT_LT(m.front(), 0.6 * m[n / 2]) << i; // the ends lag
    }
    // At 0.3 A the middle is already near saturation while the ends are far from it.
    const std::vector<double> m = p.sliceMagnetizations_A_m(0.3);
    EXPECT_GT(m[m.size() / 2], 0.8 * ms);
    EXPECT_LT(m.front(), 0.4 * ms);
    // End to end the rods' facing ends (rod 1's upper end) are magnetized more than the far ones.
    const MagnetizedCorePair c(CoilSpec{}, Arrangement::Coaxial, 0.5e-3);
    const std::vector<double> mc = c.sliceMagnetizations_A_m(0.3);
    EXPECT_GT(mc.back(), mc.front());
}

TEST(CoreSlices, GradedRodBendsTheForceDownEarlierAndSofter)
{
    // Criterion for the knee: the largest factor by which the force's slope (0.05 A steps) falls
    // from one step to the next. Measured at 0.5 mm: the uniform rod, which saturates all at once,
    // 4.92 side by side (at 0.85 A) and 11.4 end to end (0.50 A); the graded rod 2.05 (0.35 A) and
    // 1.93 (0.20 A): its middle saturates first, then its ends follow slowly.
    std::vector<double> currents;
    for (int k = 0; k <= 24; ++k) currents.push_back(0.05 * k);
    for (Arrangement a : {Arrangement::CubeEdge, Arrangement::Coaxial}) {
        struct Knee {
            double ratio = 0, at_A = 0, last_slope = 0;
        };
        auto knee = [&](const MagnetizedCorePair& p, bool concave) {
            const std::vector<Vec3> f = p.forces_N(currents);
            std::vector<double> slope;
            for (std::size_t k = 1; k < f.size(); ++k)
                slope.push_back(dot(f[k] - f[k - 1], p.pair.separationDirection()) / 0.05);
            Knee out;
            for (std::size_t k = 1; k < slope.size(); ++k)
                if (slope[k - 1] / slope[k] > out.ratio) out.ratio = slope[k - 1] / slope[k], out.at_A = currents[k];
            out.last_slope = std::fabs(slope.back());
            // Concave down from the knee on (the uniform rod is not: once saturated only the
            // windings' I^2 remains).
            for (std::size_t k = 1; k < slope.size(); ++k)
                if (concave && currents[k] > out.at_A) {
                    EXPECT_GT(slope[k - 1] / slope[k], 1.0) << currents[k];
                }
            return out;
        };
        const Knee g = knee(MagnetizedCorePair(CoilSpec{}, a, 0.5e-3), true);
        const Knee u = knee(MagnetizedCorePair(CoilSpec{}, a, 0.5e-3, {}, 1), false);
        EXPECT_LT(g.ratio, 0.5 * u.ratio) << arrangementName(a);
        EXPECT_LT(g.ratio, 2.5) << arrangementName(a);
        EXPECT_LT(g.at_A, u.at_A) << arrangementName(a);
        // Above the knee the graded rod's ends still gain magnetization: a steeper slope at 1.2 A
        // than the saturated uniform rod's windings alone (0.033 against 0.011 N/A side by side).
        EXPECT_GT(g.last_slope, 2 * u.last_slope) << arrangementName(a);
    }
    // Below the knee the graded rod gives more force than the uniform one (its mean M is 2.3 times
    // larger in the linear regime), above it less (its ends never saturate).
    const MagnetizedCorePair& g = gradedEdge();
    const MagnetizedCorePair u(CoilSpec{}, Arrangement::CubeEdge, 0.5e-3, {}, 1);
    EXPECT_GT(g.separation_N(0.1), 1.5 * u.separation_N(0.1));
    EXPECT_LT(g.separation_N(1.2), 0.8 * u.separation_N(1.2));
}

TEST(CoreAnnuli, DiscPotentialsOfUnequalRadii)
{
    // G_pq by quadrature of the loops' mutual inductance against the equal-radius closed form
    // (Lorenz's N_m) as q -> p, symmetric in p and q, and a table equal to single values.
    for (double x : {0.05e-3, 0.208e-3, 2e-3, 55.5e-3}) {
        const double closed = coaxialDiscPotential(kR, kR, x), near = coaxialDiscPotential(kR, kR * (1 + 1e-7), x);
        EXPECT_NEAR(near, closed, 1e-5 * std::fabs(closed)) << x;
        EXPECT_NEAR(coaxialDiscPotential(0.7e-3, kR, x), coaxialDiscPotential(kR, 0.7e-3, x),
                    1e-12 * std::fabs(coaxialDiscPotential(kR, 0.7e-3, x)))
            << x;
    }
    const std::vector<double> table = coaxialDiscPotentialTable(1.2e-3, kR, 0.208e-3, 30);
    EXPECT_NEAR(table[30], coaxialDiscPotential(1.2e-3, kR, 30 * 0.208e-3), 1e-12 * std::fabs(table[30]));
    EXPECT_EQ(table[0], 0);
    // A table from an offset (the other rod's faces end to end), unequal and equal radii.
    for (double q : {kR, 0.9e-3}) {
        const std::vector<double> far = coaxialDiscPotentialTable(kR, q, 0.208e-3, 12, 0.5e-3);
        for (int k : {0, 5, 12})
            EXPECT_NEAR(far[std::size_t(k)], coaxialDiscPotential(kR, q, 0.5e-3 + k * 0.208e-3),
                        1e-12 * std::fabs(far[std::size_t(k)]))
                << q << " " << k;
    }
}

TEST(CoreAnnuli, MutualFactorsAgainstADirectAverageOfTheSheetField)
{
    // A cylinder of radius q magnetized along its axis is a sheet of K = M at radius q; its axial H
    // averaged over a coaxial cylinder of another radius beyond its end (no overlap: H = B / mu0)
    // by Gauss quadrature of sheetField, against the mutual factor.
    const double q = 1.0e-3, b0 = 0, b1 = 5e-3;
    for (double p : {0.6e-3, kR, 2.5e-3})
        for (double a0 : {5.5e-3, 8e-3}) {
            const double a1 = a0 + 3e-3;
            double direct = 0;
            const int panels = 24;
            for (int pz = 0; pz < panels; ++pz)
                for (int iz = 0; iz < 8; ++iz)
                    for (int pr = 0; pr < 16; ++pr)
                        for (int ir = 0; ir < 8; ++ir) {
                            static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                                         -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                                         0.7966664774136267,  0.9602898564975363};
                            static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                         0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                         0.2223810344533745, 0.1012285362903763};
                            const double z = a0 + (a1 - a0) * (pz + 0.5 + 0.5 * x8[iz]) / panels;
                            const double u = (pr + 0.5 + 0.5 * x8[ir]) / 16; // rho^2 / p^2: equal areas
                            const double wt = 0.5 * w8[iz] / panels * 0.5 * w8[ir] / 16;
                            direct += wt *
                                      sheetField(q, 0.5 * (b1 - b0), 1.0, p * std::sqrt(u), z - 0.5 * (b0 + b1)).b_z_T /
                                      kMu0;
                        }
            const double n = coaxialAnnuliDemagnetizingFactor(0, p, a0, a1, 0, q, b0, b1);
            EXPECT_NEAR(-n, direct, 1e-7 * std::fabs(direct)) << p << " " << a0;
        }
}

TEST(CoreAnnuli, AnnuliAddUpAndAreReciprocal)
{
    // Inclusion-exclusion in the radius: the annuli of the source add up to its whole cylinder, the
    // target's annuli averaged by area give the whole target's factor; the mutual energy makes
    // V_A N_AB = V_B N_BA; equal discs are coaxialDemagnetizingFactor; a far pair is two dipoles
    // (N = -V_B / (2 pi x^3) on the axis).
    const std::vector<double> r{0, 0.5e-3, 1.2e-3, kR};
    const double a0 = 1e-3, a1 = 4e-3, b0 = 2e-3, b1 = 9e-3;
    double source = 0, target = 0;
    for (std::size_t k = 1; k < r.size(); ++k) {
        source += coaxialAnnuliDemagnetizingFactor(0, kR, a0, a1, r[k - 1], r[k], b0, b1);
        target += (r[k] * r[k] - r[k - 1] * r[k - 1]) / (kR * kR) *
                  coaxialAnnuliDemagnetizingFactor(r[k - 1], r[k], a0, a1, 0, kR, b0, b1);
        for (std::size_t j = 1; j < r.size(); ++j) {
            const double va = (r[k] * r[k] - r[k - 1] * r[k - 1]) * (a1 - a0),
                         vb = (r[j] * r[j] - r[j - 1] * r[j - 1]) * (b1 - b0);
            const double nab = coaxialAnnuliDemagnetizingFactor(r[k - 1], r[k], a0, a1, r[j - 1], r[j], b0, b1);
            const double nba = coaxialAnnuliDemagnetizingFactor(r[j - 1], r[j], b0, b1, r[k - 1], r[k], a0, a1);
            EXPECT_NEAR(va * nab, vb * nba, 1e-11 * std::fabs(va * nab)) << k << " " << j;
        }
    }
    const double whole = coaxialDemagnetizingFactor(kR, a0, a1, b0, b1);
    EXPECT_NEAR(source, whole, 1e-10 * std::fabs(whole));
    EXPECT_NEAR(target, whole, 1e-10 * std::fabs(whole));
    EXPECT_NEAR(coaxialAnnuliDemagnetizingFactor(0, kR, a0, a1, 0, kR, b0, b1), whole, 1e-14);
    // (30 mm apart, the next multipole terms are (size / x)^2 ~ 3e-4 of it; much farther the
    // second differences of G lose their digits to the cancellation of x A0 - A1.)
    const double l = 1e-3, q = 0.5e-3;
    for (double p : {0.3e-3, q})
        for (double x : {15e-3, 30e-3}) {
            const double far = coaxialAnnuliDemagnetizingFactor(0, p, x, x + l, 0, q, 0, l);
            const double dipole = -q * q * l / (2 * x * x * x);
            std::printf("p %.2g x %.3g: far %.10g dipole %.10g ratio %.8f\n", p, x, far, dipole, far / dipole);
            EXPECT_NEAR(far, dipole, 3e-3 * std::fabs(dipole)) << p << " " << x;
        }
}

TEST(CoreAnnuli, AnnuliRaiseThePerfectlyPermeableRodTowardsTheBoundaryElementSolve)
{
    // The slices keep M uniform over each cross-section, 10.2 % below the boundary elements at 133
    // slices; coaxial annuli in each slice let M fall off towards the rod's surface, where the real
    // rod's flux leaks out. Measured (133 slices, radii r_k = R sin(pi k / 2 n), finer at the
    // surface): 96.90, 103.06, 104.83, 105.38 for 1 to 4 annuli against 107.963 (2.4 % below with
    // 4); at chi_i = 1999: 91.95, 94.67, 95.05, 95.20.
    const double bem = boundaryElementMeanMagnetization(160, 40);
    const double one = annularMeanMagnetization(267, 133, {0, kR}, 1e12);
    EXPECT_NEAR(one, slicedMeanMagnetization(267, 133, 1e12), 1e-9 * one); // one annulus: the slices
    EXPECT_NEAR(annularMeanMagnetization(267, 133, {0, kR}, 1999), slicedMeanMagnetization(267, 133, 1999), 1e-9 * one);
    double last = one, last_linear = slicedMeanMagnetization(267, 133, 1999);
    for (int nr : {2, 3, 4}) {
        std::vector<double> radii{0};
        for (int k = 1; k <= nr; ++k) radii.push_back(kR * std::sin(0.5 * kPi * k / nr));
        const double m = annularMeanMagnetization(267, 133, radii, 1e12);
        const double linear = annularMeanMagnetization(267, 133, radii, 1999);
        std::printf("%d annuli, 133 slices: <M> / H0 = %.4f (boundary elements %.4f), chi_i 1999: %.4f\n", nr, m, bem,
                    linear);
        EXPECT_GT(m, last); // a larger trial space of the same energy minimum
        EXPECT_LT(m, bem);
        EXPECT_GT(linear, last_linear);
        last = m, last_linear = linear;
    }
    EXPECT_NEAR(one / bem, 0.898, 0.002);
    EXPECT_NEAR(last / bem, 0.976, 0.002);
}

TEST(CoreAnnuli, PairWithEqualAnnuliIsThePairOfSlices)
{
    // With every annulus of a slice at the slice's M the annular rod is the sliced rod: the force
    // coefficients summed over a slice's annuli, the couplings summed over the source's annuli and
    // averaged over the target's by area, and the fields averaged by area, are the one-annulus
    // pair's (the sheets' inclusion-exclusion, the tables and the indices), in both arrangements.
    for (Arrangement arr : {Arrangement::CubeEdge, Arrangement::Coaxial}) {
        const MagnetizedCorePair one(CoilSpec{}, arr, 0.5e-3, {}, 7, 1), two(CoilSpec{}, arr, 0.5e-3, {}, 7, 3);
        ASSERT_EQ(two.slices(), 7);
        ASSERT_EQ(two.annuli(), 3);
        ASSERT_EQ(two.segments(), 21);
        const std::size_t s = 7, na = 3, n = s * na;
        const std::vector<double>& r = two.annulus_radii_m;
        auto area = [&](std::size_t a) { return (r[a + 1] * r[a + 1] - r[a] * r[a]) / (kR * kR); };
        EXPECT_NEAR(norm(two.f_ww_N - one.f_ww_N), 0, 1e-15 * norm(one.f_ww_N));
        double big_ws = 0, big_ss = 0, big_c = 0;
        for (const Vec3& f : one.slice_f_ws_N) big_ws = std::max(big_ws, norm(f));
        for (const Vec3& f : one.slice_f_ss_N) big_ss = std::max(big_ss, norm(f));
        for (double c : one.slice_coupling) big_c = std::max(big_c, std::fabs(c));
        for (std::size_t i = 0; i < s; ++i) {
            Vec3 ws;
            double h = 0, w = 0;
            for (std::size_t a = 0; a < na; ++a) {
                ws += two.slice_f_ws_N[i * na + a];
                h += area(a) * two.slice_h_per_A[i * na + a];
                w += two.slice_weight[i * na + a];
            }
            EXPECT_NEAR(norm(ws - one.slice_f_ws_N[i]), 0, 1e-12 * big_ws) << arrangementName(arr) << " " << i;
            EXPECT_NEAR(h, one.slice_h_per_A[i], 1e-6 * std::fabs(one.slice_h_per_A[i])) << i;
            EXPECT_NEAR(w, one.slice_weight[i], 1e-15);
            for (std::size_t j = 0; j < s; ++j) {
                Vec3 ss;
                double c = 0;
                for (std::size_t a = 0; a < na; ++a)
                    for (std::size_t b = 0; b < na; ++b) {
                        ss += two.slice_f_ss_N[(i * na + a) * n + j * na + b];
                        c += area(a) * two.slice_coupling[(i * na + a) * n + j * na + b];
                    }
                EXPECT_NEAR(norm(ss - one.slice_f_ss_N[i * s + j]), 0, 1e-12 * big_ss) << i << " " << j;
                EXPECT_NEAR(c, one.slice_coupling[i * s + j], 1e-9 * big_c)
                    << arrangementName(arr) << " " << i << " " << j;
            }
        }
        // The annuli carry different M. With no radial component M cannot carry flux from one
        // annulus to the next, and the end faces favour charge at their rims, so the outer annulus
        // carries most, all along the rod (measured at 0.1 A side by side, middle slice: 0.13,
        // 0.20, 0.43 Ms from the axis out), where the real rod's curl-free M is nearly uniform over
        // its middle cross-sections: docs/forces.md.
        const std::vector<double> m = two.sliceMagnetizations_A_m(0.1);
        EXPECT_GT(m[3 * na + na - 1], 2 * m[3 * na]);
    }
}
