// The journeys pass's working state (planner_reroute.cpp, planner_rotate.cpp; docs/planner.md):
// a complete plan as trips between rest cells, some cubes' journeys taken out of it and put back
// in as new trips where the whole plan gets cheapest.
#pragma once

#include "planner_assignment.h"
#include "planner_problem.h"
#include "planner_step_check.h"
#include "planner_trips.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <unordered_map>
#include <vector>

namespace evmc::core::planner_detail::reroute {

using Cost = long long;
// No way: far above any plan's cost, and a sum of one per trip stays far below the type's limit.
constexpr Cost kNone = Cost{1} << 40;
constexpr Cost kHuge = Cost{1} << 60;

inline int stepCost(const Step& s) { return kMoveCost + (s.traversal ? kTraversalCost : 0); }

// The points a cube's new trip is tried at, at most this many (spread evenly over the plan).
constexpr std::size_t kMaxPoints = 64;
// The cells a journey re-planned in two trips may wait on: the nearest this many to where it ends.
constexpr std::size_t kWaitCells = 8;
// Swaps are tried for pairs whose L1 travel grows by at most this (more costs time that restarts
// use better: ISS at 20 s, seeds 1-4, 525 commands on average with 6).
constexpr int kSwapSlack = 2;
// The most cubes whose journeys are taken out at once (re-assigned along a cycle; four rather
// than three: ISS at 60 s, seeds 1-3, 413 commands on average against 416, one run each).
constexpr std::size_t kMaxTaken = 4;
// Rotations of end cells are looked for among the cubes whose end cells are nearest (this many
// per cube; ISS at 60 s: about 1,000-2,000 cycles of three or four with L1 falling).
constexpr std::size_t kNearEnds = 10;

struct Trip {
    int slot = -1;
    std::vector<Step> steps;
    // The box round the cells its moves start from (Rerouter::boxes()): the move rules look at
    // cells within two of where a move starts (planner_grid.h), so a cube that stands elsewhere
    // farther than that from the box changes no move of the trip.
    Vec3i lo{}, hi{};
    int from() const { return steps.front().from; }
    int to() const { return steps.back().to; }
    Cost cost() const
    {
        Cost c = 0;
        for (const Step& s : steps) c += stepCost(s);
        return c;
    }
};

// A cube taken out of the plan, standing on a cell.
struct Stand {
    int slot = -1;
    int cell = -1;
};

// The other trips with the taken-out cubes standing somewhere: each trip's cost and, when its own
// moves do not hold there, the trip that replaces it.
struct Phase {
    std::vector<Cost> cost;
    std::vector<std::vector<Step>> repaired; // empty: the trip's own moves
    std::vector<Cost> prefix;                // prefix[t]: the trips before t
    Cost suffix(std::size_t t) const { return prefix.back() - prefix[t]; }
};

// A new trip at point t (before the other trips' trip t).
struct Insertion {
    Cost cost = kNone;
    std::vector<Step> trip;
};

// A trip to put in: its ends and where the cubes taken out stand meanwhile (it among them).
struct Leg {
    int from = -1, to = -1;
    std::vector<Stand> stands;
};

// Two trips put in, at points t1 <= t2.
struct Choice {
    std::size_t t1 = 0, t2 = 0;
    Insertion first, second;
};

class Rerouter {
public:
    Rerouter(const Problem& base, Watch& watch, double deadline, const std::vector<Step>& steps)
        : base_(base), watch_(watch), deadline_(deadline), check_(base.grid), scratch_(base)
    {
        for (const Step& s : steps) {
            if (plan_.empty() || plan_.back().slot != s.slot) plan_.push_back({s.slot, {}});
            plan_.back().steps.push_back(s);
        }
        for (const Trip& t : plan_) cost_ += t.cost();
        boxes();
    }

    bool timeUp() const { return watch_.cpu() > deadline_ || watch_.cancelled(); }
    std::vector<Step> steps() const;
    std::size_t trips() const { return plan_.size(); }
    std::size_t maneuvers() const;

    std::size_t tripsOf(int a) const;
    // Each cube's trips' cost, summed (0: it does not move).
    std::vector<Cost> journeyCosts() const;
    int endOf(int a) const;
    // The cube's journey as it stands (its trips' rest cells and lengths), hashed.
    std::uint64_t journeyKey(int a) const;
    // Cube a's trips i to j - 1 replaced by one trip from where the first starts to where the
    // last ends, put in where the plan gets cheapest between a's trips i - 1 and j. True when it
    // got cheaper (maneuvers, then traversals).
    bool shortcut(int a, std::size_t i, std::size_t j);
    // Cubes a and b (of one type) exchange their end cells, each in one trip from its start. True
    // when the plan got cheaper.
    bool swap(int a, int b);
    // Cubes `cubes` (2 to kMaxTaken, of one type) end on `ends` (their end cells in another
    // order), each in one trip from its start, in the order and at the points where the plan gets
    // cheapest. True when the plan got cheaper.
    bool reassign(const std::vector<int>& cubes, const std::vector<int>& ends);
    // Cube a's trips i to j - 1 replaced by two, by way of one of the `cells` empty cells off the
    // target nearest to where the last ends. True when the plan got cheaper.
    bool repark(int a, std::size_t i, std::size_t j, std::size_t cells);

    // Commits so far; changedNear(a, since, margin): a commit after `since` changed a cell (a
    // cell of a trip that is no longer in the plan, or is new) within `margin` of the box round
    // cube a's journey (its start and its trips' cells).
    int commits() const { return commits_; }
    // Tests: the re-pathed trips' searches capped (limitRepairs(), on by default) or not, and the
    // cells all searches have taken from their queues.
    void capRepairs(bool on) { capRepairs_ = on; }
    // Tests: trips far from the cubes taken out taken as they are (on by default) or replayed move
    // by move, and the connectivity checks so far.
    void skipFarTrips(bool on) { skipFar_ = on; }
    // Tests: the leading phases cut at their first trip with no way (on by default).
    void cutLeading(bool on) { cutLeading_ = on; }
    // Tests: the outcomes of trips with one cube taken out kept until the next commit (on by default).
    void keepOutcomes(bool on)
    {
        memo_ = on;
        memos_.clear();
    }
    std::size_t connectivityChecks() const { return check_.checks(); }
    std::size_t expanded() const { return search_.expanded(); }
    bool changedNear(int a, int since, int margin) const;

private:
    // The plan without a's trips i to j - 1 and without the trips of `whole` (at most
    // kMaxTaken - 1 cubes); the window of points where the new trips may go (lo_, hi_) and the
    // cells a stands on at its ends.
    void split(int a, std::size_t i, std::size_t j, const std::vector<int>& whole, int& restBefore, int& restAfter);
    // The trips taken out cost taken_; the new ones at least `least`. A trip of the others re-pathed
    // round the cubes taken out that costs more than its own moves by what the plan can gain at
    // most (taken_ - least) leaves the plan no cheaper (unless re-pathing makes other trips
    // cheaper than their own moves, which is rare), so its search stops there: a search that
    // finds no way round, uncapped, spreads over every cell the cube can reach.
    void limitRepairs(Cost least) { slack_ = capRepairs_ ? std::max<Cost>(0, taken_ - least) : kNone; }
    // The scratch problem at the plan's start.
    void reset();
    // Takes the cubes of `stands` off the grid (where they are as the plan's moves left them).
    void unplace(const std::vector<Stand>& stands);
    // Stands the cubes of `stands` on their cells when those are free; false otherwise.
    bool place(const std::vector<Stand>& stands);
    void lift(const std::vector<Stand>& stands);
    // Moves a trip's cube from its first cell to its last (the configuration between trips).
    void jump(const Trip& t);
    // The shortest trip of the cube at `from` to `to` in the scratch configuration, no dearer
    // than maxCost, when it may leave.
    // `connected`: the others are known to stay connected without it here.
    bool shortest(int from, int to, Cost maxCost, std::vector<Step>& out, Cost& cost, bool connected = false);
    // The other trips' costs with the cubes of `stands` standing on their cells within the window.
    // `leading`: the costs are used only before the first new trip (the cubes have not left
    // where they stand), so a trip with no way there closes every later point and the trips
    // after it are left without a way too (cutLeading(), on by default).
    Phase phase(const std::vector<Stand>& stands, bool leading = false);
    // The trips from `from` to `to` at every point, the cubes of `stands` (the one travelling at
    // `from` among them) where they stand; limit[t] caps the cost at point t (below 0: skip).
    std::vector<Insertion> insertions(int from, int to, const std::vector<Stand>& stands,
                                      const std::vector<Cost>& limit);
    // The cheapest two trips, `first` at t1 and `second` at t2 >= t1 within the window, the
    // others' costs from `before` until t1, `between` until t2 and `after` from there; when
    // cheaper than bestCost, lowers it and sets `choice`.
    bool twoTrips(const Phase& before, const Leg& first, const Phase& between, const Leg& second, const Phase& after,
                  Cost& bestCost, Choice& choice);
    void assemble(const Phase& before, std::size_t t1, const Insertion& first, const Phase* between, std::size_t t2,
                  const Insertion* second, const Phase& after);
    // The plan becomes `next` (trips of one cube that now follow each other joined).
    void commit(std::vector<Trip>& next);
    // The plan's trips' boxes (Trip::lo, hi), and whether `cell` is farther than the move rules
    // look (two cells) from trip t's.
    void boxes();
    bool farFrom(const Trip& t, int cell) const
    {
        const Vec3i c = base_.grid.cell(cell);
        auto out = [](int v, int lo, int hi) { return v < lo - 2 || v > hi + 2; };
        return out(c.x, t.lo.x, t.hi.x) || out(c.y, t.lo.y, t.hi.y) || out(c.z, t.lo.z, t.hi.z);
    }
    Cost bound(int from, int to) const
    {
        return Cost{fewestManeuvers(base_.grid.cell(from), base_.grid.cell(to))} * kMoveCost;
    }

    const Problem& base_;
    Watch& watch_;
    double deadline_;
    StepCheck check_;
    TripSearch search_;
    Problem scratch_;
    std::vector<Trip> plan_;
    // The other trips (pointing into plan_, until the next commit) and what each costs.
    std::vector<const Trip*> others_;
    std::vector<Cost> othersCost_;
    // Per other trip, its index in the plan; per trip of the plan, whether the 3x3x3 block round
    // where it starts shows a way round its cube in the plan as it is (-1: not asked yet; cubes
    // standing elsewhere farther than the move rules look leave the block as it is there).
    std::vector<std::size_t> planIndex_;
    std::vector<signed char> aroundOk_;
    // The cells the cubes taken out (wasSlot_, -1: none) stood on at each of the other trips in the
    // plan as it is: a trip whose taken-out cubes stand there sees the configuration it was planned in.
    std::vector<std::array<int, kMaxTaken>> was_;
    std::array<int, kMaxTaken> wasSlot_{};
    std::size_t lo_ = 0, hi_ = 0;
    Cost cost_ = 0;
    Cost taken_ = 0, slack_ = kNone;
    bool capRepairs_ = true, skipFar_ = true;
    std::vector<int> changedAt_;
    int commits_ = 0;
    // What a trip of the plan as it is does with one cube taken out standing on a cell (the
    // configurations the plan's otherwise), kept until the next commit or another cube is taken
    // out: each span of a cube's journey tried sees the trips between its trips with the cube on
    // the same rest cells.
    struct Outcome {
        bool known = false, held = false, behind = false;
        Cost cost = kNone, cap = 0; // the re-path's cost (kNone: none within cap)
        std::vector<Step> repaired;
    };
    // The trip's index in the plan, the cell and the cube in one key (false: out of its range).
    static bool memoKey(std::size_t trip, const Stand& s, std::uint64_t& key)
    {
        static_assert(Grid::kMaxCells <= std::int64_t{1} << 24);
        if (trip >= std::size_t{1} << 24 || s.slot < 0 || s.slot >= 1 << 16 || s.cell < 0) return false;
        key = (static_cast<std::uint64_t>(trip) << 40) | (static_cast<std::uint64_t>(s.cell) << 16) |
              static_cast<std::uint64_t>(s.slot);
        return true;
    }
    std::unordered_map<std::uint64_t, Outcome> memos_;
    int memoCube_ = -1;
    bool memo_ = true;
    bool cutLeading_ = true;
};

// Rotations of the end cells of three or four cubes of a type along cycles, tried where no one
// cube and no pair gets cheaper (planner_rotate.cpp); improved() after each. True when one made
// the plan cheaper.
bool rotateEnds(Rerouter& r, const Problem& p, Watch& watch, int before, const std::function<void()>& improved);

} // namespace evmc::core::planner_detail::reroute
