// Method 2, the accurate reference: circular filament loops with complete elliptic integrals.
//  - The field of a circular loop (Smythe; Simpson et al., NASA 2001) in closed form with K and E.
//  - Coaxial loops: F_z = -2 pi b I2 B_rho(b, z), closed form (equals I1 I2 dM/dz of Maxwell's
//    mutual inductance; Babic & Akyel, IEEE TMAG 44(4), 2008).
//  - Any other relative pose (laterally displaced, tilted): F = I2 * integral of dl2 x B1 over
//    loop 2, one integral with a K/E kernel (as Grover's and Babic, Sirois & Akyel's formulas),
//    taken by the trapezoidal rule, which converges geometrically for this smooth periodic
//    integrand; points are doubled until two estimates agree to `rel_tol`.
#pragma once

#include "evmc/physics/vec3.h"

namespace evmc::physics {

// Complete elliptic integrals of the first and second kind, modulus k in [0, 1) (K(k), E(k) as
// std::comp_ellint_1/2 take them), by the arithmetic-geometric mean: faster than the library's
// Carlson forms and good to a few ulp.
struct EllipticKE {
    double K = 0, E = 0;
};
EllipticKE ellipticKE(double k);

struct Loop {
    Vec3 center;
    Vec3 normal{0, 0, 1}; // unit; current circulates counter-clockwise about it (right hand)
    double radius_m = 0;
    double current_A = 1;
};

// Field of a loop of radius a and current I at cylindrical (rho, z) in its own frame, tesla.
struct FieldRZ {
    double b_rho = 0, b_z = 0;
};
FieldRZ loopField(double radius_m, double current_A, double rho_m, double z_m);
Vec3 loopField(const Loop& loop, const Vec3& point_m);

// Force on loop 2 from loop 1 (air), newtons.
Vec3 coaxialLoopForce(double a_m, double b_m, double z_m, double i1_A, double i2_A); // along +z
Vec3 loopPairForce(const Loop& source, const Loop& target, double rel_tol = 1e-13);

} // namespace evmc::physics
