// The paper's measured cases, simulated with the paper's parameters (docs/preview.md, "Fidelity"):
// air-table pivot 1.53 s, air-table traversal 1.03 s, microgravity pivot 1.13 s. Each case is the
// paper's primitive (two cubes for the pivot, three for the traversal) in its environment, with
// the default SimConfig; nothing is tuned per case.
#pragma once

#include "evmc/core/script.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

#include <string>
#include <vector>

namespace evmc::preview {

// The paper's primitives: cube 2 pivots onto cube 1; cube 3 traverses from cube 1 onto cube 2.
core::Script pivotPrimitive();
core::Script traversalPrimitive();

struct PaperCase {
    std::string name;         // "air-table pivot"
    Environment environment = Environment::AirTable;
    core::ManeuverKind kind = core::ManeuverKind::Pivot;
    double paper_s = 0;       // the paper's measured duration
};
std::vector<PaperCase> paperCases();

struct PaperRow {
    PaperCase paper;
    ManeuverResult result;
    double error = 0;          // (simulated - paper) / paper, of the launch-to-catch duration
    bool within(double band = 0.2) const { return result.ok() && std::abs(error) <= band; }
};

// `config.environment` is replaced by each case's.
std::vector<PaperRow> paperTable(const SimConfig& config, const ForceLaw& law);

} // namespace evmc::preview
