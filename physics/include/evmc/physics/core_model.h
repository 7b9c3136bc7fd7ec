// How the ferrite core scales the air-core force. Two models:
//  - the paper's: one effective permeability mu(I) multiplies the air-core Ampere force
//    (permeability.h holds mu(I) and its least-squares fit);
//  - a physical one (beyond the paper): the rod is magnetized by the winding's field, limited by
//    its demagnetizing factor and by saturation; a uniformly magnetized rod is equivalent to a
//    surface current sheet of M * L ampere-turns, which adds to the winding's N * I. Both coils'
//    ampere-turns grow by the same ratio, so the force grows by that ratio squared.
#pragma once

#include "evmc/physics/coil.h"

namespace evmc::physics {

// Magnetometric demagnetizing factor of a prolate spheroid of length/diameter ratio m (> 1), the
// usual stand-in for a long rod: N = (m ln(m + sqrt(m^2 - 1)) / sqrt(m^2 - 1) - 1) / (m^2 - 1).
// m = 17 (the paper's rod) gives 0.0088. m <= 1 returns 1/3 (a sphere).
double demagnetizingFactor(double length_over_diameter);

// mu_app = mu_i / (1 + N (mu_i - 1)): what a rod of initial permeability mu_i shows in a uniform field.
double apparentPermeability(double mu_initial, double demagnetizing_factor);

struct PhysicalCore {
    double demagnetizing_factor = 0;
    double apparent_mu = 0;
    double saturation_A_m = 0; // Ms = Bs / mu0

    explicit PhysicalCore(const CoilSpec& spec);

    // Magnetization of the rod at a drive current, A/m: Ms tanh(chi_app H / Ms), H = N I / l, so it
    // is linear (chi_app = mu_app - 1) at small currents and saturates smoothly at Ms.
    double magnetization_A_m(double current_A) const;
    // Force multiplier against the air-core coils: ((N I + M l) / (N I))^2 (mu_app^2 as I -> 0).
    double forceScale(double current_A) const;

    double turns = 0, length_m = 0;
};

} // namespace evmc::physics
