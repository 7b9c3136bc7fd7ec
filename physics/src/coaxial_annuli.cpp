#include "evmc/physics/coaxial_annuli.h"

#include "evmc/physics/core_model.h"
#include "evmc/physics/loop_force.h"
#include "evmc/physics/vec3.h"

#include <algorithm>
#include <cmath>

namespace evmc::physics {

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

std::vector<double> coaxialDiscPotentialTable(double p, double q, double h, int count, double x0)
{
    std::vector<double> g(std::size_t(std::max(count, 0)) + 1, 0.0);
    if (!(p > 0) || !(q > 0)) return g; // a disc of no area
    x0 = std::max(x0, 0.0);
    if (p == q) {
        for (int k = 0; k <= count; ++k) {
            const double x = x0 + k * h;
            g[std::size_t(k)] = x > 0 ? -0.5 * kPi * p * p * x * cylinderDemagnetizingFactorClosedForm(p, x) : 0;
        }
        return g;
    }
    const double lo = std::min(p, q), scale = 0.5 * kPi * lo * lo; // the integral of m over [0, infinity)
    Moments acc;
    auto add = [&](double t0, double t1) {
        const Moments step = adaptiveMoments(p, q, t0, t1, gauss10(p, q, t0, t1), 1e-15 * scale, 0);
        acc.m0 += step.m0;
        acc.m1 += step.m1;
        return -scale * t1 + t1 * acc.m0 - acc.m1;
    };
    // Up to x0 in steps of about h (m peaks within |p - q| of 0), then the table.
    const int lead = x0 > 0 ? std::max(1, int(std::ceil(x0 / std::max(h, 1e-12)))) : 0;
    for (int k = 1; k <= lead; ++k) g[0] = add(x0 * (k - 1) / lead, x0 * k / lead);
    for (int k = 1; k <= count; ++k) g[std::size_t(k)] = add(x0 + (k - 1) * h, x0 + k * h);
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

} // namespace evmc::physics
