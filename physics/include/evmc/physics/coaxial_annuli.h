// Mutual demagnetizing factors of coaxial cylinders and annuli of different radii: the radial
// refinement of the physical core's slices (core_model.h), each slice cut into coaxial annuli, each
// uniformly magnetized along the axis (docs/forces.md, 'Annuli').
#pragma once

#include <vector>

namespace evmc::physics {

// Coaxial cylinders of different radii (a radial refinement of the slices: annuli): the mutual
// potential of two coaxial discs of uniform unit surface charge, radii p and q, a distance x apart,
// U_pq(x) = (1 / 4 pi) integral over both discs of dA dA' / |r - r'|, less its value at x = 0:
// G_pq(x) = U_pq(x) - U_pq(0) = -(pi min(p, q)^2 / 2) x + integral from 0 to x of (x - t) m(t) dt,
// with U'' = m = sqrt(p q) [(2 / k - k) K(k) - (2 / k) E(k)], k^2 = 4 p q / ((p + q)^2 + t^2) (Maxwell's
// mutual inductance of two coaxial loops over mu0: both are pi p q times the integral of
// exp(-k t) J1(k p) J1(k q) dk) and U'(0) = -pi p q / 2 min / max (Weber-Schafheitlin). For p = q it
// is -(pi p^2 / 2) x N_m(x), the closed form; otherwise adaptive Gauss-Legendre to 1e-15 of the scale.
// Tabulated at x = x0 + k h, k = 0 .. count (cumulative, so a table costs about what one far value does).
// x0_m > 0 starts the table there (x = x0 + k h), for rods a distance apart.
std::vector<double> coaxialDiscPotentialTable(double p_m, double q_m, double h_m, int count, double x0_m = 0);
double coaxialDiscPotential(double p_m, double q_m, double x_m);

// The axial H averaged over the annular segment of radii [p0, p1] and axial range [a0, a1] from a
// coaxial annular segment [q0, q1] x [b0, b1] magnetized uniformly with M along the axis: -N M with
// N = [W(a1 - b1) - W(a1 - b0) - W(a0 - b1) + W(a0 - b0)] / (pi (p1^2 - p0^2) (a1 - a0)),
// W = G_p1q1 - G_p1q0 - G_p0q1 + G_p0q0 (G of a zero radius is 0): the charges +-M on the source's
// end faces, their potential integrated over the target's end faces (an annulus is a disc less a
// disc). p0 = q0 = 0 and p1 = q1 is coaxialDemagnetizingFactor.
double coaxialAnnuliDemagnetizingFactor(double p0_m, double p1_m, double a0_m, double a1_m, double q0_m, double q1_m,
                                        double b0_m, double b1_m);

} // namespace evmc::physics
