// What the preview needs from a force model: the force between two side-by-side edge magnets at a
// winding gap and a current, force_N(gap_m, current_A), like polarities (> 0 repels; unlike
// polarities get the negative). A plain callable, so the simulation does not depend on how the
// forces were obtained; paperForceLaw() adapts the force model's ForceTable (physics/).
#pragma once

#include "evmc/physics/permeability.h"

#include <functional>
#include <limits>
#include <memory>
#include <string>

namespace evmc::preview {

// The largest current of the tabulated laws' grids (the paper's driver limit, 1.2 A).
inline constexpr double kTabulatedMaxCurrent_A = 1.2;

struct ForceLaw {
    std::function<double(double gap_m, double current_A)> force_N;
    double coil_outer_radius_m = 1.8e-3; // winding outside radius: axis distance = 2 r + gap
    double mu_effective = 874;           // for reports
    std::string description;             // what produced it (the force model's key)
    // The largest current the law knows: above it a table holds F / I^2 at its last current, i.e. it
    // assumes F ~ I^2, which a saturating core does not follow. Unbounded for the paper's constant mu,
    // whose law that is.
    double max_current_A = std::numeric_limits<double>::infinity();

    explicit operator bool() const { return static_cast<bool>(force_N); }
};

// The paper's coil (800 turns of 34 AWG on a 3.25 mm Fair-Rite 77 rod) in the cube-edge
// arrangement, semi-analytic loop method, the paper's mu(1.2 A) = 874 for every current, scaled by
// `mu_scale` (Monte Carlo, calibration). Tabulated once per process on a log-spaced gap grid
// 0.2-120 mm and currents 0-1.2 A (about half a second), then shared.
ForceLaw paperForceLaw(double mu_scale = 1.0);
// The same coil and method with the physical core model (physics/core_model.h: demagnetized,
// saturating rod, nothing fitted): a force that bends down with current. Tabulated once per process.
ForceLaw physicalForceLaw();
// The same coil and method with a calibrated mu(I) (physics::calibrate's fit, `forces calibrate`'s
// coefficients) instead of one constant: F = mu(I) I^2 F_air(gap, 1 A), tabulated on a 0.05 A grid
// up to 1.2 A (the physical law too).
ForceLaw fittedForceLaw(const physics::MuModel& mu);

// A force law from any callable (tests, other coils).
ForceLaw customForceLaw(std::function<double(double gap_m, double current_A)> f, double coil_outer_radius_m,
                        std::string description);

} // namespace evmc::preview
