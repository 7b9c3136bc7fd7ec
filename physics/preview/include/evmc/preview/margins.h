// Monte Carlo margins: the paper's primitives with random magnet misalignment (every coil moved
// from its place by up to `misalignment_m`, direction uniform, length uniform; the paper saw
// protrusions up to 0.6 mm) and optionally less current, counted per maneuver type.
#pragma once

#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace evmc::preview {

struct MarginOptions {
    int trials = 50; // per maneuver type
    double misalignment_m = 0.6e-3;
    double current_scale = 1.0;
    std::uint64_t seed = 1;
    Environment environment = Environment::AirTable;
};

struct MarginRow {
    core::ManeuverKind kind = core::ManeuverKind::Pivot;
    int trials = 0, caught = 0;
    std::map<Outcome, int> failures;
    double rate() const { return trials ? double(caught) / trials : 0; }
};

// Rows: pivot, traversal. Deterministic for a seed.
std::vector<MarginRow> margins(const SimConfig& config, const ForceLaw& law, const MarginOptions& options);

} // namespace evmc::preview
