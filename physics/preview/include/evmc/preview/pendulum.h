// The paper's dynamic model as an independent check of the ODE hinge dynamics: two cubes as a
// 2-link pendulum, point masses m at the distal ends of massless links of length L (hinge to
// centre of mass), free in the plane (nothing pinned, as in microgravity and on the air table),
// driven by the same magnet forces at the same magnet positions on the same schedule. Written
// from Lagrange's equations in the coordinates (hinge position, two link angles) and integrated
// with classical Runge-Kutta; no ODE involved. `rigid_cubes` adds each cube's own moment of
// inertia about its centre (m a^2 / 6), which the paper's point masses leave out; with it the
// model and the ODE world describe the same bodies, so their angles must agree.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/magnet_assignment.h"
#include "evmc/core/maneuver.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"

#include <optional>
#include <vector>

namespace evmc::preview {

struct PendulumOptions {
    bool rigid_cubes = false; // false: the paper's point masses
    double dt_s = 1e-4;
    double max_s = 3;
};

struct PendulumTrace {
    std::vector<double> t_s, angle_rad; // relative angle of the mover about the hinge
    double arrival_s = -1;              // first time the angle reaches the maneuver's
    std::optional<core::Message> error;
};

// Two-cube maneuvers only (the model has two links). Runs until arrival or max_s.
PendulumTrace simulatePendulum(const core::Lattice& before, const core::ResolvedManeuver& m,
                               const core::MagnetPlan& plan, const SimConfig& config, const ForceLaw& law,
                               const PendulumOptions& options = {});

} // namespace evmc::preview
