#include "evmc/planner/planner.h"

#include "planner_problem.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <set>
#include <ctime>
#include <limits>
#include <map>
#include <new>
#include <unordered_map>

namespace evmc::core {

// Above this many cubes the constructive attempts dig pockets open (ConstructiveSettings::dig_pockets),
// and a target enclosing hollows with start cubes in them is cleared at once (clearAtOnceMinCubes).
constexpr int kDigPocketsMinCubes = 5'000;
// From this many cubes, a target enclosing hollows with start cubes in them is cleared without the
// attempts before clearing (plan(), clearFirstMinCubes).
constexpr int kClearFirstMinCubes = 1'000;
// Where a hollow-free clearing may follow the first clearing of the target, the first one's build
// gives up when its first forward attempt leaves more than one cube in this many still to place
// (planOnce(), clearingGiveUpShare). On the held-out-like problems the first forward attempt of
// builds that fell short left 18 of 1,656 and 31 of 2,699 cubes (hull seed 2, BM_Hollow/3; the
// build then ran to its end at 90 s and still fell short, and the hollow-free clearing after it
// completed), of builds that completed 0-6 of 1,140-2,703 (hull seeds 1 and 3-6, BM_Hollow/1, /2
// and /4), and of two more that fell short 1 and 7 (BM_Hollow/5 and /6, where it does not give
// up). Giving up there: the same first complete plans 57-64 s earlier, 25,129 / 24,237 and
// 60,712 / 60,603 maneuvers after shortening against 25,540 / 25,668 and 62,245 / 62,395 (two
// pairs each, side by side; session 23, docs/planner-history.md).
constexpr int kClearingGiveUpShare = 200;

namespace planner_detail {
std::function<void(std::vector<ManeuverRequest>&)> beforeCoreReplay;
std::function<void(ReplayReserve&)> onReplayReserve;
std::function<void(int, int, bool, int)> onAttemptEnd;
std::function<void(int, int, bool, const ConstructiveSettings&)> onAttemptStart;
std::atomic<long> coreReplays{0};
bool clearFirstAtAnyBudget = false;
bool clearingAtAnyBudget = false;
int clearAtOnceMinCubes = kDigPocketsMinCubes;
int clearFirstMinCubes = kClearFirstMinCubes;
int clearingGiveUpShare = kClearingGiveUpShare;
bool planFirstAttemptOnly = false;
std::function<void(bool, int)> onClearing;
std::function<void(double, double, double)> onClearingBuild;
std::function<void(bool, double)> onSolverReplayCost;
std::function<void(bool, int, bool, double, std::size_t)> onShorteningPass;
std::size_t replaySampleManeuvers = 1000;
double continuationSliceShare = 1.0;
std::function<void(int, int)> onRestOfTheContinuation;
} // namespace planner_detail

using namespace planner_detail;

const char* planStatusName(PlanStatus s)
{
    switch (s) {
    case PlanStatus::Reached: return "reached";
    case PlanStatus::CapReached: return "cap reached";
    case PlanStatus::Stuck: return "stuck";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::BadInput: return "bad input";
    }
    return "";
}

std::vector<TargetCell> targetFromLattice(const Lattice& shape)
{
    std::vector<TargetCell> out;
    for (const Cube& c : shape.cubes()) out.push_back({c.cell, c.type});
    return out;
}

int countMatched(const Lattice& lattice, const std::vector<TargetCell>& target, bool useTypes)
{
    int n = 0;
    for (const TargetCell& t : target) {
        const Cube* c = lattice.at(t.cell);
        n += c && (!useTypes || c->type == t.type);
    }
    return n;
}

namespace {

// The translation of the target that puts most target cells (of the right type) on start cubes;
// ties go to the one nearest the start's centre, then the smallest vector.
Vec3i bestTranslation(const Lattice& start, const std::vector<TargetCell>& target, bool useTypes)
{
    std::unordered_map<Vec3i, int, Vec3iHash> votes;
    for (const Cube& c : start.cubes())
        for (const TargetCell& t : target)
            if (!useTypes || c.type == t.type) ++votes[c.cell - t.cell];
    Vec3i sumS{}, sumT{};
    for (const Cube& c : start.cubes()) sumS += c.cell;
    for (const TargetCell& t : target) sumT += t.cell;
    const int n = static_cast<int>(target.size());
    auto centreDistance = [&](const Vec3i& d) {
        const Vec3i e = sumS - (sumT + d * n);
        return std::abs(e.x) + std::abs(e.y) + std::abs(e.z);
    };
    Vec3i best{};
    int bestVotes = -1;
    long bestDist = 0;
    for (const auto& [d, v] : votes) {
        const long dist = centreDistance(d);
        if (v > bestVotes || (v == bestVotes && (dist < bestDist || (dist == bestDist && d < best)))) {
            best = d;
            bestVotes = v;
            bestDist = dist;
        }
    }
    return best;
}

// Core's replay of `steps` from `start` (of their first `sample` for a sample): where it ends, with
// its pivots and traversals. Every replay of plans by core in plan() and the plans it makes on the
// way goes through here, and a replay of a whole plan is counted (coreReplays): at 10,000 cubes one
// takes seconds.
struct CoreReplay {
    Lattice end;
    std::size_t accepted = 0; // the maneuvers core accepted, all of them unless it refused one
    int pivots = 0, traversals = 0;
    std::optional<Refusal> refusal;
};
CoreReplay replayByCore(const Lattice& start, const std::vector<ManeuverRequest>& steps,
                        std::optional<std::size_t> sample = std::nullopt)
{
    if (!sample) ++coreReplays;
    const std::size_t count = std::min(sample.value_or(steps.size()), steps.size());
    CoreReplay out;
    out.end = start;
    for (; out.accepted < count; ++out.accepted) {
        const Resolution res = resolve(out.end, steps[out.accepted]);
        if (!res.ok()) {
            out.refusal = res.refusal;
            break;
        }
        (res.maneuver->kind == ManeuverKind::Pivot ? out.pivots : out.traversals)++;
        apply(out.end, *res.maneuver);
    }
    return out;
}

// Replays the planned steps with core's own rules; the plan keeps the steps up to the first one
// core refuses (which would be a planner bug, reported as Stuck).
bool checkWithCore(PlanResult& r, const Lattice& start)
{
    CoreReplay replay = replayByCore(start, r.steps);
    r.final = std::move(replay.end);
    r.pivots = replay.pivots;
    r.traversals = replay.traversals;
    if (!replay.refusal) return true;
    r.steps.resize(replay.accepted);
    r.message = replay.refusal->message();
    return false;
}

// Core's replays of whole plans as measured: processor seconds over maneuvers. Core checks every
// maneuver against the whole configuration (whether the cubes stay joined without the mover, by a
// pass over every cube unless a detour round the cell shows it at once), so the cost per maneuver
// differs from plan to plan (at 10,000 cubes 86 us on the first phase of clearing the target, 184
// us on its build), and is measured on the plans of the run.
struct CoreReplayTime {
    double seconds = 0;
    std::size_t maneuvers = 0;
    double perManeuver() const { return maneuvers ? seconds / static_cast<double>(maneuvers) : 0; }
};

double secondsSince(std::clock_t began) { return static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC; }

// Processor seconds per maneuver of core's replay of the first `count` of `steps` from `start`: where
// no whole replay of a plan of this problem was measured (no clearing ran), a sample of this plan
// (the shortening's reserve: its first twentieth, at least 200 maneuvers; an attempt's:
// ConstructiveSettings::measure_replay).
double coreReplayCost(const Lattice& start, const std::vector<ManeuverRequest>& steps, std::size_t count)
{
    const std::size_t n = std::min(steps.size(), count);
    if (n == 0) return 0;
    const std::clock_t began = std::clock();
    const CoreReplay replay = replayByCore(start, steps, n);
    return secondsSince(began) / static_cast<double>(std::max<std::size_t>(replay.accepted, 1));
}

// What a replay by core is reserved: its measured cost times this (the sample is short, and what
// else runs on the machine changes the caches).
constexpr double kReplayMargin = 1.5;

} // namespace

// The same problem backwards: cubes on the target cells, the start as the target. Moves are
// reversible with the same cells swept and the same others left behind, so a plan that brings the
// target to the start, reversed, brings the start to the target; the constructive method finds
// different trouble spots that way round (a pocket to fill becomes a cube to take out).
Problem planner_detail::reversed(const Problem& fwd)
{
    Problem back = fwd;
    for (int c : fwd.cell_of) back.grid.clear(c);
    std::fill(back.want.begin(), back.want.end(), -1);
    std::vector<int> startCells, targetCells;
    for (std::size_t s = 0; s < fwd.cell_of.size(); ++s) {
        back.want[fwd.cell_of[s]] = fwd.type_of[s];
        startCells.push_back(fwd.cell_of[s]);
    }
    for (int c = 0; c < fwd.grid.size(); ++c)
        if (fwd.want[c] >= 0) targetCells.push_back(c);
    for (std::size_t k = 0; k < targetCells.size(); ++k) {
        back.grid.set(targetCells[k], static_cast<int>(k));
        back.cell_of[k] = targetCells[k];
        back.type_of[k] = fwd.want[targetCells[k]];
    }
    back.computeDepth(startCells);
    return back;
}

namespace {

struct Attempt {
    std::vector<Step> steps;
    int matched = -1;
    int traversals = 0;
    bool capped = false; // the plan ends at the move cap: nothing is planned on from it
    bool capHit = false; // the cap stopped planning somewhere (also below it, cut back after)
    bool better(const Attempt& o) const
    {
        if (matched != o.matched) return matched > o.matched;
        if (steps.size() != o.steps.size()) return steps.size() < o.steps.size();
        return traversals < o.traversals;
    }
};

int traversalCount(const std::vector<Step>& s)
{
    return static_cast<int>(std::count_if(s.begin(), s.end(), [](const Step& x) { return x.traversal; }));
}

// The steps of a backward plan that ended in `done`, reversed, for the cubes of `from`, a state
// whose cubes stand where the backward plan ended (of the same types): backward slot k ends on a
// cell where the cube of `from` takes its place.
std::vector<Step> forwardOf(const Problem& from, const Problem& done, const std::vector<Step>& steps)
{
    std::vector<int> slotOf(done.cell_of.size());
    for (std::size_t k = 0; k < done.cell_of.size(); ++k) slotOf[k] = from.grid.at(done.cell_of[k]);
    std::vector<Step> out;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it)
        out.push_back({slotOf[it->slot], it->to, it->from, static_cast<std::uint8_t>(it->move ^ 1), it->traversal});
    return out;
}

// Constructive attempts, forwards and backwards in turn, with a few orders and weightings, then
// random tie-breaks. A backward attempt that falls short still helps: where it ended is a state
// close to the start (most start cells filled), so a forward plan from the start to that state
// (a smaller problem, solved the same way) followed by the backward plan reversed reaches the
// target: a bridge.
// Small cases keep looking for a shorter complete plan until this share of the budget is spent.
constexpr double kSmallBuildShare = 0.05;
// Large cases: the share of the time left, once the first complete plan's shortening has found
// all it finds, that goes to restarts whose plans get the journeys pass only; the restarts after
// them get windows too when they come near the best plan.
constexpr double kRestartShare = 0.5;
// The shortening's journeys pass goes on while it gains faster than windows of trips re-planned
// did on their last pass, measured over this share of the budget (at least kRateSliceMin_s).
constexpr double kRateSliceShare = 1.0 / 48;
constexpr double kRateSliceMin_s = 0.5;

struct Solver {
    static constexpr int kMaxBridges = 3; // bridges to bridges, each to a state closer to the start

    const PlanOptions& options;
    Watch& watch;
    bool small;
    bool randomFromStart = false; // restarts after a complete plan: random ties from the first attempt
    bool repairs = true;          // ConstructiveSettings::destroy_and_repair
    bool digDeep = true;          // ConstructiveSettings::dig_deep
    bool shallowFirst = true;     // the first forward and backward attempts without dig_deep
    int assignPermille = 0;       // ConstructiveSettings::assign_permille
    // The first backward attempt runs even when the first forward one completes, the shorter plan
    // standing: where the attempts have a share of the budget of their own (before clearing), a
    // large case's first complete plan otherwise stands for them all. SpOC-3 JWST: the first forward
    // attempt and its continuation 6,613 maneuvers, the first backward one with its bridge 5,576
    // (which of them came first depended on where the continuation's share of time ran out).
    bool bothFirst = false;
    // Only the first forward attempt (with its continuation's first slice) runs: the clearing's
    // first phase, which need not finish (clearTheTarget()).
    bool firstOnly = false;
    // No attempt from scratch after the first two starts with less time left than the first
    // forward attempt took, and a continuation at the first level that would leave less than that
    // gets all the time left instead of its share (the build after clearing the target, whose
    // time is a share with more to come after it). Hull seed 2 (1,656 cubes): the hollow-free
    // clearing's build's first forward attempt took 20-23 s; its continuation after the backward
    // attempt, given 30 % of the 15 s left, stopped at 1,653, and the third attempt, from
    // scratch, was cut off at 652 placed, while the plan on from those 1,653 after the clearing
    // completed 12 s later, at 232 s of the 240. Given the 15 s, the continuation completed at
    // 216 s.
    bool noLateAttempts = false;
    // The second round of attempts (the third and fourth, at every level: continuations and
    // bridges too) builds in the reverse peel order as well, from one end of the target along its
    // longest axis (PeelFrom::LowEnd), instead of deep cells first at depth weight 1: the build
    // after clearing, up to the size cleared at once (clearTheTarget()). There the cubes stand
    // round the whole target, so their centre is the target's own, and the peel from that centre
    // fills a hull's walls from the middle out while every cube comes from outside over what is
    // built (docs/planner-history.md, "Session 18: where the hull build's maneuvers go").
    // Backwards, the target is the cleared shape, and the sweep runs along it. Hull seed 1 (1,378
    // cubes, 240 s): its first clearing's build completes by its third attempt so, the first
    // complete plan 20,179 at 116.7 s instead of 22,420 at 164.6 s after a second clearing, 14,933
    // maneuvers after shortening against 15,709. Not for the first round: there the sweep
    // completed hull seed 1 by its first attempt but made hull seed 3 longer (16,351 against
    // 15,454-15,539 on main) and left BM_Hollow/1 and hull seed 2 short ("Session 19").
    bool sweep = false;
    // The first forward attempt (level 0) with more than this many cubes still to place ends the
    // solve at once, without its continuation (-1: never): the build after a first clearing that
    // a clearing with the hollow-free shape may follow (clearTheTarget(), planOnce()).
    int giveUpShortBy = -1;

    // A joined plan longer than what the move cap leaves it (`capLeft`: the cap less the plan
    // before `base`'s) is cut there; then the cubes in place are counted. Each piece joined got no
    // more than that (a continuation's or a bridge's attempts what the plan before theirs left),
    // so this cuts nothing unless one of them went past its cap.
    void capAndCount(const Problem& base, Attempt& at, long capLeft) const
    {
        if (options.move_cap <= 0 || static_cast<long>(at.steps.size()) <= capLeft) return;
        at.steps.resize(static_cast<std::size_t>(capLeft));
        at.capped = at.capHit = true;
        Problem check = base;
        for (const Step& st : at.steps) check.move(st);
        at.matched = check.countMatched();
    }

    // Core's replay of the plan after the deadline, per maneuver, with its margin (0: not
    // reserved): the attempts stop earlier by what replaying the plan so far takes.
    double replayCost = 0;
    // Where set, the plan's own forward attempts measure that cost on their plan and take it
    // (ConstructiveSettings::measure_replay).
    std::function<double(const std::vector<Step>&)> measureReplay = nullptr;
    // The best plan of level 0 so far: one at least this long is replayed after the deadline,
    // whatever the attempts after it do (a backward attempt's own plan may be shorter).
    std::size_t kept = 0;

    // `prefix`: the maneuvers of the plan before `base`'s (a continuation's or a bridge's).
    Attempt solve(const Problem& base, int level, double until_cpu = -1, std::size_t prefix = 0)
    {
        const double started = watch.cpu();
        const int total = static_cast<int>(base.cell_of.size());
        if (until_cpu < 0) until_cpu = options.time_s;
        std::optional<Problem> backward; // made when the first backward attempt starts
        const int startMatched = base.countMatched();
        const int weights[] = {2, 1, 3, 0, 4};
        Attempt best;
        int bestBridged = -1;   // the backward attempt a bridge was last tried from (cubes placed)
        int bestContinued = -1; // the forward attempt planned on from (cubes placed)
        const int attempts = small ? 40 : 400;
        // Stuck forwards: plan on from there, the same way (other orders, backwards, bridges from
        // where that ends); the constructive method meets other trouble from there.
        // `slice`: the most processor time it may take (`p` and `at` then stand where it ended).
        constexpr double kUnlimited = std::numeric_limits<double>::infinity();
        double firstForward_s = 0; // what the first forward attempt took (without its continuation)
        // The cap is on the whole plan: these attempts get what the plan before theirs leaves of
        // it (they were given all of it, and the plan joined to theirs was cut at the cap, with
        // fewer cubes in place than where it was planned on from).
        const long capLeft = options.move_cap > 0 ? static_cast<long>(options.move_cap) - static_cast<long>(prefix)
                                                  : std::numeric_limits<long>::max();
        if (capLeft <= 0) return best;
        // What the move cap leaves after `at`: a plan on from it moves each cube not in place at
        // least once, so with less room than that it could not complete (a cut-back attempt's
        // room is often a few maneuvers, and a continuation's attempts then each stopped at their
        // first path, hundreds of them, until its deadline).
        auto room = [&](const Attempt& at) { return capLeft - static_cast<long>(at.steps.size()); };
        // A continuation's or a bridge's share of the time left.
        constexpr double kPlanOnShare = 0.3;
        auto continueFrom = [&](Problem& p, Attempt& at, double slice) {
            if (room(at) < total - at.matched) return;
            const double left = until_cpu - watch.cpu();
            // With noLateAttempts, all of what is left where what this leaves could not go to
            // another attempt.
            const bool last = noLateAttempts && level == 0 && left * (1 - kPlanOnShare) < firstForward_s;
            const double share = last ? left : std::max(0.5, left * kPlanOnShare);
            const double until = std::min({until_cpu, watch.cpu() + share, watch.cpu() + slice});
            const Attempt more = solve(p, level + 1, until, prefix + at.steps.size());
            at.capHit = at.capHit || more.capHit;
            if (more.matched > at.matched) {
                for (const Step& st : more.steps) p.move(st);
                at.steps.insert(at.steps.end(), more.steps.begin(), more.steps.end());
                at.matched = more.matched;
                at.capped = more.capped;
                capAndCount(base, at, capLeft);
            }
        };
        std::optional<std::pair<Problem, Attempt>> deferred; // the first forward attempt, stuck
        // Core's replay of the best plan so far would end past the deadline (no attempt starts then).
        auto replayPassesDeadline = [&] {
            return watch.cpu() + replayCost * static_cast<double>(std::max(prefix + best.steps.size(), kept)) >=
                   until_cpu;
        };
        // The rest of the first forward attempt's continuation (`done`: the attempts of this level
        // done, for onRestOfTheContinuation); the better plan stands.
        auto planOnTheRest = [&](int done) {
            if (onRestOfTheContinuation) onRestOfTheContinuation(level, done);
            continueFrom(deferred->first, deferred->second, kUnlimited);
            deferred->second.traversals = traversalCount(deferred->second.steps);
            if (deferred->second.better(best)) best = std::move(deferred->second);
            deferred.reset();
        };
        for (int a = 0; a < attempts && !watch.cancelled(); ++a) {
            // No attempt starts after the deadline: setting one up (its build order, its arrays)
            // takes about a second at 10,000 cubes, and one that starts late stops at once. The
            // very first still runs, so a plan always has a state to report.
            if (level == 0 && best.matched >= 0) kept = best.steps.size();
            if ((a > 0 || level > 0) && replayPassesDeadline()) break;
            if (noLateAttempts && level == 0 && a >= 2 && until_cpu - watch.cpu() < firstForward_s) break;
            const bool back = a % 2 == 1;
            const int k = a / 2;
            ConstructiveSettings s;
            s.depth_weight = weights[k % 5];
            // Every third round, from the first on, the target is built in the reverse order of
            // taking it apart: that order is what most often completes (random 500-cube pairs,
            // 10 s each: 5 of 10 with it first, 4 of 10 second), so it goes first.
            if (k % 3 == 0 || (sweep && k == 1)) {
                s.order = 7;
                s.depth_weight = 1;
                // Forwards, the cubes already in place stand first in the build order (JWST, 60 s:
                // 618 instead of 614 of 643 placed by the first such attempt, 3,989 against
                // 4,230 maneuvers); backwards it made the attempt longer.
                s.keep_placed = !back;
                if (k == 1) s.peel_from = PeelFrom::LowEnd;
            }
            s.seed = k < 5 && !randomFromStart ? 0u : options.seed + static_cast<unsigned>(k);
            // Later restarts shake the paths too, not only the ties (half a maneuver per move).
            s.jitter = k >= 10 && k % 2 == 0 ? 128 : 4;
            s.move_cap = options.move_cap > 0 ? static_cast<int>(capLeft) : 0;
            s.deadline_cpu_s = until_cpu;
            s.replay_s_per_step = replayCost;
            if (level == 0 && !back) s.measure_replay = measureReplay;
            s.plan_prefix = prefix;
            s.plan_kept = kept;
            s.destroy_and_repair = repairs;
            // The first forward and backward attempts of a plan run without the deep digs: they
            // complete by shorter ways where they complete at all (random 500-cube pairs 500001-
            // 500004 at 60 s: 1,755-4,236 maneuvers against 3,026-6,312 with them; 1,000-cube
            // pair 1000008: 3,535 against 10,152), and the continuations from where they stop,
            // like the attempts after them, do dig deep (1000003 and 1000009 still complete).
            s.dig_deep = digDeep && (!shallowFirst || level > 0 || a >= 2);
            s.assign_permille = assignPermille;
            // The pocket digs only in very large cases, where cavities are not dug open at once
            // and a loosening takes out 700-1,700 cubes: random 500-cube pairs at 60 s took 18 %
            // more maneuvers in all with them (16,918 against 14,388; 500004 3,978 against 1,981).
            s.dig_pockets = total > kDigPocketsMinCubes;
            if (back && !backward) backward = reversed(base);
            Problem p = back ? *backward : base;
            Attempt at;
            bool capped = false;
            if (onAttemptStart) onAttemptStart(level, a, back, s);
            if (!constructive(p, s, watch, at.steps, capped, &at.capHit)) break;
            at.capped = capped;
            // Above the first level every attempt has the same room: one the cap stopped at its
            // first path says the same of the rest.
            if (level > 0 && capped && at.steps.empty()) break;
            at.matched = p.countMatched();
            if (level == 0 && a == 0) firstForward_s = watch.cpu() - started;
            if (onAttemptEnd) onAttemptEnd(level, a, back, at.matched);
            if (level == 0 && a == 0 && giveUpShortBy >= 0 && total - at.matched > giveUpShortBy) {
                at.traversals = traversalCount(at.steps);
                return at;
            }
            bool usable = !back;
            // Only from where the attempt got further than it started: from where it started, the
            // continuation's first attempt is this one again.
            if (!back && at.matched < total && level < kMaxBridges && at.matched > bestContinued &&
                at.matched > startMatched && !at.capped) {
                bestContinued = at.matched;
                // The very first forward attempt, stuck, is planned on from at once for as long as
                // it took itself (at least half a second), and where that completes, the plan
                // stands (random 500-cube pair 500004, 60 s: stuck at 499 after 4.1 s, its
                // continuation completed 2 s later, 1,873 maneuvers after shortening; with the
                // backward attempt and its bridge first, theirs was the shorter first plan, 3,812
                // against 3,852, but 2,674 after shortening, 2,551 even at 70 s). Where that falls
                // short, the rest of the continuation runs only after the first backward attempt
                // (and its bridge), which starts from scratch and so gets its time whatever the
                // continuation does with its own (a random 1,000-cube pair, 1000003, 60 s: a
                // continuation that first ran 15 s for nothing left the bridge after it stopped on
                // its time at 999 of 1,000; SpOC-3 JWST: the continuation ran 9 s and kept nothing).
                if (level == 0 && a == 0) {
                    continueFrom(p, at, std::max(0.5, continuationSliceShare * (watch.cpu() - started)));
                    if (at.matched < total && !at.capped && !firstOnly) deferred.emplace(p, at);
                } else
                    continueFrom(p, at, kUnlimited);
            }
            if (back && at.matched == total) {
                at.steps = forwardOf(base, p, at.steps);
                usable = true;
            } else if (back && level < kMaxBridges && at.matched > bestBridged && at.matched >= total * 3 / 4 &&
                       room(at) > 0) {
                // Only a complete backward plan says anything about the forward problem, unless a
                // bridge leads to where it ended.
                bestBridged = at.matched;
                Problem mid = base;
                std::fill(mid.want.begin(), mid.want.end(), -1);
                std::vector<int> midCells;
                for (std::size_t q = 0; q < p.cell_of.size(); ++q) {
                    mid.want[p.cell_of[q]] = p.type_of[q];
                    midCells.push_back(p.cell_of[q]);
                }
                mid.computeDepth(midCells);
                const double left = until_cpu - watch.cpu();
                const Attempt bridge =
                    solve(mid, level + 1, std::min(until_cpu, watch.cpu() + std::max(0.5, left * kPlanOnShare)),
                          prefix + at.steps.size());
                at.capHit = at.capHit || bridge.capHit;
                if (bridge.matched == total) {
                    Problem end = base;
                    for (const Step& st : bridge.steps) end.move(st);
                    std::vector<Step> steps = bridge.steps;
                    const std::vector<Step> tail = forwardOf(end, p, at.steps);
                    steps.insert(steps.end(), tail.begin(), tail.end());
                    at.steps = std::move(steps);
                    at.capped = false;
                    at.matched = total;
                    capAndCount(base, at, capLeft);
                    usable = true;
                }
            }
            if (usable) {
                at.traversals = traversalCount(at.steps);
                if (best.matched < 0 || at.better(best)) best = std::move(at);
            }
            // The rest of the first forward attempt's continuation, after the first backward
            // attempt, where that did not complete: the better plan stands (random 1,000-cube pair
            // 1000008: the forward way 3,132 maneuvers after shortening, the backward one 9,073;
            // its continuation completes in 0.1 s, within its first slice). Where the backward way
            // completed, the time goes to the shortening instead (1000003: the rest ran 11.6 s
            // and kept nothing). With the sweep (the build after clearing), only after the second
            // round: on the held-out-like problems that rest ran in four of twelve builds and
            // completed none, while the sweep after it completed hull seeds 1, 4 and 5
            // (docs/planner-history.md, "Session 23").
            if (a == (sweep ? 3 : 1) && deferred && best.matched < total) planOnTheRest(a + 1);
            // Large cases stop at the first complete plan; small ones keep looking for a shorter
            // one within a fraction of the search budget.
            // With bothFirst, a complete first forward plan still lets the first backward attempt
            // run within the time given to the attempts.
            if (best.matched == total && (!small || watch.cpu() > options.time_s * kSmallBuildShare) &&
                !(bothFirst && level == 0 && a == 0))
                break;
            if (watch.cpu() > until_cpu) break;
            if (firstOnly && level == 0) break;
        }
        // With the sweep, a second round that did not run, or not to its end (no time left for an
        // attempt from scratch, or an attempt that could not start), leaves the rest of the
        // continuation what time there is.
        if (sweep && deferred && best.matched < total && !watch.cancelled() && !replayPassesDeadline())
            planOnTheRest(-1);
        return best;
    }
};

} // namespace

namespace {

// How one call of planOnce builds: the plan as asked for, or one phase of clearing the target first.
struct OnceSettings {
    bool may_clear = true;             // the target may be cleared first, and the plan is shortened after
    bool random_ties = false;          // every attempt breaks ties at random (restarts), not only the later ones
    bool repairs = true;               // ConstructiveSettings::destroy_and_repair
    bool dig_deep = true;              // ConstructiveSettings::dig_deep (off on the way that clears the
                                       // target first, and wherever planOnce itself may clear)
    int assign_permille = 0;           // ConstructiveSettings::assign_permille
    CoreReplayTime* replays = nullptr; // when set, the final replay by core is added to it
    double replay_cost = 0;            // Solver::replayCost
    bool first_only = false;           // Solver::firstOnly
    bool no_late_attempts = false;     // Solver::noLateAttempts
    bool sweep = false;                // Solver::sweep
    int give_up_short_by = -1;         // Solver::giveUpShortBy
};

PlanResult planOnce(const Lattice& start, const std::vector<TargetCell>& targetIn, const PlanOptions& options,
                    const OnceSettings& once);

// How much the build after clearing the target follows a minimum-cost assignment of the cubes to
// the cells (ConstructiveSettings::assign_permille). Off: at 1000, BM_Hollow/2's build took
// 30,771-33,459 maneuvers against 33,845 (complete, but twice by a continuation), and
// BM_Hollow/3's build reached the move cap with 2,382 of 2,699 placed against 2,574
// (docs/planner-history.md, "Session 10: the build steered by an assignment").
constexpr int kAssignAfterClearing = 0;

// When neither direction gets there: first the cubes on target cells move off the target (any
// cube to any cell of clearedShape(); this phase need not finish), then the target is built in the
// cleared region with every cube as supply. Cubes left on target cells from the start otherwise
// wall in pockets the build cannot reach (SpOC-3 JWST). `placed` is the target where it stands.
std::optional<PlanResult> clearTheTarget(const Lattice& start, const std::vector<TargetCell>& placed,
                                         const std::vector<Vec3i>& keep, const PlanOptions& options, double clear_s,
                                         double build_s, bool randomTies, CoreReplayTime* replays, double replayCost,
                                         bool hollowFree, int giveUpShortBy)
{
    const std::clock_t began = std::clock(); // the shape and the first phase, as the build's time is counted
    const std::vector<TargetCell> shape = clearedShape(start, placed, keep, hollowFree);
    if (shape.empty()) return std::nullopt;
    PlanOptions o = options;
    o.anywhere = false;
    o.use_types = false;
    o.search_max_cubes = 0;
    o.time_s = clear_s;
    // No trenches or loosenings of the unfilled cells in this phase (cavities and walled-in cubes
    // are still dug out): it need not finish, and taking cubes back out of the
    // cleared shape only adds maneuvers (SpOC-3 JWST: its loosenings gave 2,968-3,510 maneuvers
    // for 636-637 of 643 on the shape instead of 1,832 for 627, and the build after them took
    // 5,193-5,418 instead of 5,037). Whether they ran depended on whether the phase's first
    // attempt reached its stall before the phase's 30 s of processor time were up.
    // Only its first forward attempt runs, and the build gets the time the phase leaves: the
    // attempts after it placed no more (a hull problem, 1,641 cubes: the first forward attempt
    // 1,636 of 1,641 on the shape after 7.5 s, the phase's other 22 s nothing that stood;
    // BM_Hollow/3: 2,686 of 2,699 after 4.1 s, then 26 s for nothing), while the build can use
    // every second (the same hull problem's build: in one run its backward attempt's bridge
    // completed at 50.3 s of its 60 s, in another it stopped one cube short at 56.8 s, and the
    // attempt after it was cut off by the deadline).
    const PlanResult first = planOnce(start, shape, o,
                                      {.may_clear = false,
                                       .random_ties = randomTies,
                                       .repairs = false,
                                       .dig_deep = false,
                                       .replays = replays,
                                       .replay_cost = replayCost,
                                       .first_only = true});
    if (first.status == PlanStatus::BadInput || first.status == PlanStatus::Cancelled) return std::nullopt;
    o.use_types = options.use_types;
    const double firstPhase_s = secondsSince(began);
    o.time_s = build_s + std::max(0.0, clear_s - firstPhase_s);
    if (options.move_cap > 0) {
        o.move_cap = options.move_cap - static_cast<int>(first.steps.size());
        if (o.move_cap <= 0) return std::nullopt;
    }
    if (onClearingBuild) onClearingBuild(firstPhase_s, clear_s, o.time_s);
    // The build's attempts stop earlier by its replay, at the cost just measured on the first
    // phase's where there is one.
    PlanResult second = planOnce(
        first.final, placed, o,
        {.may_clear = false,
         .random_ties = randomTies,
         .dig_deep = false,
         .assign_permille = kAssignAfterClearing,
         .replays = replays,
         .replay_cost = replays && replays->maneuvers > 0 ? kReplayMargin * replays->perManeuver() : replayCost,
         .no_late_attempts = true,
         // Not in very large cases (those cleared at once): a random 10,000-cube pair, seed
         // 10,000,001, 600 s, had its first complete plan at 337.2 s with it, at 91.2 s without
         // (124,462 and 123,930 maneuvers after shortening; docs/planner-history.md, "Session 19").
         .sweep = static_cast<int>(start.size()) <= clearAtOnceMinCubes,
         .give_up_short_by = giveUpShortBy});
    if (second.status == PlanStatus::BadInput) return std::nullopt;
    // Both phases were replayed by core, each from where the one before ended: so is the whole.
    second.steps.insert(second.steps.begin(), first.steps.begin(), first.steps.end());
    second.pivots += first.pivots;
    second.traversals += first.traversals;
    return second;
}

} // namespace

std::vector<TargetCell> placeTarget(const Lattice& start, const std::vector<TargetCell>& target,
                                    const PlanOptions& options, Vec3i* translation)
{
    const Vec3i d = options.anywhere && !target.empty() ? bestTranslation(start, target, options.use_types) : Vec3i{};
    if (translation) *translation = d;
    std::vector<TargetCell> out;
    out.reserve(target.size());
    for (const TargetCell& t : target) out.push_back({t.cell + d, options.use_types ? t.type : 0});
    return out;
}

PlanResult plan(const Lattice& start, const std::vector<TargetCell>& targetIn, const PlanOptions& options)
{
    try {
        return planOnce(start, targetIn, options, {});
    } catch (const std::bad_alloc&) {
        // The limits above keep the planner's own memory bounded; this is the machine running out.
        PlanResult r;
        r.status = PlanStatus::Stuck;
        r.total = static_cast<int>(start.size());
        r.final = start;
        r.message = {EVMC_MSG("the planner ran out of memory"), {}};
        return r;
    }
}

namespace {

PlanResult planOnce(const Lattice& start, const std::vector<TargetCell>& targetIn, const PlanOptions& options,
                    const OnceSettings& once)
{
    const bool mayClear = once.may_clear;
    PlanResult r;
    r.total = static_cast<int>(start.size());
    r.final = start;
    Watch watch(options, r.total);
    if (start.empty()) {
        r.message = {EVMC_MSG("the start configuration has no cubes"), {}};
        return r;
    }
    if (targetIn.size() != start.size()) {
        r.message = {EVMC_MSG("the start has %1 cubes but the target %2 cells"),
                     {std::to_string(start.size()), std::to_string(targetIn.size())}};
        return r;
    }
    if (!start.isConnected()) {
        r.message = {EVMC_MSG("the start configuration is not face-connected"), {}};
        return r;
    }
    {
        CellMap seen;
        for (std::size_t k = 0; k < targetIn.size(); ++k) {
            if (seen.contains(targetIn[k].cell)) {
                r.message = {EVMC_MSG("the target lists cell %1 twice"), {toString(targetIn[k].cell)}};
                return r;
            }
            seen.set(targetIn[k].cell, static_cast<int>(k));
        }
        Lattice shape;
        for (std::size_t k = 0; k < targetIn.size(); ++k) shape.add({static_cast<int>(k) + 1, targetIn[k].cell, {}, 0});
        if (!shape.isConnected()) {
            r.message = {EVMC_MSG("the target shape is not face-connected"), {}};
            return r;
        }
    }
    if (options.use_types) {
        std::map<int, int> balance;
        for (const Cube& c : start.cubes()) ++balance[c.type];
        for (const TargetCell& t : targetIn) --balance[t.type];
        for (const auto& [type, diff] : balance)
            if (diff != 0) {
                r.message = {EVMC_MSG("cube type %1: the start has %2 more cubes than the target has cells"),
                             {std::to_string(type), std::to_string(diff)}};
                return r;
            }
    }

    if (countMatched(start, targetIn, options.use_types) == r.total) {
        // Already there (anywhere too: no other translation puts every cube in place). Checked
        // before any grid is built, so a huge configuration onto itself costs no memory.
        for (const TargetCell& t : targetIn) r.placed_target.push_back({t.cell, options.use_types ? t.type : 0});
        r.matched = r.total;
        r.status = PlanStatus::Reached;
        r.method = "already in place";
        r.elapsed_s = watch.elapsed();
        return r;
    }
    // Every cube votes with every target cell.
    constexpr std::size_t kMaxAnywhereCubes = 20'000;
    if (options.anywhere && start.size() > kMaxAnywhereCubes) {
        r.message = {
            EVMC_MSG("placing the target anywhere compares every cube with every target cell: %1 cubes are more than "
                     "the %2 it takes (place the target yourself)"),
            {std::to_string(start.size()), std::to_string(kMaxAnywhereCubes)}};
        return r;
    }

    r.placed_target = placeTarget(start, targetIn, options, &r.translation);

    // Types become dense indices 0..k-1 on the grid.
    std::map<int, int> typeIndex;
    for (const TargetCell& t : r.placed_target) typeIndex.emplace(t.type, 0);
    {
        int k = 0;
        for (auto& [type, index] : typeIndex) index = k++;
    }
    std::vector<Vec3i> cells;
    for (const Cube& c : start.cubes()) cells.push_back(c.cell);
    for (const TargetCell& t : r.placed_target) cells.push_back(t.cell);
    // Cubes may roam this far beyond the box of start and target; enough to walk around either.
    constexpr int kRoam = 3;
    {
        Vec3i extent;
        const std::int64_t gridCells = Grid::cellsFor(cells, kRoam, &extent);
        if (gridCells > Grid::kMaxCells) {
            r.message = {
                EVMC_MSG("the start and the target span %1 x %2 x %3 cells, and the planner's grid over that box "
                         "would have %4 cells, more than its limit of %5 (place the target nearer the start, or "
                         "anywhere)"),
                {std::to_string(extent.x), std::to_string(extent.y), std::to_string(extent.z),
                 std::to_string(gridCells), std::to_string(Grid::kMaxCells)}};
            return r;
        }
    }
    Problem base{Grid(cells, kRoam)};
    base.want.assign(base.grid.size(), -1);
    std::vector<int> targetCells;
    for (const TargetCell& t : r.placed_target) {
        const int c = base.grid.index(t.cell);
        base.want[c] = typeIndex[t.type];
        targetCells.push_back(c);
    }
    for (std::size_t s = 0; s < start.size(); ++s) {
        const Cube& c = start.cubes()[s];
        const int cell = base.grid.index(c.cell);
        base.grid.set(cell, static_cast<int>(s));
        base.cell_of.push_back(cell);
        base.type_of.push_back(options.use_types ? typeIndex[c.type] : 0);
        base.id_of.push_back(c.id);
    }
    base.computeDepth(targetCells);

    auto toRequests = [&](const std::vector<Step>& steps) {
        std::vector<ManeuverRequest> out;
        for (const Step& st : steps)
            out.push_back(
                {base.id_of[st.slot], axisFromIndex(st.move / 2), st.move % 2 ? Direction::CW : Direction::CCW, 0});
        return out;
    };
    const bool small = r.total <= options.search_max_cubes;
    Solver solver{options, watch, small, once.random_ties, once.repairs};
    solver.assignPermille = once.assign_permille;
    solver.firstOnly = once.first_only || (mayClear && planFirstAttemptOnly);
    solver.giveUpShortBy = once.give_up_short_by;
    solver.noLateAttempts = once.no_late_attempts;
    solver.sweep = once.sweep;
    solver.replayCost = once.replay_cost;
    // The whole budget is processor time. With a generous budget (100 s and more) the attempts
    // get a sixth of it first (none where a target of a thousand cubes or more encloses hollows
    // with start cubes in them: noAttemptsFirst below); then, if they did not reach the target,
    // the target is cleared first (an eighth of the budget, at most half a minute, to clear and a
    // quarter, at most a minute, to build); what is left goes to shortening and, for a plan that
    // came from clearing, to clearing again with other random choices. Without clearing, building
    // may use it all.
    const double budget = options.time_s;
    const double clear_s = std::min(30.0, budget * 0.125);
    const double build_s = std::min(60.0, budget * 0.25);
    const bool clearing = mayClear && !small && (budget >= 100 || clearFirstAtAnyBudget || clearingAtAnyBudget);
    if (onSolverReplayCost) onSolverReplayCost(mayClear, solver.replayCost);
    // Without clearing, the plan's own attempts plan to the deadline, and core's replay of their
    // plan follows it: they stop earlier by that replay, at core's cost per maneuver as measured on
    // samples of their plans (ConstructiveSettings::measure_replay; a 10,000-cube pair at 60 s ended
    // 1.5 s over its budget before: 29,583 maneuvers replayed after the deadline). The plans of
    // clearing the target first are given theirs.
    auto measuring = [&](Solver& measured) {
        return [&, into = &measured](const std::vector<Step>& steps) {
            // The plan's last maneuvers replayed by core from where they start (the cubes moved
            // there by the planner's own rules, which cost next to nothing).
            const std::size_t n = std::min(steps.size(), replaySampleManeuvers);
            Problem before = base;
            for (std::size_t k = 0; k + n < steps.size(); ++k) before.move(steps[k]);
            Lattice from;
            for (std::size_t s = 0; s < before.cell_of.size(); ++s)
                from.add({before.id_of[s], before.grid.cell(before.cell_of[s]), {}, 0});
            const std::vector<Step> last(steps.end() - static_cast<std::ptrdiff_t>(n), steps.end());
            const double cost = kReplayMargin * coreReplayCost(from, toRequests(last), n);
            if (cost > into->replayCost) {
                into->replayCost = cost;
                if (onSolverReplayCost) onSolverReplayCost(mayClear, cost);
            }
            return cost;
        };
    };
    if (mayClear && !clearing) solver.measureReplay = measuring(solver);
    // Where the target may be cleared first, that frees walled-in cubes; digging them out deep
    // made the attempts before it complete by a longer way (ConstructiveSettings::dig_deep).
    solver.digDeep = once.dig_deep && !clearing;
    solver.bothFirst = clearing;
    // The cubes in place that stay while the target is cleared (keptCore()).
    std::vector<Vec3i> keep;
    if (clearing)
        for (int c : keptCore(base)) keep.push_back(base.grid.cell(c));
    // Core's replays of the clearing's plans and the continuation's, as measured on this run: the
    // plans after the first clearing stop earlier by what their own replays take at that cost.
    CoreReplayTime replays;
    // Clearing with its two phases' shares of what is left until `end` (in proportion when less
    // is left).
    // With the hollow-free cleared shape (clearedShape()) once the first clearing left a cube
    // still to place in a hollow the target encloses.
    bool hollowFree = false;
    auto clearOnce = [&](const PlanOptions& o, bool random, double end, int giveUpShortBy = -1) {
        const double share = std::min(std::max(0.0, end - watch.cpu()), clear_s + build_s);
        const double clearShare_s = share * clear_s / (clear_s + build_s);
        const double buildShare_s = share * build_s / (clear_s + build_s);
        std::optional<PlanResult> out =
            clearTheTarget(start, r.placed_target, keep, o, clearShare_s, buildShare_s, random, &replays,
                           kReplayMargin * replays.perManeuver(), hollowFree, giveUpShortBy);
        if (onClearing) onClearing(hollowFree, out ? out->matched : -1);
        return out;
    };
    // Very large cases whose target encloses hollows with start cubes in them are cleared at once:
    // the attempts before clearing got nowhere in their sixth of the budget (a random 10,000-cube
    // pair, seed 10,000,000, 62 start cubes in the target's hollows: 9,809 of 10,000 placed in
    // 100 s by the first attempt alone, while clearing placed more, docs/planner-history.md "Session 11:
    // 10,000 cubes"). Where no start cube is in a hollow (a shape moved by a cell, say), they may
    // well complete.
    const bool startInHollows = clearing && cubesInHollows(start, r.placed_target) > 0;
    const bool clearAtOnce = startInHollows && r.total > clearAtOnceMinCubes;
    // From a thousand cubes the same, with the hollow-free clearing after a first that falls
    // short: the attempts before clearing completed none of the six held-out-like problems
    // (traced in session 20: hull seed 2's reached 594 and 1,476 of 1,656, hull seed 3's 1,416 of
    // 1,641), and the sixth of the budget they took goes to the clearings and the shortening (the
    // same first plans 33-57 s earlier; session 21, 240 s, two runs each against main on the same
    // machine: docs/planner-history.md, "Session 21"). Not below: on a 98-cube typed shell with 27
    // start cubes in its hollow the attempts complete, and at 100 s gave 2,768 maneuvers against
    // 2,830 cleared at once (session 20).
    const bool noAttemptsFirst = startInHollows && r.total >= clearFirstMinCubes;
    Attempt best = clearing && (clearFirstAtAnyBudget || clearAtOnce || noAttemptsFirst)
                       ? Attempt{}
                       : solver.solve(base, 0, clearing ? std::min(budget - clear_s - build_s, budget / 6) : budget);
    bool cancelled = watch.cancelled();
    std::optional<PlanResult> cleared;
    if (clearing && !cancelled && best.matched < r.total) {
        // From a thousand cubes, where the hollow-free clearing may follow (below), the first
        // one's build gives up when its first forward attempt leaves more than one cube in 200
        // still to place, and the hollow-free clearing gets the time the build's continuations
        // and other attempts would have taken.
        const bool mayGiveUp = noAttemptsFirst && !clearAtOnce && clearingGiveUpShare > 0;
        cleared = clearOnce(options, false, budget, mayGiveUp ? r.total / clearingGiveUpShare : -1);
        // The clearing's plans have their own Watch: a cancel they saw is asked for again here.
        cancelled = !watch.poll(std::max(0, best.matched), static_cast<int>(best.steps.size()));
        // Fallen short with a cube still to place in a hollow the target encloses, walled in by
        // the build: the target cleared again, the cubes taken out of the hollows this time (a
        // hull problem, 1,378 cubes: 1,371-1,376 placed with three or four cubes in its rooms,
        // complete this way; the hollow-free shape on its own left the two other hull problems
        // measured short, which the first shape completes). The better plan stands. Only with
        // three quarters of a clearing's time left, as for the restarts. Not where the target was
        // cleared at once (very large cases), where the continuation below digs pockets open and
        // the walled-in cubes out: on the random 10,000-cube pair (600 s) the second clearing took
        // 90 s of the continuation's time for 23 cubes more (9,952 placed against the first's
        // 9,929). Whether the continuation does better with those 90 s is not shown: the three
        // runs measured all completed, their first complete plans at 353 s with the second
        // clearing and at 380 s and 503 s without it, an end game of a few cubes deciding.
        if (cleared && cleared->matched < r.total && !cancelled && budget - watch.cpu() >= 0.75 * (clear_s + build_s) &&
            !clearAtOnce && cubesInHollows(cleared->final, r.placed_target) > 0) {
            hollowFree = true;
            std::optional<PlanResult> again = clearOnce(options, false, budget);
            cancelled = !watch.poll(std::max(0, best.matched), static_cast<int>(best.steps.size()));
            if (again && (again->matched > cleared->matched ||
                          (again->matched == cleared->matched && again->steps.size() < cleared->steps.size())))
                cleared = std::move(again);
            else
                hollowFree = false;
        }
        if (cleared && cleared->matched < r.total && cleared->matched > best.matched && !cancelled &&
            watch.cpu() < budget) {
            // Clearing fell short but got further than building without it: the rest of the
            // budget plans on from where it stopped (a random 10,000-cube pair, 100 s: 9,933 of
            // 10,000 placed by clearing, against 9,768 by the attempts before it).
            // The continuation's plan is replayed by core after its deadline (at 10,000 cubes
            // 75-184 us a maneuver), and, joined to the clearing's plan (each replayed from where
            // the other ended), not again: its attempts stop earlier by what that replay takes, at
            // core's cost per maneuver as measured on the clearing's plans.
            PlanOptions o = options;
            o.anywhere = false;
            o.time_s = budget - watch.cpu();
            if (options.move_cap > 0) o.move_cap = options.move_cap - static_cast<int>(cleared->steps.size());
            // Room for a move of each cube not in place (a cap of 0 would mean none; a plan that
            // ends at the cap has none).
            if (options.move_cap <= 0 || o.move_cap >= r.total - cleared->matched) {
                // Part of the clearing's way, so without the deep digs, as measured (JWST, the
                // held-out-like problems); whether they would help here is not measured.
                const PlanResult on = planOnce(cleared->final, r.placed_target, o,
                                               {.may_clear = false,
                                                .dig_deep = false,
                                                .assign_permille = kAssignAfterClearing,
                                                .replays = &replays,
                                                .replay_cost = kReplayMargin * replays.perManeuver()});
                if (on.status != PlanStatus::BadInput && on.matched > cleared->matched) {
                    cleared->steps.insert(cleared->steps.end(), on.steps.begin(), on.steps.end());
                    cleared->final = on.final;
                    cleared->pivots += on.pivots;
                    cleared->traversals += on.traversals;
                    cleared->matched = on.matched;
                    cleared->status = on.status;
                }
            }
            cancelled = !watch.poll(std::max(0, best.matched), static_cast<int>(best.steps.size()));
        } else if ((!cleared || cleared->matched < r.total) && !cancelled && watch.cpu() < budget) {
            // Clearing could not be set up or fell short: the rest goes back to building, with
            // other random choices than the attempts before, and digging deep (dig_deep) from its
            // first attempt on, since the clearing did not free the cubes.
            PlanOptions more = options;
            more.seed = options.seed + 7919;
            Solver again{more, watch, small};
            again.shallowFirst = false;
            // Its plan is replayed by core after the deadline: its attempts stop earlier by that, at
            // the cost measured on the clearing's replays, or on their own plan.
            again.replayCost = kReplayMargin * replays.perManeuver();
            again.measureReplay = measuring(again);
            Attempt second = again.solve(base, 0, budget);
            if (second.matched >= 0 && second.better(best)) best = std::move(second);
            cancelled = watch.cancelled();
        }
    }
    r.method = "constructive";
    // A plan in the planner's own terms for the shortening, when every cell it visits is on this
    // grid (empty otherwise).
    auto stepsOf = [&](const std::vector<ManeuverRequest>& requests) {
        std::vector<Step> out;
        Problem p = base;
        std::vector<int> slotOf;
        for (std::size_t s = 0; s < p.id_of.size(); ++s) {
            if (static_cast<std::size_t>(p.id_of[s]) >= slotOf.size())
                slotOf.resize(static_cast<std::size_t>(p.id_of[s]) + 1, -1);
            slotOf[static_cast<std::size_t>(p.id_of[s])] = static_cast<int>(s);
        }
        for (const ManeuverRequest& q : requests) {
            const int slot = slotOf[static_cast<std::size_t>(q.cube_id)];
            const int from = p.cell_of[slot];
            const std::uint8_t m =
                static_cast<std::uint8_t>(axisIndex(q.axis) * 2 + (q.direction == Direction::CW ? 1 : 0));
            bool trav = false;
            const int to = p.grid.legal(from, m, &trav);
            if (to < 0) return std::vector<Step>{};
            const Step st{slot, from, to, m, trav};
            p.move(st);
            out.push_back(st);
        }
        return out;
    };
    r.steps = toRequests(best.steps);
    if (cleared && (cleared->matched > best.matched ||
                    (cleared->matched == best.matched && cleared->steps.size() < best.steps.size()))) {
        r.steps = cleared->steps;
        best.matched = cleared->matched;
        best.capped = cleared->status == PlanStatus::CapReached;
        r.method = "constructive, target cleared first";
        best.steps = stepsOf(r.steps);
    }
    std::optional<std::vector<ManeuverRequest>> fallback; // the plan as built, when shortening changed it
    // Shortening: whatever building left of the budget, anytime (the best plan so far stands).
    if (mayClear && !cancelled && best.matched == r.total) {
        r.first_plan = static_cast<int>(r.steps.size());
        r.first_plan_s = watch.cpu();
        watch.setBestPlan(r.first_plan);
        const std::vector<ManeuverRequest> unshortened = r.steps;
        // Core's replay of the plan follows the shortening: its time is reserved (the cost per
        // maneuver measured on this run, times the plan's length, which shortening only cuts), so
        // the whole run ends within the budget (a 10,000-cube pair: 77,658 maneuvers, 12-14 s).
        // Measured on the clearing's plans where they ran (the plan came from them, or from a problem
        // as large), else on this plan's beginning.
        const double replayCost = replays.maneuvers > 0
                                      ? replays.perManeuver()
                                      : coreReplayCost(start, r.steps, std::max<std::size_t>(200, r.steps.size() / 20));
        ReplayReserve reserve{replayCost, r.steps.size(),
                              kReplayMargin * replayCost * static_cast<double>(r.steps.size()), 0, budget};
        reserve.until_s = budget - reserve.reserve_s;
        if (onReplayReserve) {
            onReplayReserve(reserve);
            reserve.until_s = budget - reserve.reserve_s;
        }
        const double shortenUntil = reserve.until_s;
        if (!best.steps.empty()) {
            if (small) {
                Problem p = base;
                // Half of what is left for the choice of trips, the rest for single maneuvers,
                // which can interleave trips.
                if (beamShorter(p, best.steps, (shortenUntil - watch.cpu()) * 0.5, watch)) r.method = "search";
                if (shortenUntil > watch.cpu() && searchShorter(p, best.steps, shortenUntil - watch.cpu(), watch))
                    r.method = "search";
            }
            if (shortenPlan(base, best.steps, shortenUntil, watch) > 0) r.method += ", shortened";
            // Whole journeys of cubes re-planned and end cells swapped (planner_reroute.cpp), then
            // runs and merges again on what that joined. `stalled`: the stall rule stopped it.
            auto journeys = [&](std::vector<Step>& steps, unsigned seed, RerouteStall stall = {},
                                bool* stalled = nullptr) {
                RerouteStats stats;
                const int went = rerouteTrips(base, steps, shortenUntil, watch, seed, &stats, stall);
                if (stalled) *stalled = stats.stalled;
                if (went <= 0) return false;
                shortenPlan(base, steps, shortenUntil, watch);
                return true;
            };
            // The journeys pass and windows of trips re-planned by the beam search (runs and merges
            // again on what they changed), in turn: the windows' rounds from the smallest, each
            // again while it takes maneuvers out, and between two of their passes the journeys
            // pass while it gains faster than the last pass of windows did (over a slice of the
            // budget); after a pass of windows that took nothing out, and once every round has
            // found nothing, the journeys pass runs to its end. Until then, or until the time is
            // up. What each finds gives the other new room, and a journeys pass that starts afresh
            // finds what one that ran on did not (JWST, seed 1, 240 s: 2,568 commands against
            // 3,004, where the journeys pass took all the time; planner-history.md, "Session 17").
            // `journeysDone`: the plan has had a whole journeys pass already. Returns whether the
            // journeys pass and whether windows made the plan shorter.
            auto journeysAndWindows = [&](std::vector<Step>& steps, unsigned seed, bool journeysDone) {
                std::pair<bool, bool> gained{false, false};
                if (small) {
                    if (!journeysDone) gained.first = journeys(steps, seed);
                    return gained;
                }
                const double slice_s = std::max(kRateSliceMin_s, budget * kRateSliceShare);
                int round = 0;
                double windowsPerS = 0;
                auto windowPass = [&](double until) {
                    const double t0 = watch.cpu();
                    const std::size_t was = steps.size();
                    bool cheaper = false;
                    replanWindowsOnce(base, steps, round, until, watch, &cheaper);
                    if (cheaper) shortenPlan(base, steps, shortenUntil, watch);
                    // Signed: a window a traversal cheaper may in rare cases take more maneuvers.
                    const long went = static_cast<long>(was) - static_cast<long>(steps.size());
                    if (onShorteningPass) onShorteningPass(true, round, false, 0, steps.size());
                    windowsPerS = static_cast<double>(std::max(0L, went)) / std::max(1e-3, watch.cpu() - t0);
                    gained.second = gained.second || went > 0;
                    // A pass its deadline cut short says nothing of the next round.
                    if (!cheaper && watch.cpu() < until) ++round;
                    return cheaper;
                };
                // The windows' pace, first on a slice of the plan: what the journeys pass must keep
                // up. The journeys pass runs again only when it found something last time (or its
                // stall rule stopped it) or windows have changed the plan since.
                bool journeysMayGain = windowPass(std::min(shortenUntil, watch.cpu() + slice_s)) || !journeysDone;
                for (unsigned k = 1; watch.cpu() < shortenUntil && !watch.cancelled(); ++k) {
                    const bool toItsEnd = round >= windowRounds() || windowsPerS <= 0;
                    if (journeysMayGain) {
                        const RerouteStall stall = toItsEnd ? RerouteStall{} : RerouteStall{slice_s, windowsPerS};
                        bool stalled = false;
                        journeysMayGain = journeys(steps, seed + k, stall, &stalled);
                        gained.first = gained.first || journeysMayGain;
                        journeysMayGain = journeysMayGain || stalled;
                        if (onShorteningPass) onShorteningPass(false, round, !toItsEnd, stall.min_per_s, steps.size());
                    }
                    if (round >= windowRounds()) break;
                    journeysMayGain = windowPass(shortenUntil) || journeysMayGain;
                }
                return gained;
            };
            auto shortenBest = [&](unsigned seed, bool journeysDone) {
                const auto [j, w] = journeysAndWindows(best.steps, seed, journeysDone);
                if (j && r.method.find("journeys") == std::string::npos) r.method += ", journeys re-planned";
                if (w && r.method.find("windows") == std::string::npos) r.method += ", windows re-planned";
            };
            shortenBest(options.seed, false);
            // Anytime: the time left builds other complete plans (other random choices) and
            // shortens each; the shortest stands. A plan that came from clearing the target first
            // gets other clearings while their share of the budget is left (the attempts without
            // clearing did not get there). Small cases had the search instead.
            const bool fromClearing = r.method.find("cleared") != std::string::npos;
            unsigned restart = 1;
            // withWindows: a restart's plan near the best one gets its windows re-planned too.
            auto restarts = [&](double until, bool withWindows) {
                for (; !small && watch.cpu() < until && !watch.cancelled(); ++restart) {
                    PlanOptions other = options;
                    other.seed = options.seed + 104'729u * restart;
                    Attempt next;
                    if (fromClearing) {
                        if (until - watch.cpu() < 0.75 * (clear_s + build_s)) break;
                        const std::optional<PlanResult> again = clearOnce(other, true, shortenUntil);
                        // A cancel seen only by the clearing's own plans is seen here too.
                        if (!watch.poll(r.total, static_cast<int>(best.steps.size()))) break;
                        if (!again || again->matched != r.total) continue;
                        next.steps = stepsOf(again->steps);
                        if (next.steps.size() != again->steps.size()) continue;
                    } else {
                        Solver again{other, watch, false, true};
                        again.digDeep = solver.digDeep;
                        next = again.solve(base, 0, shortenUntil);
                        if (next.matched != r.total) continue;
                    }
                    shortenPlan(base, next.steps, shortenUntil, watch);
                    journeys(next.steps, other.seed);
                    const bool windowed = withWindows && next.steps.size() * 10 < best.steps.size() * 11 &&
                                          journeysAndWindows(next.steps, other.seed, true).second;
                    if (next.steps.size() < best.steps.size()) {
                        best.steps = std::move(next.steps);
                        if (r.method.find("restarts") == std::string::npos) r.method += ", best of restarts";
                        if (windowed && r.method.find("windows") == std::string::npos)
                            r.method += ", windows re-planned";
                    }
                }
            };
            // Half of what is left for restarts with the journeys pass alone, then the best plan
            // shortened as above if one of them won, then restarts again with whatever is left.
            const std::size_t beforeRestarts = best.steps.size();
            restarts(watch.cpu() + (shortenUntil - watch.cpu()) * kRestartShare, false);
            if (best.steps.size() < beforeRestarts) shortenBest(options.seed + restart, true);
            restarts(shortenUntil, true);
            r.steps = toRequests(best.steps);
        }
        // Round trips dropped by core's rules, with what is left before the reserve, when that
        // holds its first replay and a round (two more).
        if (shortenUntil - watch.cpu() > 3 * replayCost * static_cast<double>(r.steps.size()))
            dropRoundTrips(start, r.steps, shortenUntil - watch.cpu(), options.cancel);
        if (r.steps != unshortened) fallback = unshortened;
        cancelled = watch.cancelled();
    }
    // Core has the last word, in one replay of the plan: shortening keeps the plan legal by the
    // planner's rules, and where core disagrees with a shortened plan, the plan as built stands
    // (replayed in its turn). Restarts end with other cubes of a type on the cells, and
    // orientations may differ: what counts is a legal plan that places every cube. A plan from
    // clearing the target first that was not changed since was replayed piece by piece where it
    // was planned, each piece from where the one before ended.
    bool legal = true;
    if (cleared && !beforeCoreReplay && r.steps == cleared->steps) {
        r.final = std::move(cleared->final);
        r.pivots = cleared->pivots;
        r.traversals = cleared->traversals;
        r.matched = countMatched(r.final, r.placed_target, options.use_types);
    } else {
        if (beforeCoreReplay) beforeCoreReplay(r.steps);
        const std::clock_t replayFrom = std::clock();
        legal = checkWithCore(r, start);
        if (once.replays) {
            once.replays->seconds += secondsSince(replayFrom);
            once.replays->maneuvers += r.steps.size();
        }
        r.matched = countMatched(r.final, r.placed_target, options.use_types);
        if (fallback && (!legal || r.matched != r.total)) {
            r.steps = std::move(*fallback);
            r.message = {};
            if (beforeCoreReplay) beforeCoreReplay(r.steps);
            legal = checkWithCore(r, start);
            r.matched = countMatched(r.final, r.placed_target, options.use_types);
        }
    }
    r.elapsed_s = watch.elapsed();
    r.processor_s = watch.cpu();
    if (!legal)
        r.status = PlanStatus::Stuck;
    else if (r.matched == r.total)
        r.status = PlanStatus::Reached;
    else if (cancelled)
        r.status = PlanStatus::Cancelled;
    else if (best.capped || best.capHit)
        r.status = PlanStatus::CapReached;
    else
        r.status = PlanStatus::Stuck;
    if (legal && r.status == PlanStatus::Stuck)
        r.message = {EVMC_MSG("no legal way on was found with %1 of %2 cubes in place"),
                     {std::to_string(r.matched), std::to_string(r.total)}};
    return r;
}

} // namespace

} // namespace evmc::core
