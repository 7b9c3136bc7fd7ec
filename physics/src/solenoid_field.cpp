#include "evmc/physics/solenoid_field.h"

#include "evmc/physics/vec3.h"

#include <cmath>

namespace evmc::physics {

double bulirschCel(double kc, double p, double c, double s)
{
    // Bulirsch (1969), as printed by Derby & Olbert (2010), appendix: Landen/Gauss iterations
    // that converge quadratically. p <= 0 takes the Cauchy principal value.
    constexpr double tol = 1e-15;
    double k = std::fabs(kc), pp = p, cc = c, ss = s, em = 1;
    if (p > 0) {
        pp = std::sqrt(p);
        ss = s / pp;
    } else {
        double f = kc * kc, q = 1 - f;
        const double g = 1 - pp;
        f -= pp;
        q *= ss - c * pp;
        pp = std::sqrt(f / g);
        cc = (c - ss) / g;
        ss = -q / (g * g * pp) + cc * pp;
    }
    double f = cc;
    cc += ss / pp;
    double g = k / pp;
    ss = 2 * (ss + f * g);
    pp += g;
    g = em;
    em += k;
    double kk = k;
    for (int i = 0; i < 60 && std::fabs(g - k) > g * tol; ++i) {
        k = 2 * std::sqrt(kk);
        kk = k * em;
        f = cc;
        cc += ss / pp;
        g = kk / pp;
        ss = 2 * (ss + f * g);
        pp += g;
        g = em;
        em += k;
    }
    return 0.5 * kPi * (ss + cc * em) / (em * (em + pp));
}

SheetField sheetEnd(double a, double k_A_m, double rho, double z)
{
    // Derby & Olbert eq. 7-8 with B0 = mu0 n I / pi, n I = K: one of the two end terms.
    const double b0 = kMu0 * k_A_m / kPi;
    rho = std::fabs(rho);
    const double gamma = (a - rho) / (a + rho);
    const double d = std::sqrt(z * z + (rho + a) * (rho + a));
    const double kc = std::sqrt((z * z + (a - rho) * (a - rho)) / (z * z + (a + rho) * (a + rho)));
    SheetField f;
    // B_rho vanishes on the axis; cel(kc, 1, 1, -1) is finite there (kc = 1).
    f.b_rho_T = b0 * a / d * bulirschCel(kc, 1, 1, -1);
    f.b_z_T = b0 * a / (a + rho) * z / d * bulirschCel(kc, gamma * gamma, 1, gamma);
    return f;
}

SheetField sheetField(double a, double b, double k_A_m, double rho, double z)
{
    const SheetField p = sheetEnd(a, k_A_m, rho, z + b), m = sheetEnd(a, k_A_m, rho, z - b);
    return {p.b_rho_T - m.b_rho_T, p.b_z_T - m.b_z_T};
}

} // namespace evmc::physics
