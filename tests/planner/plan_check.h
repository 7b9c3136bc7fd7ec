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

// A test problem nearer SpOC-3's public problems (ISS, JWST) in what hollowProblem() leaves out,
// with the held-out problem's traits kept (ten types, hollows the target encloses with start cubes
// inside, about 1,500 cubes):
// - the target a hull (a box's shell three cells thick round rooms split by inner walls) with plates
//   and rods on its outside, each part mostly of one type (types in unequal shares, as ISS's and
//   JWST's are: 45 / 41 / 15 % and 74 / 14 / 7 / 4 / 1 / 0.3 %);
// - the start a sparse random connected shape grown from a hollow cell within the target's
//   bounding box widened by two cells (ISS's and JWST's initial.csv: 1.07 and 1.10 face contacts a
//   cube, nearly a tree, in a box one to three cells wider than the target's), the same types
//   shuffled over it.
HollowProblem hullProblem(int types, std::mt19937& rng);

} // namespace evmc::core::test
