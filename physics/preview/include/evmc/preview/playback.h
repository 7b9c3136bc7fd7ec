// Reading a run back at any instant (the preview dock's play, pause and scrub).
#pragma once

#include "evmc/preview/sim_result.h"

#include <vector>

namespace evmc::preview {

// Every cube's pose at t_s on the run's clock: the recorded cubes from the samples around t
// (positions interpolated linearly, rotations by normalized linear interpolation of the
// quaternions), the others where their maneuver started them. Before the first maneuver: the
// run's initial poses; between maneuvers and after the last: where the previous one left them.
std::vector<CubePose> posesAt(const RunResult& run, double t_s);

// The sample of the run nearest before or at t_s (nullptr when there is none).
const TelemetrySample* sampleAt(const RunResult& run, double t_s);

// The run's time span on its clock: the first maneuver's start and the last sample.
double runStart(const RunResult& run);
double runEnd(const RunResult& run);

} // namespace evmc::preview
