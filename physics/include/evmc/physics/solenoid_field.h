// The field of an ideal solenoid (a finite cylindrical current sheet) anywhere, in closed form with
// Bulirsch's generalized complete elliptic integral (Derby & Olbert, "Cylindrical magnets and ideal
// solenoids", Am. J. Phys. 78, 229 (2010), eqs. 7-8 and appendix). A uniformly magnetized rod is
// such a sheet (surface current density M), and a close-wound winding layer is one to a very good
// approximation when the field is wanted a wire diameter or more from the wire (the core model
// averages it over the rod inside the winding).
#pragma once

namespace evmc::physics {

// Bulirsch's cel(kc, p, c, s) = integral over [0, pi/2] of (c cos^2 + s sin^2) /
// ((cos^2 + p sin^2) sqrt(cos^2 + kc^2 sin^2)); cel(kc, 1, 1, 1) = K(k), cel(kc, 1, 1, kc^2) =
// E(k) with k^2 = 1 - kc^2. kc != 0.
double bulirschCel(double kc, double p, double c, double s);

struct SheetField {
    double b_rho_T = 0, b_z_T = 0;
};

// Field of a cylindrical current sheet of radius a, from z = -half_length to +half_length, surface
// current density K (A/m, circulating counter-clockwise about +z), at cylindrical (rho, z) in its
// own frame. Finite everywhere except on the sheet itself (rho = a inside its length).
SheetField sheetField(double radius_m, double half_length_m, double surface_current_A_m, double rho_m, double z_m);

// One end's term of it: sheetField(a, b, K, rho, z) = sheetEnd(a, K, rho, z + b) - sheetEnd(a, K, rho, z - b),
// so a sheet cut into slices needs one term per cut. Its z part is odd in z.
SheetField sheetEnd(double radius_m, double surface_current_A_m, double rho_m, double z_m);

} // namespace evmc::physics
