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

} // namespace evmc::core::test
