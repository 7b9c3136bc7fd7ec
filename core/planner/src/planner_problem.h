// A planning problem on the grid: cubes in slots, the target as the type each cell wants, and the
// methods that solve it (constructive for any size, search for small cases).
#pragma once

#include <atomic>
#include "planner_grid.h"

#include "evmc/planner/planner.h"

#include <chrono>
#include <ctime>
#include <functional>
#include <random>

namespace evmc::core::planner_detail {

// A test hook: when set, plan() hands it the finished plan just before replaying it with core's
// rules, so a test can feed that guard an illegal plan. Never set outside tests.
extern std::function<void(std::vector<ManeuverRequest>&)> beforeCoreReplay;

// Test seams for the budget: what plan() reserves from it for core's replay of its plan after a
// deadline (measured on the run: seconds per maneuver of core's replay, times the maneuvers; a
// test may change reserve_s, which is then taken), and how many whole plans core has replayed for
// plan() and the plans it makes on the way (every replay goes through one helper, replayByCore(),
// which counts those of whole plans). Never set outside tests.
struct ReplayReserve {
    double per_maneuver_s = 0; // core's replay, measured on a prefix of the plan
    std::size_t maneuvers = 0; // the first complete plan's length
    double reserve_s = 0;      // taken from the budget
    double until_s = 0;        // the deadline of what comes before the replay
    double budget_s = 0;
};
extern std::function<void(ReplayReserve&)> onReplayReserve;
struct ConstructiveSettings;
// Test seam: called as each attempt of the constructive method ends (its level: 0 the plan's own
// attempts, 1 and more continuations and bridges; its number in the level; whether it ran
// backwards; the cubes it placed). Never set outside tests.
extern std::function<void(int level, int attempt, bool backward, int placed)> onAttemptEnd;
// Test seam: called as each attempt starts, with its settings (the same level and number as
// onAttemptEnd). Never set outside tests.
extern std::function<void(int level, int attempt, bool backward, const ConstructiveSettings&)> onAttemptStart;
// Atomic: plans run on worker threads too (the window's plan dialog).
extern std::atomic<long> coreReplays;
// Test seams: plan() clears the target first at any budget (not only from 100 s on; larger than a
// search case), without its own attempts before; and what each planOnce() gives its attempts as
// core's replay cost per maneuver (Solver::replayCost; whether it is plan()'s own, which may clear
// the target first, not one of the clearing's phases or its continuation). Never set outside tests.
extern bool clearFirstAtAnyBudget;
// Test seams: plan() may clear the target first at any budget, its attempts before clearing
// running as they would; and the cubes above which a target enclosing hollows with start cubes in
// them is cleared at once, and a clearing that falls short is not followed by a hollow-free one
// (very large cases; 5,000, as kDigPocketsMinCubes); and the cubes from which such a target is
// cleared with no attempts before clearing, a clearing that falls short still followed by a
// hollow-free one (1,000). Never set outside tests.
extern bool clearingAtAnyBudget;
extern int clearAtOnceMinCubes;
extern int clearFirstMinCubes;
// Test seam: from as many cubes as clearFirstMinCubes, where a hollow-free clearing may follow the
// first clearing (start cubes in the target's hollows, not cleared at once), the first clearing's
// build gives up when its first forward attempt leaves more than one cube in this many still to
// place (0: never). 200 unless set; never set outside tests.
extern int clearingGiveUpShare;
// Test seam: plan() runs only its first attempt (Solver::firstOnly, as the clearing's first phase
// does), so that what it returns is that attempt's plan, whatever the machine's speed. Never set
// outside tests.
extern bool planFirstAttemptOnly;
// Called with each clearing of the target plan() runs (whether its cleared shape was hollow-free,
// and what it placed; -1 when none was formed). Never set outside tests, and only while no plan()
// runs.
extern std::function<void(bool hollowFree, int placed)> onClearing;
// Called as a clearing's build starts: the processor time its cleared shape and first phase took,
// that phase's share, and the build's own time (its share and what the first phase left). Never
// set outside tests.
extern std::function<void(double firstPhase_s, double clear_s, double build_s)> onClearingBuild;
extern std::function<void(bool mayClear, double replayCost)> onSolverReplayCost;
// Called as each pass of a large case's windows and journeys in turn ends (the first complete
// plan's, and a restart's): a window pass (`windows`, its round) or a journeys pass (whether it had
// a stall rule, and the rule's rate in maneuvers a second), and the plan's length after it. Never
// set outside tests.
extern std::function<void(bool windows, int round, bool stallRule, double min_per_s, std::size_t maneuvers)>
    onShorteningPass;
// How many maneuvers of an attempt's plan core's replay cost is measured on, and the plan's length
// at the first measure (ConstructiveSettings::measure_replay); a test may make it smaller.
extern std::size_t replaySampleManeuvers;
// The first forward attempt's continuation runs at once for this share of the time that attempt
// took (at least half a second); a test may make it smaller, so that where the continuation
// completes does not hang on the machine's speed.
extern double continuationSliceShare;
// Called as the rest of the first forward attempt's continuation starts (after the first
// backward attempt and its bridge; with Solver::sweep, after the second round), with the number
// of attempts of that level done (-1: after the attempts, where the second round did not run or
// not to its end). Never set outside tests.
extern std::function<void(int level, int attempts)> onRestOfTheContinuation;

struct Problem {
    explicit Problem(Grid g) : grid(std::move(g)) {}
    Grid grid;
    std::vector<int> cell_of; // slot -> flat cell
    std::vector<int> type_of; // slot -> type (0 when untyped)
    std::vector<int> id_of;   // slot -> cube ID
    std::vector<int> want;    // flat cell -> type the cell needs, -1 off the target
    std::vector<int> depth;   // flat cell -> steps inside the target to its surface (target cells)
    int max_depth = 0;

    bool matched(int slot) const { return want[cell_of[slot]] == type_of[slot]; }
    int countMatched() const;
    void move(const Step& s); // applies one step
    void undo(const Step& s);
    void computeDepth(const std::vector<int>& targetCells);
};

// Polls cancellation and reports progress at most every few milliseconds.
class Watch {
public:
    Watch(const PlanOptions& o, int total) : options_(o), total_(total), start_(std::chrono::steady_clock::now()) {}
    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    // Processor time of this process since the start: the budgets count this, so a busy machine
    // gets the same plans, only later. Read from the process clock at most once per kCpuRefresh
    // of wall time, so at most that late: std::clock() is a system call (2.4 us on the
    // development machine, against 0.05 us for the steady clock), and the searches ask after
    // every state or cell (migrate() once per grid cell: at 10,000 cubes that was nearly all of
    // its 190 ms per call, and a quarter of a pocket search's half second).
    double cpu() const
    {
        const auto now = std::chrono::steady_clock::now();
        if (now - cpuReadAt_ >= kCpuRefresh) {
            cpuReadAt_ = now;
            cpuSeen_ = static_cast<double>(std::clock() - cpuStart_) / CLOCKS_PER_SEC;
            ++clockReads_;
        }
        return cpuSeen_;
    }
    // How often cpu() has read the process clock (tests).
    long clockReads() const { return clockReads_; }
    static constexpr std::chrono::microseconds kCpuRefresh{1000};
    // False when cancelled.
    bool poll(int matched, int maneuvers);
    bool cancelled() const { return cancelled_; }
    // The length of the best complete plan so far, for the progress reports.
    void setBestPlan(int maneuvers) { bestPlan_ = maneuvers; }
    // A complete plan of this length exists (a restart's plan being shortened may be longer).
    void offerPlan(int maneuvers)
    {
        if (bestPlan_ == 0 || maneuvers < bestPlan_) bestPlan_ = maneuvers;
    }

private:
    const PlanOptions& options_;
    int total_;
    std::chrono::steady_clock::time_point start_;
    std::clock_t cpuStart_ = std::clock();
    mutable std::chrono::steady_clock::time_point cpuReadAt_{};
    mutable double cpuSeen_ = 0;
    mutable long clockReads_ = 0;
    double lastReport_ = -1;
    int bestPlan_ = 0;
    bool cancelled_ = false;
};

// What one attempt's destroy and repair did (tests and traces read it).
struct ConstructiveStats {
    int loosenings = 0;  // loosen() of the unfilled cells that took cubes out
    int fresh_peels = 0; // build orders peeled afresh after cubes were taken out
    int pocket_digs = 0; // digPocket() that took cubes out
};

// Order 7's peel takes the cells far from a point first (they are built last): the cubes' centre,
// or a point beyond the target's low end along its longest axis (the build then sweeps along the
// target from that end: Solver::sweep).
enum class PeelFrom { CubesCentre, LowEnd };

struct ConstructiveSettings {
    // How much a target cell's depth counts against path length (moves); at least 0 (the reverse
    // search's queue takes no cost below the last it gave).
    int depth_weight = 2;
    unsigned seed = 0; // 0: deterministic ties
    int jitter = 4;    // with a seed: random cost added per move, in 1/256 of a move
    int move_cap = 0;  // 0: none
    int perturbations = 50;
    // 0: deep cells first (depth inside the target); 1..6: cells low along face direction k - 1
    // first, a sweep (layer by layer, each layer open above while it fills).
    int order = 0;
    bool keep_placed = false; // order 7: the cells whose cube is in place come first in the build order
    PeelFrom peel_from = PeelFrom::CubesCentre; // order 7: what the peel takes cells far from first
    double deadline_cpu_s = 0; // stop (as if stuck) once the Watch's processor time passes this; 0: none
    // Core's replay of the finished plan follows the deadline: with this cost per maneuver
    // (processor seconds, measured on the run; 0: none), the attempt stops that much earlier for
    // every maneuver of the plan so far, plan_prefix (planned before this attempt) and its own.
    double replay_s_per_step = 0;
    std::size_t plan_prefix = 0;
    std::size_t plan_kept = 0; // a plan at least this long is replayed, whatever the attempt does
    // Where set (plan()'s own attempts where nothing measured core's cost before them): handed the
    // attempt's plan once it has replaySampleManeuvers maneuvers, and again each time its length
    // doubles, returns core's cost per maneuver of replaying its last replaySampleManeuvers (with
    // its margin); the rest of the attempt stops earlier by the samples' mean, each weighted by the
    // maneuvers since the one before (or replay_s_per_step, the larger).
    std::function<double(const std::vector<Step>&)> measure_replay;
    // false: no trenches and no loosenings of the unfilled cells when stuck (cavities and walled-in
    // cubes are still dug out); the first phase of clearing the target first, which need not
    // finish (clearTheTarget()).
    bool destroy_and_repair = true;
    // The dug-out walled-in cubes leave at once, and a cube a dig did not free is dug again (the
    // way ending beside an edge, then a funnel). Off where the target may be cleared first
    // instead (a budget of 100 s or more, plan()): the clearing takes walled-in cubes out too, and with these
    // the attempts before it completed SpOC-3 JWST by a longer way (first plan 9,390 against the
    // clearing's 6,970; 5,956 commands after shortening against 4,257 without them).
    bool dig_deep = true;
    // A pocket that stalls the attempt is dug open the way taking the target apart reaches it
    // (Constructive::digPocket(), before the other destroy and repair; also a cube still to place
    // that cannot move, with dig_deep). Off unless set: plan() sets it above 5,000 cubes only.
    bool dig_pockets = false;
    // How much (per mille) a minimum-cost assignment steers the fill: of the cubes the fill's
    // search reached (rows) to the unfilled cells of their type (columns), costs L1 times a
    // traversal's. The fill keeps its cell and takes the cube whose way there less this share of
    // its row's potential is cheapest, which is the cell's own cube in the assignment when the
    // ways are as long as their L1 (0: the nearest cube).
    int assign_permille = 0;
    ConstructiveStats* stats = nullptr; // when set, counted into
};

// Appends steps to `out` and applies them to `p`. Returns false when cancelled; `capped` tells
// whether the move cap stopped it.
// The build order "the reverse of taking the target apart" (ConstructiveSettings::order 7): per
// flat target cell the step at which it is taken apart (built in the reverse order); other cells
// keep their depth. keep_placed takes the cells whose cube is in place last; rng jitters the order.
std::vector<int> peelRanks(const Problem& p, bool keep_placed, std::mt19937* rng,
                           PeelFrom from = PeelFrom::CubesCentre);

// The target cells whose cube is in place and may stay while the rest is built: those the peel
// with keep_placed takes after every other cell (connected, and built first in that order).
std::vector<int> keptCore(const Problem& p);

// `capped`: the plan ends where the move cap stopped it; `capHit`: the cap refused a path at some
// point (the plan may have been cut back below it after, to where it placed the most).
bool constructive(Problem& p, const ConstructiveSettings& s, Watch& watch, std::vector<Step>& out, bool& capped,
                  bool* capHit = nullptr);

// The same problem backwards (planner.cpp): cubes on the target cells, the start as the target.
Problem reversed(const Problem& fwd);

// Improves `best` (a complete plan for `p`, which is left unchanged) by a bounded best-first search
// over single maneuvers; returns true when it found a shorter one.
bool searchShorter(Problem& p, std::vector<Step>& best, double budget_s, Watch& watch);

// The same for small cases by a beam search over whole cube trips (planner_beam.cpp).
bool beamShorter(Problem& p, std::vector<Step>& best, double budget_s, Watch& watch);

// The beam search's plan of whole trips for `p` (left unchanged) of width `width`, cheaper than
// limitCost (moves * kMoveCost + traversals * kTraversalCost); empty when none is found.
std::vector<Step> beamTrips(Problem& p, int width, int limitCost, double deadline_cpu_s, Watch& watch);

// Re-plans windows of `steps`, a complete legal plan for `p` (left unchanged): the cubes that move
// within a few consecutive trips go from where the window starts to where it ends by the beam
// search's trips, in any order and to any of those cells of their type; the later steps move
// whichever cube now stands where theirs did. Until `deadline_cpu_s`; returns how many maneuvers
// went (planner_window.cpp).
int replanWindows(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch);
// One round of that: windows of the `round`-th size (0 to windowRounds() - 1, smallest and
// cheapest first) at both offsets, once; `cheaper`: whether the plan got cheaper (maneuvers, then
// traversals). Returns how many maneuvers went.
int windowRounds();
int replanWindowsOnce(const Problem& p, std::vector<Step>& steps, int round, double deadline_cpu_s, Watch& watch,
                      bool* cheaper = nullptr);

// Shortens `steps`, a complete legal plan for `p` (left unchanged), by taking every move of a cube
// out and making its whole journey in one trip where that is cheapest and every other move still
// holds, by letting two cubes of a type swap their end cells the same way (planner_reroute.cpp),
// and three or four rotate them along a cycle (planner_rotate.cpp).
// Until `deadline_cpu_s`, nothing more is found, or the stall rule below stops it; returns how
// many maneuvers went. `stats`: what the passes tried (tests), and whether the stall rule stopped it.
struct RerouteStats {
    int rounds = 0;                // passes over the single cubes
    long reparks = 0;              // journeys tried in two trips by way of a cell to wait on
    long distinct_reparks = 0;     // of those, different (cube, journey as it stood) pairs
    long skipped = 0;              // cubes not tried in a round: nothing near their journey changed
    bool last_round_full = false;  // the last round tried every cube (to the end)
    long hopeless_swaps = 0;       // swaps tried whose new trips' move bounds were no less than the journeys' cost
    long hopeless_swaps_first = 0; // other swaps of the same list tried after such a one
    long head_cuts = 0;            // lists left after their head (pairs whose L1 travel falls) gained
    long tail_after_gain = 0;      // swaps past a list's head tried once that head had gained
    long swaps_rule_passed = 0;    // swaps tried after the stall rule, asked before them, let them
    bool stalled = false;          // the stall rule stopped the pass (it had found something)
};
// `stall` (none where `window_s` is 0): the pass also stops, after a round that found something
// or before a swap once the pass has found something and its swap list has run `window_s`, when
// over the last `window_s` of processor time the plan has got fewer than `min_per_s` maneuvers a
// second shorter (the time goes to what gains more).
struct RerouteStall {
    double window_s = 0;
    double min_per_s = 0;
};
int rerouteTrips(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch, unsigned seed,
                 RerouteStats* stats = nullptr, RerouteStall stall = {});

// Shortens `steps`, a complete legal plan for `p` (left unchanged), until the Watch's processor
// time passes `deadline_cpu_s` or nothing more is found (planner_shorten.cpp): runs of one cube's
// moves re-planned as one shortest trip, and a cube's trips separated by other moves merged into
// one when the moves in between stay legal. Returns how many maneuvers went.
int shortenPlan(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch);

// The cells the first phase of "clear the target first" moves the cubes to: the start's cells off
// the target, pieces joined round the target or, from a hollow the target encloses, through the
// fewest of its cells, filled up with the cells off the target nearest the target (grown from the
// shape). Empty when it cannot be formed.
// The cells of `keep` (cubes in place) stay filled. With `hollowFree` no cell is in a hollow the
// target encloses (none of the start's there, none filled up there): their cubes leave them.
std::vector<TargetCell> clearedShape(const Lattice& start, const std::vector<TargetCell>& target,
                                     const std::vector<Vec3i>& keep = {}, bool hollowFree = false);

// How many cubes of `l` stand off the target in a hollow it encloses (no way off the target from
// their cell to outside the target's and the cubes' bounding box): there, the build walls them in.
int cubesInHollows(const Lattice& l, const std::vector<TargetCell>& target);

// A minimum-cost assignment (the Hungarian method, cubic): for each of `from` the index of its
// partner in `to` (the same count).
std::vector<int> minimumAssignment(const std::vector<Vec3i>& from, const std::vector<Vec3i>& to,
                                   int (*cost)(const Vec3i&, const Vec3i&));

// From a state the constructive method is stuck in: a bounded search for a few maneuvers that put
// one more cube in place; applies them to `p` and appends them to `out`.
bool searchOneMore(Problem& p, std::vector<Step>& out, int maxSteps, std::size_t maxNodes, Watch& watch);
// The cells a node of the last such search (or searchShorter()'s) kept: one per cube that may move
// (tests).
extern std::atomic<std::size_t> searchNodeCells;

} // namespace evmc::core::planner_detail
