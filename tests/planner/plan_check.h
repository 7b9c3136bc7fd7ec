// Shared by the planner tests: replays a plan with core's rules and checks it step by step, and
// builds random connected shapes.
#pragma once

#include "evmc/planner/planner.h"

#include <random>
#include <string>

namespace evmc::core::test {

// Empty when the plan replays legally, keeps the cubes connected after every step and ends with
// every cube on a target cell (of its type when useTypes); otherwise what went wrong.
std::string checkPlan(const Lattice& start, const PlanResult& r, bool useTypes, bool mustReach = true);

// A random face-connected shape of n cubes grown from the origin (cube IDs 1..n, types 0).
Lattice randomShape(int n, std::mt19937& rng);

Lattice loadShape(const std::string& relativePath); // relative to the source tree

// A test problem with the traits of SpOC-3's held-out problem (which stays out of the
// repository): `types` cube types in equal shares, shuffled on each side; the target a solid box
// of side `side` with `cavities` small hollows inside (cells it encloses, listed in `hollow`); the
// start a random connected shape of as many cubes grown from a hollow cell, so start cubes sit in
// the hollows the target encloses.
struct HollowProblem {
    Lattice start;
    std::vector<TargetCell> target;
    std::vector<Vec3i> hollow;
};
HollowProblem hollowProblem(int side, int cavities, int types, std::mt19937& rng);

} // namespace evmc::core::test
