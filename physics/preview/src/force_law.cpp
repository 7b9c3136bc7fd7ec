#include "evmc/preview/force_law.h"

#include "evmc/physics/core_model.h"
#include "evmc/physics/force_table.h"

#include <cmath>
#include <map>

namespace evmc::preview {

ForceLaw customForceLaw(std::function<double(double, double)> f, double r, std::string description)
{
    ForceLaw law;
    law.force_N = std::move(f);
    law.coil_outer_radius_m = r;
    law.description = std::move(description);
    return law;
}

namespace {

struct Tabulated {
    std::shared_ptr<const physics::ForceTable> table;
    double outer_radius_m = 0;
    double max_current_A = 0; // the grid's largest current
    std::string key;
};

Tabulated tabulate(physics::CoreKind core, const physics::MuModel* mu = nullptr)
{
    Tabulated t;
    const physics::CoilSpec coil; // the paper's coil is every field's default
    physics::ForceModelOptions opt;
    opt.method = physics::Method::Loops;
    opt.core = core;
    if (mu) {
        opt.mu = *mu;
        opt.mu_given = true;
    }
    opt.loops.rel_tol = 1e-9;
    const physics::ForceModel model(coil, physics::Arrangement::CubeEdge, opt);
    // Log-spaced gaps: the force changes fastest near contact. Currents on a 0.05 A grid: the
    // physical core's graded rods bend the force down between 0.2 and 0.4 A (their middles
    // saturate): measured at 0.12-1.18 A, 0.5 and 2 mm, a 0.1 A grid interpolated up to 2.7 % off
    // (at 0.34 A), this one up to 1.1 %.
    std::vector<double> gaps;
    for (double g = 0.2e-3; g < 0.1205; g *= 1.15) gaps.push_back(g);
    std::vector<double> currents;
    if (core == physics::CoreKind::Mu && !mu)
        currents = {0.3, 0.6, 0.9, kTabulatedMaxCurrent_A};
    else
        for (int k = 1; k <= int(std::lround(kTabulatedMaxCurrent_A / 0.05)); ++k) currents.push_back(0.05 * k);
    t.table = std::make_shared<physics::ForceTable>(physics::ForceTable::build(model, gaps, currents));
    t.outer_radius_m =
        physics::derive(core == physics::CoreKind::Physical ? physics::realWinding(coil) : coil).outer_radius_m;
    t.max_current_A = currents.back();
    t.key = model.describe();
    return t;
}

const Tabulated& paperTable()
{
    static const Tabulated t = tabulate(physics::CoreKind::Mu);
    return t;
}

const Tabulated& physicalTable()
{
    static const Tabulated t = tabulate(physics::CoreKind::Physical);
    return t;
}

ForceLaw lawOf(const Tabulated& t, double mu_scale, double mu_report)
{
    ForceLaw law;
    auto table = t.table;
    law.force_N = [table, mu_scale](double gap_m, double current_A) {
        return mu_scale * table->force_N(gap_m, current_A);
    };
    law.coil_outer_radius_m = t.outer_radius_m;
    law.mu_effective = mu_report;
    law.description = t.key;
    return law;
}

} // namespace

ForceLaw paperForceLaw(double mu_scale) { return lawOf(paperTable(), mu_scale, 874 * mu_scale); }

ForceLaw fittedForceLaw(const physics::MuModel& mu)
{
    // Not cached: each fit is its own table (about 0.1 s).
    const Tabulated t = tabulate(physics::CoreKind::Mu, &mu);
    ForceLaw law = lawOf(t, 1.0, mu.at(physics::CoilSpec{}.current_A));
    law.max_current_A = t.max_current_A;
    return law;
}

ForceLaw physicalForceLaw()
{
    // Reported as the multiplier of the real winding's air-core force at 0.5 mm and 1.2 A.
    const physics::CoilSpec coil;
    physics::ForceModelOptions opt;
    opt.core = physics::CoreKind::Physical;
    opt.loops.rel_tol = 1e-9;
    static const double scale =
        physics::ForceModel(coil, physics::Arrangement::CubeEdge, opt).coreScale(coil.current_A);
    ForceLaw law = lawOf(physicalTable(), 1.0, scale);
    law.max_current_A = physicalTable().max_current_A;
    return law;
}

} // namespace evmc::preview
