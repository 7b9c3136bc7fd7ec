// One maneuver in an ODE world: a rigid body per cube, the magnets switched by core's phase
// schedule, the paired magnets' forces from the force law. Nothing is scripted: the mover swings
// because the forces make it.
//
// Hinges and bonds are joints created at run time (docs/preview.md, "Hinges"): the hinge pair's
// attraction makes a hinge joint on the shared edge when the Launch starts; the joint's stops at 0
// and at the maneuver's angle stand for the faces meeting. The attraction itself is applied as a
// force, so the joint only has to push: when holding the mover would need a pull (or a tilting
// moment the line contact cannot take) the hinge opens and the joint goes. The catch bond is a
// fixed joint made when the mover rests in its final pose with the catching pair attracting.
// Why joints and not box contacts: an edge rolling on an edge is the degenerate case of box-box
// contact (contacts jitter, need friction to stay put and cost time), whereas the joint keeps the
// rotation exactly on the edge, is deterministic, and its feedback still tells when the magnets
// could not have held it.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/magnet_assignment.h"
#include "evmc/core/maneuver.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

namespace evmc::preview {

struct ManeuverInput {
    const core::Lattice* before = nullptr; // the configuration the maneuver starts from
    const core::ResolvedManeuver* maneuver = nullptr;
    const core::MagnetPlan* plan = nullptr; // the magnets; may differ from core's (tests)
    int step = 0;
    double start_s = 0; // on the run's clock
};

// Problems that keep a maneuver from running in this environment (empty when it can run): the air
// table holds one layer of cubes and turns them about Z only.
std::optional<core::Message> checkEnvironment(const core::Lattice& before, const core::ResolvedManeuver& m,
                                              Environment env);

ManeuverResult simulateManeuver(const ManeuverInput& input, const SimConfig& config, const ForceLaw& law);

// Messages ODE has printed in this process so far ("LCP internal error", ...): a run should add none.
long odeMessageCount();

// The initial pose of every cube of a lattice (cell centres, orientations).
std::vector<CubePose> latticePoses(const core::Lattice& lattice, double cube_size_m);

} // namespace evmc::preview
