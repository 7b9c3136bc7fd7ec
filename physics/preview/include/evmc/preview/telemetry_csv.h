// Telemetry as CSV: one row per sample, forces summed per magnet role.
#pragma once

#include "evmc/preview/sim_result.h"

#include <string>

namespace evmc::preview {

// Header: t_s,step,phase,hinge_angle_deg,hinge_rate_deg_s,kinetic_J,potential_J,magnet_work_J,
// launch_N,hinge_N,hold_N,catch_N (> 0 repels, < 0 attracts).
std::string telemetryCsv(const RunResult& run);

} // namespace evmc::preview
