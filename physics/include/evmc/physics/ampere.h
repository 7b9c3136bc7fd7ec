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

// The same sum for discretized coils whose runs repeat with a common period and equal or opposite
// shifts (two identical helices, any poses that are translations of each other, loop stacks): each
// distinct pair term is computed once and weighted by how often it occurs, P (Nt + Ns) terms per
// pair of runs instead of Nt Ns. Falls back on ampereSum when the runs do not repeat alike or the
// shortcut would not be cheaper. Side by side (a half-turn about the line through both coils'
// centres takes each coil onto itself), about half of those. Equal to ampereSum to rounding (the
// tests hold it to 1e-12).
// target_shift_m moves every target element (a copy of one coil's elements, shifted, is the other
// coil without discretizing it again).
Vec3 ampereSumPeriodic(const Discretization& target, const Discretization& source, int threads = 0,
                       const Vec3& target_shift_m = {});

// The same sum for two single-layer helices on one axis whose elements follow one screw motion (the
// coaxial preset's identical coils, any helix phase): Nt + Ns - 1 terms, each pair class summed as
// turned copies (src/ampere_screw.cpp); nullopt when the coils are not such a pair.
// ampereSumPeriodic tries it first.
std::optional<Vec3> ampereSumScrew(const Discretization& target, const Discretization& source,
                                   const Vec3& target_shift_m = {});

// Where the CPU has AVX-512, the periodic sum's class loop takes 1 / |r|^3 from the hardware's
// reciprocal square root estimate refined to a few units in the last place (src/ampere_periodic.cpp);
// false makes it use the portable loop (IEEE sqrt and division) everywhere, so the tests check both.
// Returns the previous setting.
bool ampereAllowAvx512(bool allowed);

struct PeriodicPlan {
    bool usable = false; // the shortcut applies and is cheaper than the direct sum
    double terms = 0;    // pair terms it evaluates
    // Set when a half-turn about this axis (through both coils' centres) takes every run of either
    // coil onto itself reversed, as for the side-by-side preset: pairs of runs of equal length and
    // shift then need about half the terms (src/ampere_periodic.cpp).
    std::optional<Vec3> half_turn_axis;
};
PeriodicPlan planPeriodic(const Discretization& target, const Discretization& source, const Vec3& target_shift_m = {});

struct AmpereOptions {
    long elements_per_coil = 8000; // the paper's D
    FilamentShape shape = FilamentShape::Helix;
    int threads = 0;
    bool use_periodicity = true; // ampereSumPeriodic; false: every pair directly (ampereSum)
    // Rotates where coil 2's helix starts about its axis (radians): the sum at few elements per turn
    // depends on it (docs/forces.md), the physics does not.
    double helix_phase_rad = 0;
};

struct AmpereResult {
    Vec3 force_on_2_N; // air core (mu0); the core model scales it
    std::optional<core::Message> error;
};

// Where coil 2's helix starts once options.helix_phase_rad has turned it: pair.pose2 turned about
// its axis.
CoilPose turnedPose2(const PairGeometry& pair, const AmpereOptions& options);

// Force on coil 2 from coil 1 with the pair's currents, air core. The pair must be valid.
// `coil1` (optional): coil 1 already discretized at pose1 with these options; when coil 2 is the
// same coil moved without turning, it serves for both (a sweep discretizes once).
// `coil2_at_1` (optional): coil 2 (the same coil spec) discretized with these options at
// turnedPose2's axis and reference but centred at pose1's centre; it is then moved, not discretized
// again, so a sweep at a helix phase other than 0 discretizes once too. The caller keeps it matching
// the pair's orientation (ForceModel does: its presets change only the centre with the gap).
AmpereResult ampereForce(const PairGeometry& pair, const AmpereOptions& options, const Discretization* coil1 = nullptr,
                         const Discretization* coil2_at_1 = nullptr);

} // namespace evmc::physics
