// The loop method for whole coils: every turn as a circular loop at its mean axial position, every
// turn pair's force from loop_force.h. When both coils' axes point the same way and their turns
// have the same pitch (identical coils in the presets), a turn pair's force depends only on the
// turn-index difference, so T^2 pairs reduce to 2T - 1 differences weighted by their counts, and
// the mirror symmetry through the turn plane gives f(-d) from f(d) (axial component flipped).
#pragma once

#include "evmc/physics/pair_geometry.h"

#include <optional>
#include <vector>

namespace evmc::physics {

struct LoopOptions {
    double rel_tol = 1e-12; // quadrature tolerance per loop pair
    int threads = 0;        // 0: all hardware threads
    bool use_symmetry = true;
    // A helix also carries its current along the axis (I per layer, alternating with the layers):
    // added as line currents on the axes, so the method models the same wire path as the
    // Ampere helix. Off: pure loop stacks (the Ampere method's Loops shape).
    bool include_axial_current = true;
};

struct LoopResult {
    Vec3 force_on_2_N; // air core
    long loop_pairs_evaluated = 0;
};

// Force on coil 2 from coil 1 with the pair's currents, air core. The pair must be valid.
LoopResult loopMethodForce(const PairGeometry& pair, const LoopOptions& options = {});

// Coaxial circular loops evenly spaced along a coil's axis (coil frame: axial positions from the
// pose's centre): a winding layer's turns, or a current sheet cut into loops.
struct LoopStack {
    double radius_m = 0;
    double first_axial_m = 0;
    double pitch_m = 0;
    int count = 0;
};

// Force on the loops of coil 2 from those of coil 1, each loop carrying its coil's current, air.
// Stacks of one pitch on parallel axes take the index-difference shortcut.
LoopResult loopStacksForce(const std::vector<LoopStack>& coil1, const CoilPose& pose1, double current1_A,
                           const std::vector<LoopStack>& coil2, const CoilPose& pose2, double current2_A,
                           const LoopOptions& options = {});

// The same force split by groups of loops: loop i of stack 1 belongs to group group1[i] (0 ..
// groups1 - 1), loop j of stack 2 to group2[j]; element g1 * groups2 + g2 of the result is the force
// on the loops of group g2 from those of group g1, every loop at 1 A. (A graded magnetization: a
// rod's sheet is cut into slices of loops, each slice with its own M.) Stacks of one pitch on
// parallel axes take the index-difference shortcut, so it costs what loopStacksForce costs.
std::vector<Vec3> loopStackGroupForces(const LoopStack& stack1, const CoilPose& pose1, const std::vector<int>& group1,
                                       int groups1, const LoopStack& stack2, const CoilPose& pose2,
                                       const std::vector<int>& group2, int groups2, const LoopOptions& options = {});

} // namespace evmc::physics
