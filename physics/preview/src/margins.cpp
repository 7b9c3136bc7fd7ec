#include "evmc/preview/margins.h"

#include "evmc/preview/fidelity.h"
#include "evmc/preview/script_sim.h"

namespace evmc::preview {

std::vector<MarginRow> margins(const SimConfig& config, const ForceLaw& law, const MarginOptions& opt)
{
    std::vector<MarginRow> rows;
    for (core::ManeuverKind kind : {core::ManeuverKind::Pivot, core::ManeuverKind::Traversal}) {
        const core::Script s = kind == core::ManeuverKind::Pivot ? pivotPrimitive() : traversalPrimitive();
        MarginRow row;
        row.kind = kind;
        for (int k = 0; k < opt.trials; ++k) {
            SimConfig cfg = config;
            cfg.environment = opt.environment;
            cfg.misalignment_m = opt.misalignment_m;
            cfg.current_scale = opt.current_scale;
            cfg.record_poses = false;
            // One seed per trial, the same for both maneuver types: trial k misaligns the same way.
            cfg.misalignment_seed = opt.seed * 1000003ull + static_cast<std::uint64_t>(k);
            const RunResult r = simulateScript(s, cfg, law);
            ++row.trials;
            if (r.ok())
                ++row.caught;
            else if (!r.maneuvers.empty())
                ++row.failures[r.maneuvers.front().outcome];
            else
                ++row.failures[Outcome::NotSimulated];
        }
        rows.push_back(row);
    }
    return rows;
}

} // namespace evmc::preview
