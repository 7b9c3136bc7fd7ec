// The ranges of the physical inputs evmc accepts from files and the command line (docs/forces.md,
// "Input ranges"). They are checked up front, before any computation, so that an absurd value gets
// a message naming it instead of a run of minutes or a NaN in an output file.
#pragma once

namespace evmc::physics {

// Gaps between the coils' faces: beyond one cube edge (60 mm) the two coils are no longer magnets
// of neighbouring cubes, and the loop method's quadrature slows down without bound as the gap grows.
constexpr double kMaxGap_m = 0.060;
// Coil currents: far above the paper's 1.2 A (a coil of the paper's wire would burn), low enough
// that I^2 times any force stays far from overflow.
constexpr double kMaxCurrent_A = 10.0;
// Measured forces: the paper's coils make well under 1 N; anything above this is a typo.
constexpr double kMaxMeasuredForce_N = 100.0;
// Trial numbers of a measurement file.
constexpr int kMaxTrial = 1'000'000;

} // namespace evmc::physics
