#include "evmc/preview/force_law.h"

#include "evmc/physics/force_table.h"

#include <cmath>
#include <map>
#include <mutex>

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
    std::string key;
};

const Tabulated& paperTable()
{
    static std::once_flag once;
    static Tabulated t;
    std::call_once(once, [] {
        const physics::CoilSpec coil; // the paper's coil is every field's default
        physics::ForceModelOptions opt;
        opt.method = physics::Method::Loops;
        opt.core = physics::CoreKind::Mu;
        opt.loops.rel_tol = 1e-9;
        const physics::ForceModel model(coil, physics::Arrangement::CubeEdge, opt);
        // Log-spaced gaps: the force changes fastest near contact.
        std::vector<double> gaps;
        for (double g = 0.2e-3; g < 0.1205; g *= 1.15) gaps.push_back(g);
        const std::vector<double> currents{0.3, 0.6, 0.9, 1.2};
        t.table = std::make_shared<physics::ForceTable>(physics::ForceTable::build(model, gaps, currents));
        const physics::CoilDerived d = physics::derive(coil);
        t.outer_radius_m = d.outer_radius_m;
        t.key = model.describe();
    });
    return t;
}

} // namespace

ForceLaw paperForceLaw(double mu_scale)
{
    const Tabulated& t = paperTable();
    ForceLaw law;
    auto table = t.table;
    law.force_N = [table, mu_scale](double gap_m, double current_A) { return mu_scale * table->force_N(gap_m, current_A); };
    law.coil_outer_radius_m = t.outer_radius_m;
    law.mu_effective = 874 * mu_scale;
    law.description = t.key;
    return law;
}

} // namespace evmc::preview
