// The automatic reconfiguration planner: from a start configuration to a target shape with the
// same number of cubes, as a sequence of maneuver requests that core's rules (maneuver.h) accept
// one after the other.
//
// Method (docs/planner.md). The constructive method, for any size: repeatedly move one cube that is
// no articulation point along a shortest legal path over the fixed others into an unfilled target
// cell (deepest cells first, never walling another in), found by one reverse search from all
// unfilled cells at once; because the others stay put while one cube travels, every intermediate
// configuration stays face-connected. No cube stops where it would seal target cells off. The
// build order is by depth, or the reverse of taking the target apart; stuck attempts take cubes out
// again around what is left (trenches, loosening). It runs forwards and backwards (target to
// start, reversed: moves are reversible) with restarts; a backward attempt that falls short is
// joined to the start by a forward "bridge" plan to where it ended, and a forward one is planned on
// from where it stopped. Small cases (up to PlanOptions::search_max_cubes) then get a beam search
// over whole cube trips and a weighted A* over single maneuvers, bounded by the best plan so far;
// large ones restarts, windows of a few trips re-planned by that beam search, and merges of a
// cube's trips, with the time left.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/maneuver.h"
#include "evmc/core/message.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace evmc::core {

struct TargetCell {
    Vec3i cell;
    int type = 0; // the cube type the cell needs when PlanOptions::use_types is set
    bool operator==(const TargetCell&) const = default;
};

struct PlanProgress {
    int matched = 0;        // cubes on a target cell (of their type)
    int total = 0;          // cubes
    int maneuvers = 0;      // maneuvers planned so far
    int best_plan = 0;      // maneuvers of the best complete plan so far (0: none yet); shortening lowers it
    double elapsed_s = 0;   // wall-clock time
    double processor_s = 0; // processor time, what the budget counts
};

struct PlanOptions {
    bool anywhere = false;  // place the target at the translation that overlaps the start most
    bool use_types = false; // a target cell counts only with a cube of its type
    int move_cap = 0;       // at most this many maneuvers (0: no cap)
    // Cases with at most this many cubes get the search on top of the constructive plan.
    int search_max_cubes = 40;
    // The whole budget, in processor time of the process (std::clock), so plans do not depend on
    // how busy the machine is (the wall time is longer on a busy machine). Shares (docs/planner.md):
    // building a complete plan may use all of it; large cases stop building at the first complete
    // plan, small ones once 5 % of it is spent; with 100 s or more the attempts get a sixth first,
    // then, if they fell short, clearing the target first an eighth (at most 30 s) and a quarter
    // (at most 60 s), and what that leaves goes back to building. Whatever building leaves goes
    // into shortening the plan (search for small cases; large ones: restarts, re-planned windows of
    // trips, merging and re-planning trips), which also ends when it finds nothing more.
    double time_s = 20.0;
    unsigned seed = 1; // tie-breaks of the constructive method (restarts vary it)
    // Called now and then from the planning thread; returning false cancels.
    std::function<bool(const PlanProgress&)> progress;
    // Another thread may set this to cancel.
    const std::atomic<bool>* cancel = nullptr;
};

enum class PlanStatus : std::uint8_t {
    Reached,    // the plan ends exactly in the target
    CapReached, // the move cap stopped it; the plan gets as close as it did
    Stuck,      // no legal way on was found; the plan gets as close as it did
    Cancelled,  // cancelled; the plan so far is kept
    BadInput    // see PlanResult::message
};

struct PlanResult {
    PlanStatus status = PlanStatus::BadInput;
    std::vector<ManeuverRequest> steps;    // cube, axis, direction (the pivot follows from occupancy)
    std::vector<TargetCell> placed_target; // the target where it was placed
    Vec3i translation;                     // placed_target = target + translation
    Lattice final;                         // the configuration after the last step
    int matched = 0;                       // cubes on a target cell (of their type) at the end
    int total = 0;
    int pivots = 0, traversals = 0;
    std::string method;      // "constructive" or "search"
    double elapsed_s = 0;    // wall-clock time
    double processor_s = 0;  // processor time, what PlanOptions::time_s counts
    int first_plan = 0;      // maneuvers of the first complete plan (before shortening)
    double first_plan_s = 0; // processor time when it was there
    Message message;         // for BadInput, or a note on Stuck
    bool reached() const { return status == PlanStatus::Reached; }
};

const char* planStatusName(PlanStatus s); // "reached", "cap reached", "stuck", "cancelled", "bad input"

// The target as cells with types (type 0 when the cubes carry none).
std::vector<TargetCell> targetFromLattice(const Lattice& shape);

PlanResult plan(const Lattice& start, const std::vector<TargetCell>& target, const PlanOptions& options = {});

// Where plan() puts the target: translated by the best translation when options.anywhere is set
// (the one that puts most target cells on start cubes), else as given; types kept only with
// options.use_types. `translation` (optional) receives the vector.
std::vector<TargetCell> placeTarget(const Lattice& start, const std::vector<TargetCell>& target,
                                    const PlanOptions& options, Vec3i* translation = nullptr);

// Shortens a legal plan by dropping round trips: when a cube comes back to a cell it stood on, its
// moves in between go, if the rest still replays legally (core's rules) to the same final
// configuration. Largest trips first, until none is left, `budget_s` of processor time is spent or
// `cancel` is set. Returns how many maneuvers went; a plan that does not replay is left alone.
// plan() applies it to every complete plan.
int dropRoundTrips(const Lattice& start, std::vector<ManeuverRequest>& steps, double budget_s = 1.0,
                   const std::atomic<bool>* cancel = nullptr);

// A lower bound on the maneuvers of any plan from `start` to `target` (placed where it stands):
// the cubes not yet in place matched to the free target cells (of their type when useTypes) by a
// minimum-cost assignment, a pair costing max(Linf, ceil(L1 / 2)) (one maneuver changes a cell by
// at most one along any axis and two in L1). The assignment is cubic in the cubes of a type: -1
// above kMaxBoundCubesPerType of them, or when the counts do not match.
constexpr std::size_t kMaxBoundCubesPerType = 4000;
long long maneuverLowerBound(const Lattice& start, const std::vector<TargetCell>& target, bool useTypes);

// The same bound for where a plan takes each cube: the sum over the cubes of `start` of max(Linf,
// ceil(L1 / 2)) from its cell to its cell in `end` (the cube of the same ID), -1 when a cube is
// missing there. A plan's maneuvers less this are what its paths take beyond the bound; this less
// maneuverLowerBound() is what its choice of which cube goes to which cell costs at that bound.
long long endCellsLowerBound(const Lattice& start, const Lattice& end);

// Cubes of `lattice` on a cell of `target` (of their type when useTypes).
int countMatched(const Lattice& lattice, const std::vector<TargetCell>& target, bool useTypes);

} // namespace evmc::core
