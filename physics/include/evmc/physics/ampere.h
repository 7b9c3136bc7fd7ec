// Method 1: the paper's discretized Ampere force law (its equation 2), exactly:
//   F = mu / (4 pi) * sum_p sum_q I_p dl_p x (I_q dl_q x r_pq) / |r_pq|^2,
// with r_pq the unit vector from element q (source coil) to element p (target coil), so F is the
// force on the target. (The paper's text says "from wire 1 to wire 2"; read literally that is the
// reaction, the same magnitude with the opposite sign for closed coils.) Every pair is summed:
// no symmetry, no far-field shortcut, any pose, any D.
#pragma once

#include "evmc/physics/filament.h"
#include "evmc/physics/pair_geometry.h"

namespace evmc::physics {

// sum_p sum_q dl_p x (dl_q x r) / |r|^3 (r = r_p - r_q) over target elements p and source
// elements q, in m^0 (metres cancel): multiply by mu I_t I_s / (4 pi) for newtons.
// Vectorized (SIMD lanes of doubles, runtime-dispatched to AVX-512 / AVX2 where the CPU has them)
// and split over `threads` std::threads (0: all hardware threads).
Vec3 ampereSum(const Elements& target, const Elements& source, int threads = 0);

// The same sum as a plain scalar double loop: the benchmarks' and the tests' baseline.
Vec3 ampereSumScalar(const Elements& target, const Elements& source);

struct AmpereOptions {
    long elements_per_coil = 8000; // the paper's D
    FilamentShape shape = FilamentShape::Helix;
    int threads = 0;
};

struct AmpereResult {
    Vec3 force_on_2_N;   // air core (mu0); the core model scales it
    std::optional<core::Message> error;
};

// Force on coil 2 from coil 1 with the pair's currents, air core. The pair must be valid.
AmpereResult ampereForce(const PairGeometry& pair, const AmpereOptions& options);

} // namespace evmc::physics
