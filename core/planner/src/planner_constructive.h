// The constructive method's state (planner_constructive.cpp: the fill; planner_repair.cpp: what
// it does when no fill is possible). Private to the planner.
#pragma once

#include "planner_assignment.h"
#include "planner_problem.h"
#include "planner_monotone_queue.h"
#include "planner_trips.h"

#include <functional>
#include <optional>
#include <random>
#include <unordered_set>
#include <vector>

namespace evmc::core::planner_detail {

struct Candidate {
    int cost = 0;
    int slot = -1;
    int first = -1; // the cell the cube moves to first
    int move = 0;   // the forward move into `first`
};

// One attempt: the fill rounds, the stuck handling and destroy and repair (ConstructiveSettings).
class Constructive {
public:
    Constructive(Problem& p, const ConstructiveSettings& s, Watch& w, std::vector<Step>& out);

    bool run();
    bool capped() const { return capped_; }
    // The move cap refused a path at some point, also where the plan was cut back below it after.
    bool capHit() const { return capHit_; }
    void peelOrder(bool keepPlaced);

private:
    int jitter() { return s_.seed ? static_cast<int>(rng_() % static_cast<unsigned>(std::max(1, s_.jitter))) : 0; }
    // onlyCell >= 0: from that cell alone, each cube's candidate less its row's potential in the
    // type's assignment (syncAssignment(), steer()).
    void reverseSearch(int type, const std::vector<char>& art, std::vector<Candidate>& found, bool guarded,
                       int onlyCell = -1);
    // Bit k set when a face neighbour along axis k is empty (`filled` counted as occupied).
    int openAxes(int cell, int filled) const;
    bool enterable(int cell, int filled) const;
    bool keepsNeighboursEnterable(int cell) const;
    bool forwardPath(int slot, const std::function<bool(int)>& goal, std::vector<Step>& path);
    bool pathFromSearch(const Candidate& c, std::vector<Step>& path);
    bool verify(int slot, std::vector<Step>& path);
    bool park(const std::vector<char>& art);
    bool excavate(const std::vector<char>& art);
    bool relocate(const std::vector<char>& art);
    bool migrate(const std::vector<char>& art);
    // Cubes that could come into `cell` with all others in place (a reverse search from it alone):
    // calls onCube(slot, firstCell, forwardMove) for each; false from it stops.
    template <class OnCube> void arrivals(int cell, OnCube&& onCube);
    bool fill(const std::vector<char>& art, bool guarded, std::vector<Step>& best);
    // Brings type's assignment up to where the cubes stand and sets slotPot_ from it;
    // false (and no potentials) where there is none (off, or too many cubes of the type).
    bool syncAssignment(int type);
    // The fill's chosen path `best` replaced by one into the same cell from the cube the
    // assignment prefers (ConstructiveSettings::assign_permille).
    void steer(const std::vector<char>& art, bool guarded, std::vector<Step>& best);
    bool perturb(const std::vector<char>& art);
    // Which cells loosen() opens: every unfilled cell (destroy and repair), only the cavities (no
    // empty cell joins them to the outside), or the cells of cubes off the target that cannot move
    // while no cube that is needed can (all that is left to place is walled in).
    // AnyTrapped: every cube still to place that cannot move, also while others can (the stuck
    // handling's end game: a needed cube stays needed).
    enum class Holes { Unfilled, Cavities, Trapped, AnyTrapped };
    bool loosen(int radius, Holes which = Holes::Unfilled);
    // The dug-out cubes at `cells` leave the dug region (loosen()); returns how many moved.
    template <class NearHole>
    int evacuate(const std::vector<Vec3i>& cells, const std::vector<char>& outside, NearHole&& nearHole);
    bool trench(int which);
    // The unfilled cells (or held by a cube of another type) in pockets: cells within one of
    // each other (Chebyshev), flat cells (planner_pocket.cpp).
    std::vector<std::vector<int>> pocketGroups() const;
    // A hash of what stands round the cells (the 5 x 5 x 5 block round each).
    std::uint64_t surroundings(const std::vector<int>& cells) const;
    // The bounded search round the `which`-th pocket (planner_pocket.cpp).
    bool pocket(int which);
    // The `which`-th pocket dug open the way taking the target apart would reach it
    // (planner_repair.cpp).
    bool digPocket(int which);
    std::unordered_set<std::uint64_t> dugPockets_; // the surroundings of pockets dug open
    static constexpr int kPocketDigs = 64;
    static constexpr int kPockets = 16;
    static constexpr std::size_t kEndGameCells = 4;
    std::unordered_set<std::uint64_t> failedPockets_; // the surroundings of pockets the search failed on
    static constexpr int kTrenches = 12;
    static constexpr int kLoosenings = 4;
    bool commit(const std::vector<Step>& path);
    // The attempt's processor-time deadline has passed: the repairs that take many paths (trench,
    // loosen, migrate) stop there, as the rounds do (a loosening at 10,000 cubes ran 72 s on).
    bool timeUp() const { return s_.deadline_cpu_s > 0 && watch_.cpu() > replayDeadline(); }
    // The attempt's deadline less what core's replay of the plan so far takes after it
    // (ConstructiveSettings::replay_s_per_step); only where there is a deadline.
    double replayDeadline() const
    {
        return s_.deadline_cpu_s -
               replayCost_ * static_cast<double>(std::max(s_.plan_prefix + out_.size(), s_.plan_kept));
    }
    int budget() const { return s_.move_cap > 0 ? s_.move_cap - static_cast<int>(out_.size()) : 1 << 30; }

    Problem& p_;
    const ConstructiveSettings& s_;
    double replayCost_ = s_.replay_s_per_step;       // or as measured (ConstructiveSettings::measure_replay)
    std::size_t nextSample_ = replaySampleManeuvers; // the plan's length at the next measure
    std::size_t sampledUpTo_ = 0;
    double sampledCost_ = 0; // the samples' mean, each for the maneuvers since the one before
    Watch& watch_;
    std::vector<Step>& out_;
    std::mt19937 rng_;
    std::vector<int> dist_, stamp_, parent_; // the reverse searches'
    std::vector<std::uint8_t> via_;
    TripSearch trips_;           // forward searches from one cube
    MonotoneQueue reverseQueue_; // reverseSearch()'s
    std::vector<char> seal_;
    std::vector<int> excavated_; // flat cell -> times a neighbour was moved away to open it
    std::vector<int> unsealed_;  // flat cell -> times a cavity or trapped cube there was dug open (loosen)
    static constexpr int kUnseals = 2;
    std::vector<int> tabuUntil_; // flat cell -> not to be filled before this round
    int round_ = 0;
    std::vector<int> rank_; // flat cell -> priority of a target cell: higher fills first
    int maxRank_ = 0;       // flat cell -> filling it would cut empty target cells off (sealingCells)
    int epoch_ = 0;
    int maxType_ = 0;
    // Per type: its slots (rows) and target cells (columns) and their assignment (syncAssignment).
    struct TypeAssignment {
        std::vector<int> slots, cells;
        std::optional<Assignment> a;
    };
    std::vector<TypeAssignment> assign_;
    std::vector<int> rowOf_, columnOf_; // slot -> row, flat cell -> column, in their type's assignment
    // slot -> its row's potential scaled by assign_permille, in the searches' units
    std::vector<int> slotPot_;
    std::vector<char> reachable_;      // slot -> a candidate of the fill's search (the rows)
    std::vector<Candidate> bestFound_; // the candidates of the fill's chosen type
    bool capped_ = false, capHit_ = false;
};

} // namespace evmc::core::planner_detail
