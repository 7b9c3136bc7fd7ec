// The physics preview: conservation laws, magnets that do nothing when off, failures with their
// reasons, determinism, the paper's durations, and the independent pendulum model.
#include "evmc/core/replay.h"
#include "evmc/preview/fidelity.h"
#include "evmc/preview/margins.h"
#include "evmc/preview/maneuver_sim.h"
#include "evmc/preview/pendulum.h"
#include "evmc/preview/script_sim.h"
#include "evmc/preview/telemetry_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace evmc;
using namespace evmc::preview;

namespace {

const ForceLaw& law()
{
    static const ForceLaw l = paperForceLaw();
    return l;
}

const ForceLaw& physicalLaw()
{
    static const ForceLaw l = physicalForceLaw();
    return l;
}

struct Prepared {
    core::Script script;
    core::ReplayResult replayed;
    core::Lattice before;
};

Prepared prepare(const core::Script& s, const SimConfig& cfg)
{
    Prepared p{s, {}, s.initialLattice()};
    core::Script timed = s;
    timed.timing = previewTiming(s.timing, cfg);
    p.replayed = core::replay(timed);
    return p;
}

} // namespace

TEST(Preview, MicrogravityConservesMomentumAndAngularMomentum)
{
    // Every force is a pair, equal and opposite along the line joining the magnets, and the joints
    // are internal, so the free pair's momentum and angular momentum stay zero through launch,
    // swing, impact and catch.
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    const RunResult r = simulateScript(pivotPrimitive(), cfg, law());
    ASSERT_EQ(r.maneuvers.size(), 1u);
    const ManeuverResult& m = r.maneuvers.front();
    ASSERT_TRUE(m.ok());
    double maxKinetic = 0;
    for (const TelemetrySample& s : m.samples) {
        maxKinetic = std::max(maxKinetic, s.kinetic_J);
        EXPECT_LT(norm(s.momentum_kg_m_s), 1e-9) << "t " << s.t_s;
        EXPECT_LT(norm(s.angular_momentum_kg_m2_s), 1e-9) << "t " << s.t_s;
    }
    EXPECT_GT(maxKinetic, 1e-4); // it did move: the test is not about bodies at rest
}

TEST(Preview, MicrogravityWithoutMagnetsKeepsEveryCubeAtRest)
{
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    Prepared p = prepare(pivotPrimitive(), cfg);
    core::MagnetPlan off = p.replayed.steps[0].magnets;
    for (core::Phase& ph : off.phases)
        for (core::MagnetAssignment& a : ph.assignments) a.polarity = 0;
    const ManeuverInput in{&p.before, &p.replayed.steps[0].maneuver, &off, 0, 0};
    const ManeuverResult m = simulateManeuver(in, cfg, law());
    EXPECT_EQ(m.outcome, Outcome::DidNotReach);
    EXPECT_LT(std::fabs(m.max_angle_rad), 1e-12);
    const auto start = latticePoses(p.before, cfg.cube_size_m);
    ASSERT_FALSE(m.samples.empty());
    for (const TelemetrySample& s : m.samples) {
        EXPECT_EQ(s.kinetic_J, 0);
        for (const CubePose& pose : s.poses) {
            for (const CubePose& s0 : start) {
                if (s0.cube_id != pose.cube_id) continue;
                EXPECT_LT(norm(pose.position_m - s0.position_m), 1e-12);
            }
        }
    }
}

TEST(Preview, PivotInGravityFailsForWantOfForce)
{
    // Lifting the cube onto its neighbour needs m g a / 2 = 0.030 N m at the start; the launching
    // pair gives about 0.31 N at 60 mm, 0.019 N m, with the paper's mu, and 0.078 N, 0.0047 N m,
    // with the physical core (graded rods).
    for (const ForceLaw* l : {&law(), &physicalLaw()}) {
        SimConfig cfg;
        cfg.environment = Environment::Gravity;
        cfg.record_poses = false;
        const RunResult r = simulateScript(pivotPrimitive(), cfg, *l);
        ASSERT_EQ(r.maneuvers.size(), 1u);
        const ManeuverResult& m = r.maneuvers.front();
        EXPECT_EQ(m.outcome, Outcome::DidNotReach) << l->description;
        ASSERT_TRUE(m.reason.has_value());
        EXPECT_NE(m.reason->format().find("cube 2 did not reach"), std::string::npos) << m.reason->format();
        EXPECT_LT(m.max_angle_rad, 0.5);
        EXPECT_FALSE(r.ok());
        // The same pivot without gravity is caught: it is the weight, not the set-up, that stops it.
        cfg.environment = Environment::AirTable;
        EXPECT_TRUE(simulateScript(pivotPrimitive(), cfg, *l).ok()) << l->description;
    }
}

TEST(Preview, PivotSucceedsInMicrogravityAndOnTheAirTable)
{
    for (Environment e : {Environment::Microgravity, Environment::AirTable}) {
        SimConfig cfg;
        cfg.environment = e;
        const RunResult r = simulateScript(pivotPrimitive(), cfg, law());
        ASSERT_EQ(r.maneuvers.size(), 1u);
        EXPECT_TRUE(r.maneuvers[0].ok()) << environmentName(e);
        EXPECT_NEAR(r.maneuvers[0].max_angle_rad, 3.14159265358979, 0.05);
    }
}

TEST(Preview, TwoRunsAreIdentical)
{
    for (const core::Script& s : {pivotPrimitive(), traversalPrimitive()}) {
        SimConfig cfg;
        cfg.environment = Environment::AirTable;
        cfg.misalignment_m = 0.4e-3;
        cfg.misalignment_seed = 7;
        const RunResult a = simulateScript(s, cfg, law());
        const RunResult b = simulateScript(s, cfg, law());
        ASSERT_FALSE(a.maneuvers.empty());
        EXPECT_TRUE(a.maneuvers == b.maneuvers) << s.name;
        EXPECT_EQ(telemetryCsv(a), telemetryCsv(b));
    }
}

TEST(Preview, PaperTableReportsThePhysicsOfThePapersSchedules)
{
    const std::vector<PaperRow> rows = paperTable(SimConfig{}, law(), false);
    ASSERT_EQ(rows.size(), 3u);
    for (const PaperRow& r : rows) {
        SCOPED_TRACE(r.paper.name);
        const double total = r.timing.pivot_launch_s + r.timing.pivot_travel_s + r.timing.pivot_catch_s;
        const double total_t = r.timing.traversal_launch_s + r.timing.traversal_travel_s + r.timing.traversal_catch_s;
        EXPECT_NEAR(r.paper.kind == core::ManeuverKind::Pivot ? total : total_t, r.paper.paper_schedule_s, 1e-12);
        ASSERT_GT(r.result.arrival_s, 0);
        EXPECT_GT(r.result.peak_rate_rad_s, 0);
        EXPECT_GE(r.result.peak_rate_rad_s, std::fabs(r.result.impact_rate_rad_s) - 1e-12);
        if (r.result.ok()) {
            EXPECT_NEAR(r.spare_s, r.paper.paper_schedule_s - r.result.caught_s, 1e-12);
            EXPECT_GT(r.result.caught_s, r.result.arrival_s);
        } else {
            EXPECT_EQ(r.spare_s, -1);
        }
    }
}

TEST(Preview, ShortestCatchingPhasesAreBoundaries)
{
    // Bisection's answer must be a boundary: the phase found catches, 2 ms less does not.
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    const core::ManeuverTiming timing = scheduleOfLength(core::ManeuverKind::Pivot, 1.13);
    const CatchLimits l = catchLimits(pivotPrimitive(), core::ManeuverKind::Pivot, timing, cfg, law());
    ASSERT_GT(l.min_launch_s, 0);
    ASSERT_GE(l.min_travel_s, 0);
    EXPECT_LE(l.min_launch_s, timing.pivot_launch_s);
    auto caught = [&](double launch, double travel) {
        core::Script s = pivotPrimitive();
        s.timing = timing;
        s.timing.pivot_launch_s = launch;
        s.timing.pivot_travel_s = travel;
        const RunResult r = simulateScript(s, cfg, law());
        return !r.maneuvers.empty() && r.maneuvers[0].ok();
    };
    EXPECT_TRUE(caught(l.min_launch_s, timing.pivot_travel_s));
    EXPECT_FALSE(caught(l.min_launch_s - 2e-3, timing.pivot_travel_s));
    EXPECT_TRUE(caught(timing.pivot_launch_s, l.min_travel_s));
    if (l.min_travel_s > 2e-3) {
        EXPECT_FALSE(caught(timing.pivot_launch_s, l.min_travel_s - 2e-3));
    }
}

TEST(Preview, SwingFollowsTheForcesNotTheSchedule)
{
    // Weaker magnets swing slower: the reported swing must move with the current, whatever the schedule.
    auto swing = [&](double current_scale) {
        SimConfig cfg;
        cfg.environment = Environment::Microgravity;
        cfg.current_scale = current_scale;
        return simulateScript(pivotPrimitive(), cfg, law()).maneuvers.at(0).arrival_s;
    };
    const double full = swing(1.0), weak = swing(0.7);
    ASSERT_GT(full, 0);
    ASSERT_GT(weak, 0);
    EXPECT_GT(weak, 1.1 * full);
}

TEST(Preview, PendulumModelAgreesWithTheOdeHinge)
{
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    const Prepared p = prepare(pivotPrimitive(), cfg);
    const ManeuverResult ode = simulateScript(pivotPrimitive(), cfg, law()).maneuvers.at(0);
    PendulumOptions po;
    po.rigid_cubes = true;
    const PendulumTrace tr =
        simulatePendulum(p.before, p.replayed.steps[0].maneuver, p.replayed.steps[0].magnets, cfg, law(), po);
    ASSERT_FALSE(tr.error.has_value());
    ASSERT_GT(tr.arrival_s, 0);
    EXPECT_NEAR(tr.arrival_s, ode.arrival_s, 0.01 * ode.arrival_s);
    double worst = 0;
    for (std::size_t i = 0; i < tr.t_s.size() && i < ode.samples.size(); ++i) {
        if (ode.samples[i].t_s > ode.arrival_s) break;
        ASSERT_NEAR(tr.t_s[i], ode.samples[i].t_s, 1e-9);
        worst = std::max(worst, std::fabs(tr.angle_rad[i] - ode.samples[i].hinge_angle_rad));
    }
    EXPECT_LT(worst, 0.5 * 3.14159265358979 / 180);
}

TEST(Preview, PointMassPendulumReportsItsSingularity)
{
    // The paper's model, free: at 90 degrees the links line up and the massless hinge is free to
    // move; the model says so rather than returning nonsense.
    SimConfig cfg;
    const Prepared p = prepare(pivotPrimitive(), cfg);
    const PendulumTrace tr =
        simulatePendulum(p.before, p.replayed.steps[0].maneuver, p.replayed.steps[0].magnets, cfg, law(), {});
    ASSERT_TRUE(tr.error.has_value());
    EXPECT_NE(tr.error->format().find("singular"), std::string::npos);
    ASSERT_FALSE(tr.angle_rad.empty());
    for (double a : tr.angle_rad) EXPECT_TRUE(std::isfinite(a));
}

TEST(Preview, AirTableRefusesTurnsOutOfItsPlane)
{
    core::Script s = pivotPrimitive();
    s.cubes[1].cell = {0, 0, 1};
    s.steps[0].request.axis = core::Axis::Y;
    SimConfig cfg;
    cfg.environment = Environment::AirTable;
    const RunResult r = simulateScript(s, cfg, law());
    ASSERT_TRUE(r.error.has_value());
    EXPECT_NE(r.error->format().find("about Z only"), std::string::npos) << r.error->format();
    EXPECT_FALSE(r.illegal_step);
}

TEST(Preview, MisalignmentCostsTraversalsFirst)
{
    // Values, not only their order (issue 17): seed 1, 12 trials each on the air table, coils
    // misaligned by up to 0.6 mm. These are the measured counts; a change of the physics that moves
    // them must be re-measured and explained in docs/preview.md, not waved through.
    SimConfig cfg;
    MarginOptions mo;
    mo.trials = 12;
    mo.misalignment_m = 0.6e-3;
    mo.seed = 1;
    const std::vector<MarginRow> rows = margins(cfg, law(), mo);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].kind, core::ManeuverKind::Pivot);
    EXPECT_EQ(rows[0].trials, 12);
    EXPECT_EQ(rows[0].caught, 12);
    EXPECT_TRUE(rows[0].failures.empty());
    EXPECT_EQ(rows[1].kind, core::ManeuverKind::Traversal);
    EXPECT_EQ(rows[1].trials, 12);
    // (Constraint compliance 1e-9 -> 1e-7, against LCP failures, turned one marginal trial from
    // caught to hinge opened: docs/preview.md.)
    EXPECT_EQ(rows[1].caught, 0);
    const std::map<Outcome, int> expected{{Outcome::Overshot, 8}, {Outcome::HingeOpened, 4}};
    EXPECT_EQ(rows[1].failures, expected);
}

namespace {

// How far the mover's landing face is inside the destination (m, > 0 interpenetrates): the mover's
// centre must be one cube size from the destination's along the destination's landing normal.
double penetration(const TelemetrySample& s, double a)
{
    const CubePose *mover = nullptr, *dest = nullptr;
    for (const CubePose& p : s.poses) {
        if (p.cube_id == 3) mover = &p;
        if (p.cube_id == 2) dest = &p;
    }
    if (!mover || !dest) return 0;
    // Traversal primitive: cube 3 lands on top of cube 2 (+Y in cube 2's frame; turns about Z only).
    const double w = dest->quaternion.w, z = dest->quaternion.z;
    const double yaw = 2 * std::atan2(z, w);
    const double dx = mover->position_m.x - dest->position_m.x, dy = mover->position_m.y - dest->position_m.y;
    const double along = -std::sin(yaw) * dx + std::cos(yaw) * dy;
    return a - along;
}

} // namespace

TEST(Preview, TraversalLandsOnTheDestinationWithoutInterpenetration)
{
    // The mover's face meets the destination's: it stops at 90 degrees, not beyond, with both force
    // laws, caught or not; when caught it stays at 90 +- 0.2 degrees with the catching coils at the
    // contact gap.
    const long messages = odeMessageCount();
    for (Environment e : {Environment::AirTable, Environment::Microgravity}) {
        for (const ForceLaw* l : {&law(), &physicalLaw()}) {
            SimConfig cfg;
            cfg.environment = e;
            const RunResult r = simulateScript(traversalPrimitive(), cfg, *l);
            ASSERT_EQ(r.maneuvers.size(), 1u);
            const ManeuverResult& m = r.maneuvers[0];
            SCOPED_TRACE(std::string(environmentName(e)) + ", " + l->description.substr(0, 60) + ": " +
                         outcomeName(m.outcome));
            EXPECT_GT(m.arrival_s, 0);
            EXPECT_LE(m.max_angle_rad, m.target_angle_rad + 0.2 * 3.14159265358979 / 180);
            double worst = 0;
            for (const TelemetrySample& s : m.samples) worst = std::max(worst, penetration(s, cfg.cube_size_m));
            EXPECT_LT(worst, 0.05e-3) << "the mover went into the destination";
            if (m.ok()) {
                EXPECT_NEAR(m.samples.back().hinge_angle_rad, m.target_angle_rad, 0.2 * 3.14159265358979 / 180);
                // The last sample with the catching pair on (before the release).
                bool sawCatch = false;
                for (auto it = m.samples.rbegin(); it != m.samples.rend() && !sawCatch; ++it)
                    for (const PairForce& p : it->pairs)
                        if (p.role == core::MagnetRole::Catch) {
                            sawCatch = true;
                            EXPECT_NEAR(p.gap_m, cfg.contact_gap_m, 0.05e-3);
                            EXPECT_NEAR(it->hinge_angle_rad, m.target_angle_rad, 0.2 * 3.14159265358979 / 180);
                        }
                EXPECT_TRUE(sawCatch);
            }
        }
    }
    // The physical core's traversal is caught on the default schedule in both environments.
    for (Environment e : {Environment::AirTable, Environment::Microgravity}) {
        SimConfig cfg;
        cfg.environment = e;
        EXPECT_TRUE(simulateScript(traversalPrimitive(), cfg, physicalLaw()).maneuvers.at(0).ok())
            << environmentName(e);
    }
    EXPECT_EQ(odeMessageCount(), messages) << "ODE reported problems (LCP errors) at the default step";
}

TEST(Preview, OutcomesAndTimesConvergeWithTheStep)
{
    // Halving dt from the default must not change an outcome, and moves the swing and the caught
    // time by under 1 %.
    struct Case {
        core::Script script;
        Environment env;
        const ForceLaw* law;
    };
    const std::vector<Case> cases = {{pivotPrimitive(), Environment::Microgravity, &law()},
                                     {pivotPrimitive(), Environment::AirTable, &physicalLaw()},
                                     {traversalPrimitive(), Environment::AirTable, &physicalLaw()},
                                     {traversalPrimitive(), Environment::Microgravity, &physicalLaw()},
                                     {traversalPrimitive(), Environment::AirTable, &law()}};
    const long messages = odeMessageCount();
    for (const Case& c : cases) {
        SimConfig coarse;
        coarse.environment = c.env;
        coarse.record_poses = false;
        SimConfig fine = coarse;
        fine.dt_s = coarse.dt_s / 2;
        const ManeuverResult a = simulateScript(c.script, coarse, *c.law).maneuvers.at(0);
        const ManeuverResult b = simulateScript(c.script, fine, *c.law).maneuvers.at(0);
        SCOPED_TRACE(c.script.name + " " + environmentName(c.env));
        EXPECT_EQ(a.outcome, b.outcome);
        EXPECT_NEAR(a.arrival_s, b.arrival_s, 0.01 * b.arrival_s);
        if (a.ok() && b.ok()) {
            EXPECT_NEAR(a.caught_s, b.caught_s, 0.01 * b.caught_s);
        }
    }
    EXPECT_EQ(odeMessageCount(), messages);
}

namespace {

struct Conservation {
    double momentum = 0, angular_momentum = 0, energy_drift = 0; // relative to the motion's scale
    bool gained_energy_after_landing = false;
};

Conservation conservationOf(const ManeuverResult& m, const SimConfig& cfg)
{
    Conservation c;
    double p_scale = 0, e_scale = 0;
    for (const TelemetrySample& s : m.samples) {
        for (const CubePose& q : s.poses) p_scale = std::max(p_scale, cfg.cube_mass_kg * norm(q.velocity_m_s));
        e_scale = std::max(e_scale, s.kinetic_J);
    }
    if (!(p_scale > 1e-3)) return {1, 1, 1, true}; // it must have moved: a few cm/s at least
    const double e0 = m.samples.front().kinetic_J - m.samples.front().magnet_work_J;
    for (const TelemetrySample& s : m.samples) {
        c.momentum = std::max(c.momentum, norm(s.momentum_kg_m_s) / p_scale);
        c.angular_momentum =
            std::max(c.angular_momentum, norm(s.angular_momentum_kg_m2_s) / (p_scale * cfg.cube_size_m));
        const double drift = (s.kinetic_J - s.magnet_work_J - e0) / e_scale;
        if (s.t_s < m.start_s + m.arrival_s - 0.01)
            c.energy_drift = std::max(c.energy_drift, std::fabs(drift));
        else if (drift > 0.02)
            c.gained_energy_after_landing = true;
    }
    return c;
}

} // namespace

TEST(Preview, AsymmetricMicrogravityTraversalConservesMomentumAndEnergy)
{
    // Three free cubes, coils misaligned (no symmetry left): momentum and angular momentum stay
    // zero against the motion's own scale (m v_max, m v_max a), and kinetic energy minus the
    // magnets' work stays constant until the mover lands, up to ODE's first-order integration
    // error: measured 4.1e-3 of the peak kinetic energy at dt = 0.2 ms, 2.1e-3 at 0.1 ms (the
    // work itself is integrated to second order, so the drift must halve with dt).
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    cfg.misalignment_m = 0.5e-3;
    cfg.misalignment_seed = 11;
    const RunResult r = simulateScript(traversalPrimitive(), cfg, physicalLaw());
    ASSERT_EQ(r.maneuvers.size(), 1u);
    ASSERT_GT(r.maneuvers[0].arrival_s, 0);
    const Conservation c = conservationOf(r.maneuvers[0], cfg);
    EXPECT_LT(c.momentum, 1e-9);
    EXPECT_LT(c.angular_momentum, 2e-6);
    EXPECT_LT(c.energy_drift, 1e-2);
    EXPECT_FALSE(c.gained_energy_after_landing);
    SimConfig fine = cfg;
    fine.dt_s = cfg.dt_s / 2;
    const Conservation f =
        conservationOf(simulateScript(traversalPrimitive(), fine, physicalLaw()).maneuvers.at(0), fine);
    EXPECT_LT(f.energy_drift, 0.6 * c.energy_drift) << "the energy error does not shrink with the step";
    EXPECT_LT(f.angular_momentum, 0.5 * c.angular_momentum + 1e-12);

    // The CSV carries the same numbers: the header names every cube's state, a row holds them.
    const std::string csv = telemetryCsv(r);
    for (const char* col :
         {"px_kg_m_s", "Lz_kg_m2_s", "energy_balance_J", "cube3_qw", "cube3_wz_rad_s", "cube1_vx_m_s"})
        EXPECT_NE(csv.find(col), std::string::npos) << col;
    const std::size_t first = csv.find('\n') + 1, second = csv.find('\n', first);
    const std::string row = csv.substr(first, second - first);
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 18 + 3 * 13);
}

namespace {

ManeuverResult runOne(const core::Script& s, Environment env, const ForceLaw& l, double misalignment_m = 0,
                      std::uint64_t seed = 0)
{
    SimConfig cfg;
    cfg.environment = env;
    cfg.misalignment_m = misalignment_m;
    cfg.misalignment_seed = seed;
    cfg.record_poses = false;
    const RunResult r = simulateScript(s, cfg, l);
    EXPECT_FALSE(r.error.has_value()) << (r.error ? r.error->format() : "");
    return r.maneuvers.empty() ? ManeuverResult{} : r.maneuvers.front();
}

void expectOutcome(const ManeuverResult& m, Outcome o, const std::string& message)
{
    EXPECT_EQ(m.outcome, o) << outcomeName(m.outcome);
    if (o == Outcome::Caught) {
        EXPECT_FALSE(m.reason.has_value());
        return;
    }
    ASSERT_TRUE(m.reason.has_value());
    EXPECT_EQ(m.reason->format(), message);
}

} // namespace

// One fixed case per outcome, each with its exact message (issue 17: none of "hinge opened",
// "overshot" or "collision" was produced by any test before). Core's rules keep every swept cell
// empty, so the collision case builds its scene at the preview level.
TEST(PreviewOutcomes, Caught)
{
    expectOutcome(runOne(pivotPrimitive(), Environment::Microgravity, law()), Outcome::Caught, "");
}

TEST(PreviewOutcomes, DidNotReach)
{
    expectOutcome(runOne(pivotPrimitive(), Environment::Gravity, law()), Outcome::DidNotReach,
                  "cube 2 did not reach its destination: it turned at most 0 of 180 degrees");
}

TEST(PreviewOutcomes, Overshot)
{
    // The paper's forces: the traversal lands at 208 deg/s, rebounds and has rolled back out of
    // the catching pair's reach when the Catch phase begins.
    expectOutcome(runOne(traversalPrimitive(), Environment::AirTable, law()), Outcome::Overshot,
                  "cube 3 reached its destination but was not caught: it arrived at 208 deg/s and rebounded");
}

TEST(PreviewOutcomes, HingeOpened)
{
    // Coils misaligned by up to 0.5 mm (seed 11): the tilting moment opens the hinge in microgravity.
    expectOutcome(runOne(traversalPrimitive(), Environment::Microgravity, physicalLaw(), 0.5e-3, 11),
                  Outcome::HingeOpened, "the hinge between cubes 3 and 1 opened: the magnets could not hold it");
}

TEST(PreviewOutcomes, Collision)
{
    // The pivot primitive with a cube the script does not know of two cells above the mover, held
    // in place (core would refuse the configuration: it is not connected; the preview is handed it
    // directly). At 90 degrees the mover's top face meets that cube's bottom face, and it stops.
    SimConfig cfg;
    cfg.environment = Environment::AirTable;
    cfg.support = Support::Anchored;
    cfg.record_poses = false;
    Prepared p = prepare(pivotPrimitive(), cfg);
    ASSERT_EQ(p.replayed.steps.size(), 1u);
    const core::ResolvedManeuver& m = p.replayed.steps[0].maneuver;
    ASSERT_EQ(p.before.add(core::Cube{9, m.from + core::Vec3i{0, 2, 0}, {}, 0}), core::Lattice::AddError::None);
    const ManeuverInput in{&p.before, &m, &p.replayed.steps[0].magnets, 0, 0};
    const ManeuverResult r = simulateManeuver(in, cfg, law());
    expectOutcome(r, Outcome::Collision, "cube 2 collided with cube 9");
    EXPECT_NEAR(r.max_angle_rad, 3.14159265358979 / 2, 0.01);
    // The same pivot without the obstacle is caught.
    Prepared free = prepare(pivotPrimitive(), cfg);
    const ManeuverInput clear{&free.before, &free.replayed.steps[0].maneuver, &free.replayed.steps[0].magnets, 0, 0};
    EXPECT_EQ(simulateManeuver(clear, cfg, law()).outcome, Outcome::Caught);
}

TEST(Preview, FreeSixCubeTraversalsRaiseNoOdeMessages)
{
    // Six free cubes on the air table and in microgravity: a mover on a row of five, and on an L
    // with a ring of four. Resting free cubes used to meet as box contacts whose LCP rows depend on
    // each other ("LCP internal error, s <= 0", 7,500 times in the row). ODE's message handler
    // counts every message (ode_scene.cpp); a run must add none, at the default step and at half.
    auto script = [](std::vector<core::Vec3i> cells) {
        core::Script s = traversalPrimitive();
        s.cubes.clear();
        int id = 1;
        for (const core::Vec3i& c : cells) s.cubes.push_back(core::Cube{id++, c, {}, 0});
        s.steps.at(0).request.cube_id = id - 1;
        return s;
    };
    const core::Script row = script({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {0, 1, 0}});
    const core::Script ring = script({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, -1, 0}, {1, -1, 0}, {0, 1, 0}});
    for (const core::Script* s : {&row, &ring})
        for (Environment e : {Environment::AirTable, Environment::Microgravity})
            for (double dt : {2e-4, 1e-4}) {
                SimConfig cfg;
                cfg.environment = e;
                cfg.support = Support::Free;
                cfg.dt_s = dt;
                cfg.record_poses = false;
                const long before = odeMessageCount();
                const RunResult r = simulateScript(*s, cfg, law());
                ASSERT_FALSE(r.error.has_value()) << r.error->format();
                ASSERT_FALSE(r.maneuvers.empty());
                EXPECT_EQ(odeMessageCount(), before) << environmentName(e) << " dt " << dt;
                EXPECT_EQ(r.maneuvers[0].outcome, Outcome::Caught) << outcomeName(r.maneuvers[0].outcome);
            }
}

TEST(Preview, MicrogravityOpensAMisalignedTraversalsHingeAfterItLands)
{
    // The paper's observation (microgravity: "small oscillations orthogonal to the rotation axis
    // disengage the hinge early after the maneuver"), as a prediction: with the physical core and
    // coils misaligned by up to 0.6 mm (seed 1, one of the 6 of seeds 1-10 that open with the
    // graded rods) the traversal lands at 0.69 s, and the hinge opens during the Catch phase, at
    // 0.82 s (a pull or a tilting moment the edge cannot take); on the air table, whose plane takes
    // those moments, the same coils are caught.
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    cfg.misalignment_m = 0.6e-3;
    cfg.misalignment_seed = 1;
    cfg.record_poses = false;
    const ManeuverResult m = simulateScript(traversalPrimitive(), cfg, physicalLaw()).maneuvers.at(0);
    EXPECT_EQ(m.outcome, Outcome::HingeOpened) << outcomeName(m.outcome);
    EXPECT_GT(m.arrival_s, 0);
    EXPECT_GT(m.duration_s, m.arrival_s + 0.1); // after the faces met, not during the swing
    cfg.environment = Environment::AirTable;
    EXPECT_TRUE(simulateScript(traversalPrimitive(), cfg, physicalLaw()).maneuvers.at(0).ok());
}

TEST(Preview, PhysicalCoreMarginsOpenHingesInMicrogravityOnly)
{
    // docs/preview.md's margins with the physical core (graded rods), the CLI's seed, 30 trials,
    // misalignment up to 0.6 mm: every pivot and every air-table traversal is caught; in
    // microgravity 24 of 30 traversals lose their hinge (uniform rods: 30 of 30). Measured counts:
    // a change of the physics that moves them is to be re-measured and explained in the doc.
    MarginOptions mo;
    mo.trials = 30;
    mo.misalignment_m = 0.6e-3;
    mo.seed = 1;
    mo.environment = Environment::AirTable;
    const std::vector<MarginRow> air = margins(SimConfig{}, physicalLaw(), mo);
    mo.environment = Environment::Microgravity;
    const std::vector<MarginRow> space = margins(SimConfig{}, physicalLaw(), mo);
    ASSERT_EQ(air.size(), 2u);
    ASSERT_EQ(space.size(), 2u);
    EXPECT_EQ(air[0].caught, 30);
    EXPECT_EQ(air[1].caught, 30);
    EXPECT_EQ(space[0].caught, 30);
    EXPECT_EQ(space[1].kind, core::ManeuverKind::Traversal);
    EXPECT_EQ(space[1].caught, 6);
    const std::map<Outcome, int> expected{{Outcome::HingeOpened, 24}};
    EXPECT_EQ(space[1].failures, expected);
}

TEST(Preview, FittedMuReachesThePreview)
{
    // A calibrated mu(I) gives the preview a current-dependent law: with mu falling with current
    // (saturation), F / I^2 at 0.5 mm falls too, unlike the constant-mu law's; a constant fit
    // reproduces the paper's law.
    physics::MuModel constant;
    constant.coefficients = {874};
    const ForceLaw same = fittedForceLaw(constant);
    for (double i : {0.3, 0.75, 1.2})
        EXPECT_NEAR(same.force_N(0.5e-3, i), law().force_N(0.5e-3, i), 1e-3 * law().force_N(0.5e-3, i));
    physics::MuModel falling;
    falling.coefficients = {1400, -438}; // the synthetic file's model
    const ForceLaw fitted = fittedForceLaw(falling);
    const double low = fitted.force_N(0.5e-3, 0.4) / (0.4 * 0.4), high = fitted.force_N(0.5e-3, 1.2) / (1.2 * 1.2);
    EXPECT_NEAR(high / low, falling.at(1.2) / falling.at(0.4), 1e-3);
    EXPECT_NEAR(fitted.mu_effective, falling.at(1.2), 1e-9);
    // Its table ends at 1.2 A (above it, it would assume F ~ I^2); the paper's constant mu is that law.
    EXPECT_DOUBLE_EQ(fitted.max_current_A, kTabulatedMaxCurrent_A);
    EXPECT_DOUBLE_EQ(physicalLaw().max_current_A, kTabulatedMaxCurrent_A);
    EXPECT_TRUE(std::isinf(law().max_current_A));
    // The swing follows the law: at half current mu(0.6 A) = 1137 against the constant 874.
    SimConfig cfg;
    cfg.environment = Environment::Microgravity;
    cfg.current_scale = 0.5;
    const double swing_fitted = simulateScript(pivotPrimitive(), cfg, fitted).maneuvers.at(0).arrival_s;
    const double swing_constant = simulateScript(pivotPrimitive(), cfg, law()).maneuvers.at(0).arrival_s;
    EXPECT_LT(swing_fitted, swing_constant) << "mu(0.6 A) = 1137 > 874 must swing faster at half current";
}
