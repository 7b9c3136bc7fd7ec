// The planner's plans replayed with core's rules: legal, connected after every step, ending in the
// target; the paper's shapes within the hand plans' maneuver counts; random pairs; caps, types,
// cancellation and bad input.
#include "plan_check.h"
#include "planner_problem.h"

#include "evmc/planner/planner_parallel.h"
#include "evmc/core/replay.h"
#include "evmc/core/script.h"

#include <gtest/gtest.h>

#include <cctype>
#include <ctime>
#include <map>
#include <ostream>

namespace evmc::core {
namespace {

using test::checkPlan;
using test::loadShape;
using test::randomShape;

struct PaperCase {
    const char* from;
    const char* to;
    bool anywhere;
    int handPlan; // the paper's hand-scripted maneuver count
};

// What a failure prints for a case, and the case's test name (stable, selectable with ctest -R).
std::string caseName(const PaperCase& c)
{
    std::string from = c.from, to = c.to;
    from[0] = static_cast<char>(std::toupper(from[0]));
    to[0] = static_cast<char>(std::toupper(to[0]));
    return from + "To" + to + (c.anywhere ? "Anywhere" : "InPlace");
}

void PrintTo(const PaperCase& c, std::ostream* os)
{
    *os << c.from << " to " << c.to << (c.anywhere ? " anywhere" : " in place") << " (hand plan " << c.handPlan << ")";
}

class PaperShapes : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperShapes, ReachesTheTargetWithinTheHandPlan)
{
    const PaperCase& c = GetParam();
    const Lattice a = loadShape(std::string("resources/shapes/") + c.from + ".json");
    const Lattice b = loadShape(std::string("resources/shapes/") + c.to + ".json");
    PlanOptions o;
    o.anywhere = c.anywhere;
    o.time_s = 5;
    const PlanResult r = plan(a, targetFromLattice(b), o);
    ASSERT_EQ(r.status, PlanStatus::Reached) << r.message.format();
    EXPECT_EQ(checkPlan(a, r, false), "");
    EXPECT_EQ(countMatched(r.final, r.placed_target, false), 19);
    EXPECT_LE(static_cast<int>(r.steps.size()), c.handPlan) << c.from << " to " << c.to;
    EXPECT_EQ(r.pivots + r.traversals, static_cast<int>(r.steps.size()));
    if (!c.anywhere) {
        EXPECT_EQ(r.translation, Vec3i{});
    }
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperShapes,
    ::testing::Values(PaperCase{"chair", "table", true, 22}, PaperCase{"chair", "table", false, 22},
                      PaperCase{"table", "couch", true, 40}, PaperCase{"table", "couch", false, 40}),
    [](const ::testing::TestParamInfo<PaperCase>& param_info) { return caseName(param_info.param); });

TEST(Planner, RandomPairsAreSolvedWithLegalPlans)
{
    // Property: for random connected pairs, in place and anywhere, the plan replays legally and
    // keeps the cubes connected; and these seeds are all solved.
    std::mt19937 rng(2024);
    for (int k = 0; k < 12; ++k) {
        const int n = 10 + static_cast<int>(rng() % 31);
        const Lattice a = randomShape(n, rng);
        const Lattice b = randomShape(n, rng);
        PlanOptions o;
        o.anywhere = k % 2 == 1;
        o.search_max_cubes = 0; // the constructive method alone, fast
        o.time_s = 1;           // the rest of the budget would go into restarts and shortening
        const PlanResult r = plan(a, targetFromLattice(b), o);
        EXPECT_EQ(checkPlan(a, r, false), "") << "pair " << k << " n=" << n;
        EXPECT_TRUE(r.reached()) << "pair " << k << " n=" << n << ": " << r.matched << "/" << r.total;
    }
}

TEST(Planner, RandomHundredCubePairsAreSolved)
{
    std::mt19937 rng(7);
    for (int k = 0; k < 4; ++k) {
        const Lattice a = randomShape(100, rng);
        const Lattice b = randomShape(100, rng);
        PlanOptions o;
        o.time_s = 5;
        const PlanResult r = plan(a, targetFromLattice(b), o);
        EXPECT_EQ(checkPlan(a, r, false), "") << "pair " << k;
        // Far below the 1.2 n^2 of planning through a line.
        EXPECT_LT(static_cast<double>(r.steps.size()), 0.2 * 100 * 100) << "pair " << k;
    }
}

// Plans the benchmark's random pair of n cubes from `seed` in place with the constructive method,
// and checks that the plan is legal and complete. stopAtFirst: cancel once a plan is complete.
void expectRandomPairSolved(int n, unsigned seed, double time_s, bool stopAtFirst)
{
    std::mt19937 rng(seed);
    const Lattice a = randomShape(n, rng);
    const Lattice b = randomShape(n, rng);
    PlanOptions o;
    o.search_max_cubes = 0;
    o.time_s = time_s;
    if (stopAtFirst) o.progress = [](const PlanProgress& p) { return p.best_plan == 0; };
    const PlanResult r = plan(a, targetFromLattice(b), o);
    EXPECT_EQ(checkPlan(a, r, false), "") << "seed " << seed;
    EXPECT_TRUE(r.reached()) << "seed " << seed << ": " << r.matched << "/" << r.total;
}

TEST(Planner, PairThatOnceStoppedThreeCubesShortIsSolved)
{
    // The first 100-cube pair of the benchmark (seed 1100): the constructive method alone walled
    // in three target cells; the seal guard, the build order of taking the target apart and the
    // bridges from backward attempts solve it.
    expectRandomPairSolved(100, 1100, 10, false);
}

TEST(Planner, FiveHundredCubePairThatOnceStoppedOneCubeShortIsSolved)
{
    // The first 500-cube pair of the benchmark (seed 500000): its start encloses empty target
    // cells (cavities no cube can reach), and every attempt stopped 1-6 cubes short (498 of 500
    // with 60 s before session 6). Now the first complete plan comes within about a second
    // (cavities dug open first, no shake or search sealing one, pockets relayed outwards, the
    // peel order first); the test stops there.
    expectRandomPairSolved(500, 500000, 10, true);
}

TEST(Planner, RoundTripsAreDroppedFromAPlan)
{
    // A plan with a detour put in: some cube moves away and straight back in the middle of it.
    const Lattice a = loadShape("resources/shapes/chair.json");
    const Lattice b = loadShape("resources/shapes/table.json");
    PlanOptions o;
    o.anywhere = true;
    o.time_s = 3;
    const PlanResult r = plan(a, targetFromLattice(b), o);
    ASSERT_TRUE(r.reached());
    const std::size_t k = r.steps.size() / 2;
    Lattice mid = a;
    for (std::size_t i = 0; i < k; ++i) apply(mid, *resolve(mid, r.steps[i]).maneuver);
    std::vector<ManeuverRequest> detour;
    for (const Cube& c : mid.cubes()) {
        for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
            const ManeuverRequest there{c.id, axis, Direction::CCW, 0}, back{c.id, axis, Direction::CW, 0};
            const Resolution go = resolve(mid, there);
            if (!go.ok()) continue;
            Lattice moved = mid;
            apply(moved, *go.maneuver);
            const Resolution ret = resolve(moved, back);
            if (ret.ok() && ret.maneuver->to == c.cell) detour = {there, back};
            if (!detour.empty()) break;
        }
        if (!detour.empty()) break;
    }
    ASSERT_FALSE(detour.empty());
    std::vector<ManeuverRequest> steps = r.steps;
    steps.insert(steps.begin() + static_cast<std::ptrdiff_t>(k), detour.begin(), detour.end());
    EXPECT_EQ(dropRoundTrips(a, steps), 2);
    EXPECT_EQ(steps.size(), r.steps.size());
    Lattice end = a;
    for (const ManeuverRequest& q : steps) {
        const Resolution res = resolve(end, q);
        ASSERT_TRUE(res.ok());
        apply(end, *res.maneuver);
    }
    EXPECT_EQ(end, r.final);

    // A plan that does not replay is left as it is.
    std::vector<ManeuverRequest> broken{{999, Axis::Z, Direction::CCW, 0}};
    EXPECT_EQ(dropRoundTrips(a, broken), 0);
    EXPECT_EQ(broken.size(), 1u);
}

TEST(Planner, AnIllegalPlanIsCutOffAtTheRefusedStepByTheReplayGuard)
{
    // The guard before returning: a plan core refuses at some step is cut off there, Stuck, with
    // core's refusal as the message. The hook puts a refused maneuver into the finished plan.
    const Lattice a = loadShape("resources/shapes/chair.json");
    const Lattice b = loadShape("resources/shapes/table.json");
    std::vector<ManeuverRequest> original;
    std::size_t at = 0;
    std::string refusal;
    Lattice before;
    // Handed every plan core replays at the end (a shortened plan core refused is followed by
    // the plan as built): a refused maneuver goes into each.
    planner_detail::beforeCoreReplay = [&](std::vector<ManeuverRequest>& steps) {
        refusal.clear();
        original = steps;
        at = steps.size() / 2;
        before = a;
        for (std::size_t k = 0; k < at; ++k) apply(before, *resolve(before, steps[k]).maneuver);
        for (const Cube& c : before.cubes())
            for (Axis axis : {Axis::X, Axis::Y, Axis::Z})
                for (Direction d : {Direction::CCW, Direction::CW}) {
                    const ManeuverRequest q{c.id, axis, d, 0};
                    const Resolution res = resolve(before, q);
                    if (res.ok() || !refusal.empty()) continue;
                    refusal = res.refusal->message().format();
                    steps.insert(steps.begin() + static_cast<std::ptrdiff_t>(at), q);
                }
    };
    PlanOptions o;
    o.anywhere = true;
    o.time_s = 2;
    const PlanResult r = plan(a, targetFromLattice(b), o);
    planner_detail::beforeCoreReplay = nullptr;
    ASSERT_FALSE(refusal.empty());
    ASSERT_GT(original.size(), 2u);
    EXPECT_EQ(r.status, PlanStatus::Stuck);
    EXPECT_EQ(r.message.format(), refusal);
    ASSERT_EQ(r.steps.size(), at);
    EXPECT_TRUE(std::equal(r.steps.begin(), r.steps.end(), original.begin()));
    EXPECT_EQ(r.final, before);
    EXPECT_EQ(checkPlan(a, r, false, false), "");
}

TEST(Planner, TypedTargetPutsEveryCubeOnACellOfItsType)
{
    std::mt19937 rng(77);
    for (int k = 0; k < 4; ++k) {
        Lattice a = randomShape(30, rng);
        const Lattice shape = randomShape(30, rng);
        std::vector<TargetCell> target = targetFromLattice(shape);
        // Types 0..2 in equal numbers, shuffled differently on both sides.
        std::vector<int> types(30);
        for (int i = 0; i < 30; ++i) types[i] = i % 3;
        std::shuffle(types.begin(), types.end(), rng);
        Lattice typed;
        for (std::size_t i = 0; i < a.cubes().size(); ++i) {
            Cube c = a.cubes()[i];
            c.type = types[i];
            typed.add(c);
        }
        std::shuffle(types.begin(), types.end(), rng);
        for (int i = 0; i < 30; ++i) target[i].type = types[i];
        PlanOptions o;
        o.use_types = true;
        o.anywhere = true;
        o.search_max_cubes = 0;
        o.time_s = 1;
        const PlanResult r = plan(typed, target, o);
        EXPECT_EQ(checkPlan(typed, r, true), "") << "pair " << k;
        for (const TargetCell& t : r.placed_target) {
            const Cube* c = r.final.at(t.cell);
            ASSERT_NE(c, nullptr);
            EXPECT_EQ(c->type, t.type);
        }
    }
}

TEST(Planner, MoveCapStopsShortAndReportsTheOverlap)
{
    const Lattice a = loadShape("resources/shapes/table.json");
    const Lattice b = loadShape("resources/shapes/couch.json");
    PlanOptions o;
    o.move_cap = 6;
    const PlanResult r = plan(a, targetFromLattice(b), o);
    EXPECT_EQ(r.status, PlanStatus::CapReached);
    EXPECT_LE(r.steps.size(), 6u);
    EXPECT_EQ(checkPlan(a, r, false, false), "");
    EXPECT_GT(r.matched, countMatched(a, targetFromLattice(b), false));
    EXPECT_LT(r.matched, 19);
}

TEST(Planner, AlreadyInPlaceNeedsNoManeuver)
{
    const Lattice a = loadShape("resources/shapes/couch.json");
    std::vector<TargetCell> t = targetFromLattice(a);
    for (auto& c : t) c.cell += Vec3i{5, -2, 7};
    PlanOptions o;
    o.anywhere = true;
    const PlanResult r = plan(a, t, o);
    EXPECT_EQ(r.status, PlanStatus::Reached);
    EXPECT_TRUE(r.steps.empty());
    EXPECT_EQ(r.translation, (Vec3i{-5, 2, -7}));
}

TEST(Planner, TheTimeBudgetCoversBothPhasesInProcessorTime)
{
    // Two seconds for building and shortening together: chair to table in place used to take
    // 4.2 s for a 20 s constructive budget plus 4 s of search. The bound is generous (a
    // phase may overrun by one step of its work), but far below the old total.
    const Lattice a = loadShape("resources/shapes/chair.json");
    const Lattice b = loadShape("resources/shapes/table.json");
    PlanOptions o;
    o.time_s = 2;
    int lastBest = 0;
    o.progress = [&](const PlanProgress& p) {
        EXPECT_LE(p.processor_s, 3.5);
        if (p.best_plan > 0) lastBest = p.best_plan;
        return true;
    };
    const std::clock_t began = std::clock();
    const PlanResult r = plan(a, targetFromLattice(b), o);
    const double used = static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC;
    EXPECT_LT(used, 3.5);
    EXPECT_LT(r.processor_s, 3.5);
    EXPECT_GT(r.processor_s, 0.0);
    EXPECT_EQ(r.status, PlanStatus::Reached);
    EXPECT_EQ(checkPlan(a, r, false), "");
    // The progress reports knew the best complete plan, which shortening only shortens.
    EXPECT_GT(r.first_plan, 0);
    EXPECT_LE(static_cast<int>(r.steps.size()), r.first_plan);
    if (lastBest > 0) {
        EXPECT_LE(lastBest, r.first_plan);
    }
}

TEST(Planner, FarApartShapesAreRefusedUpFrontWithTheLimitNamed)
{
    // The reproducer: a dense grid over this box would take terabytes; the planner refuses
    // before allocating anything.
    Lattice a;
    a.add({1, {0, 0, 0}, {}, 0});
    a.add({2, {1, 0, 0}, {}, 0});
    const std::vector<TargetCell> far{{{1'000'000, 1'000'000, 1'000'000}, 0}, {{999'999, 1'000'000, 1'000'000}, 0}};
    const PlanResult r = plan(a, far);
    EXPECT_EQ(r.status, PlanStatus::BadInput);
    const std::string m = r.message.format();
    EXPECT_NE(m.find("1000001 x 1000001 x 1000001"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(std::int64_t{1} << 22)), std::string::npos) << m;
    EXPECT_TRUE(r.steps.empty());

    // Far apart along one axis only, the box stays small: it is planned (or found stuck), not refused.
    const std::vector<TargetCell> along{{{300, 0, 0}, 0}, {{301, 0, 0}, 0}};
    PlanOptions o;
    o.time_s = 0.5;
    o.search_max_cubes = 0;
    const PlanResult s = plan(a, along, o);
    EXPECT_NE(s.status, PlanStatus::BadInput) << s.message.format();
    EXPECT_EQ(checkPlan(a, s, false, false), "");
}

TEST(Planner, AHugeConfigurationOntoItselfNeedsNoGrid)
{
    // A line of 200,000 cubes: its grid would have 24 million cells. Onto itself it needs no
    // maneuver and no grid; moved by one cell it is refused with the limit named.
    Lattice line;
    std::vector<TargetCell> same, shifted;
    for (int i = 0; i < 200'000; ++i) {
        line.add({i + 1, {i, 0, 0}, {}, 0});
        same.push_back({{i, 0, 0}, 0});
        shifted.push_back({{i, 1, 0}, 0});
    }
    PlanOptions o;
    o.anywhere = true;
    const PlanResult r = plan(line, same, o);
    EXPECT_EQ(r.status, PlanStatus::Reached);
    EXPECT_TRUE(r.steps.empty());
    EXPECT_EQ(r.matched, 200'000);
    const PlanResult s = plan(line, shifted);
    EXPECT_EQ(s.status, PlanStatus::BadInput);
    EXPECT_NE(s.message.format().find("limit of"), std::string::npos) << s.message.format();
    // Anywhere on so many cubes is refused too (every cube votes with every cell).
    const PlanResult t = plan(line, shifted, o);
    EXPECT_EQ(t.status, PlanStatus::BadInput);
    EXPECT_NE(t.message.format().find("20000"), std::string::npos) << t.message.format();
}

TEST(Planner, RejectsMismatchedInput)
{
    const Lattice a = loadShape("resources/shapes/chair.json");
    std::vector<TargetCell> t = targetFromLattice(a);
    t.pop_back();
    EXPECT_EQ(plan(a, t).status, PlanStatus::BadInput);
    t = targetFromLattice(a);
    t.back().cell = t.front().cell;
    EXPECT_EQ(plan(a, t).status, PlanStatus::BadInput);
    t = targetFromLattice(a);
    t.back().cell = {40, 40, 40};
    EXPECT_EQ(plan(a, t).status, PlanStatus::BadInput);
    t = targetFromLattice(a);
    t.front().type = 3;
    PlanOptions o;
    o.use_types = true;
    EXPECT_EQ(plan(a, t, o).status, PlanStatus::BadInput);
}

TEST(Planner, ProgressCanCancel)
{
    std::mt19937 rng(5);
    const Lattice a = randomShape(300, rng);
    const Lattice b = randomShape(300, rng);
    int calls = 0;
    PlanOptions o;
    o.progress = [&](const PlanProgress& p) {
        EXPECT_EQ(p.total, 300);
        return ++calls < 2;
    };
    const PlanResult r = plan(a, targetFromLattice(b), o);
    EXPECT_GE(calls, 1);
    if (!r.reached()) {
        EXPECT_EQ(r.status, PlanStatus::Cancelled);
    }
    EXPECT_EQ(checkPlan(a, r, false, false), "");

    std::atomic<bool> stop{true};
    PlanOptions o2;
    o2.cancel = &stop;
    const PlanResult r2 = plan(a, targetFromLattice(b), o2);
    EXPECT_EQ(r2.status, PlanStatus::Cancelled);
    EXPECT_TRUE(r2.steps.empty());
}

TEST(Planner, ProgressReportsTheBestPlanSoFarWhileRestartsAndWindowsShortenIt)
{
    // A 60-cube pair (large for the search, so restarts and windows shorten it): once there is a
    // complete plan, the length reported is the best one's and never grows while other plans
    // are tried and shortened, and the plan returned is no longer than the last one reported.
    std::mt19937 rng(12);
    const Lattice a = randomShape(60, rng);
    const Lattice b = randomShape(60, rng);
    std::vector<int> reported;
    PlanOptions o;
    o.time_s = 3;
    o.progress = [&](const PlanProgress& p) {
        if (p.best_plan > 0) reported.push_back(p.best_plan);
        return true;
    };
    const PlanResult r = plan(a, targetFromLattice(b), o);
    ASSERT_TRUE(r.reached());
    EXPECT_EQ(checkPlan(a, r, false), "");
    ASSERT_FALSE(reported.empty());
    EXPECT_LE(reported.front(), r.first_plan);
    for (std::size_t k = 1; k < reported.size(); ++k) ASSERT_LE(reported[k], reported[k - 1]) << "report " << k;
    EXPECT_LE(static_cast<int>(r.steps.size()), reported.back());
    EXPECT_LT(static_cast<int>(r.steps.size()), r.first_plan);
}

// The plan replayed by core from `start`, every step kept.
ReplayResult replayedPlan(const Lattice& start, const PlanResult& r)
{
    Script s;
    s.cubes = start.cubes();
    for (const auto& q : r.steps) s.steps.push_back({q, 0, {}, {}, {}});
    return replay(s);
}

// Runs a schedule round by round on the start: the cubes of a round leave together, so the cubes
// that stay must hold together while they are in flight, and everything after the round. Empty
// when it holds, else which round fails and how.
std::string roundsHoldTogether(const Lattice& start, const ReplayResult& rep, const ParallelSchedule& ps)
{
    std::vector<std::vector<std::size_t>> rounds(static_cast<std::size_t>(ps.rounds));
    for (std::size_t k = 0; k < rep.steps.size(); ++k)
        rounds[static_cast<std::size_t>(ps.round_of_step[k])].push_back(k);
    Lattice l = start;
    for (std::size_t r = 0; r < rounds.size(); ++r) {
        std::vector<Cube> flying;
        for (std::size_t k : rounds[r]) {
            const Cube* c = l.find(rep.steps[k].maneuver.cube_id);
            if (!c || c->cell != rep.steps[k].maneuver.from)
                return "round " + std::to_string(r) + ": cube not where its maneuver starts";
            flying.push_back(*c);
            l.remove(c->id);
        }
        if (!l.isConnected())
            return "round " + std::to_string(r) + " of " + std::to_string(rounds[r].size()) +
                   ": the cubes left apart while the others fly";
        for (std::size_t i = 0; i < flying.size(); ++i) {
            Cube c = flying[i];
            c.cell = rep.steps[rounds[r][i]].maneuver.to;
            if (l.add(c) != Lattice::AddError::None) return "round " + std::to_string(r) + ": a landing cell taken";
        }
        if (!l.isConnected()) return "round " + std::to_string(r) + ": apart after the round";
    }
    return "";
}

TEST(Planner, ParallelRoundsHoldTogetherWhileTheirCubesFly)
{
    // Disjoint cells are not enough for maneuvers to run at once: with all of a round's cubes in
    // flight the others must still be joined, and a round that runs before a maneuver that came
    // earlier in the plan sees a configuration the plan never had.
    std::mt19937 rng(3030);
    int checked = 0;
    for (int k = 0; k < 6; ++k) {
        const Lattice a = test::randomShape(100, rng);
        const Lattice b = test::randomShape(100, rng);
        PlanOptions o;
        o.time_s = 0.5;
        o.search_max_cubes = 0;
        const PlanResult r = plan(a, targetFromLattice(b), o);
        const ReplayResult rep = replayedPlan(a, r);
        ASSERT_TRUE(rep.ok());
        const ParallelSchedule ps = parallelSchedule(rep);
        EXPECT_EQ(roundsHoldTogether(a, rep, ps), "")
            << "pair " << k << ", " << rep.steps.size() << " maneuvers in " << ps.rounds << " rounds";
        checked += ps.widest > 1;
    }
    EXPECT_GE(checked, 3) << "rounds of more than one maneuver";
}

TEST(Planner, ParallelScheduleKeepsDependentManeuversApart)
{
    const Lattice a = loadShape("resources/shapes/table.json");
    const Lattice b = loadShape("resources/shapes/couch.json");
    PlanOptions o;
    o.time_s = 3;
    const PlanResult r = plan(a, targetFromLattice(b), o);
    ASSERT_TRUE(r.reached());
    const ReplayResult rep = replayedPlan(a, r);
    ASSERT_TRUE(rep.ok());
    const ParallelSchedule ps = parallelSchedule(rep);
    ASSERT_EQ(ps.round_of_step.size(), r.steps.size());
    EXPECT_LE(ps.rounds, static_cast<int>(r.steps.size()));
    EXPECT_GE(ps.widest, 1);
    EXPECT_LE(ps.parallel_s, ps.serial_s + 1e-9);
    // Any two maneuvers in one round touch disjoint cells; a later one never runs earlier than
    // one it shares a cell with.
    auto cellsOf = [&](std::size_t k) {
        const auto& m = rep.steps[k].maneuver;
        std::vector<Vec3i> c{m.from, m.to};
        c.insert(c.end(), m.required_empty.begin(), m.required_empty.end());
        c.insert(c.end(), m.required_occupied.begin(), m.required_occupied.end());
        return c;
    };
    for (std::size_t x = 0; x < rep.steps.size(); ++x)
        for (std::size_t y = x + 1; y < rep.steps.size(); ++y) {
            bool shared = false;
            for (const Vec3i& p : cellsOf(x))
                for (const Vec3i& q : cellsOf(y)) shared |= p == q;
            if (shared) {
                EXPECT_LT(ps.round_of_step[x], ps.round_of_step[y]) << x << " " << y;
            }
        }
}

} // namespace
} // namespace evmc::core
