// The electromagnet assignments of a maneuver: the paper's Launch, Travel and Catch phases.
//
// Polarities are chosen in the world frame (along the positive world axis of the edge) and then
// converted into each cube's body frame through its orientation, so the same command means the
// same thing on every cube whatever it went through. Side-by-side parallel coils attract when their
// moments are antiparallel and repel when parallel, so an attracting pair gets opposite world
// polarities and a repelling pair equal ones. The moving cube's magnets are always world +1; the
// partner's follow from the pair's role.
//
// Launch: the launching pair (repelling) on the edge of the shared face opposite the hinge, and
//         the hinge pair (attracting). For a traversal also two holding pairs (attracting) between
//         origin and destination on the edges of their shared face that run orthogonal to the
//         launching magnets.
// Travel: the launching pair off; hinge and holding pairs kept.
// Catch:  the catching pair (attracting) on the new shared face, on its edge opposite the hinge.
//         When the phase ends, every magnet of the maneuver goes off (`release`).
#pragma once

#include "evmc/core/maneuver.h"

#include <array>
#include <vector>

namespace evmc::core {

enum class PhaseKind : std::uint8_t { Launch, Travel, Catch };
// "Launch", "Travel", "Catch": English, as the scripts and outputs spell them; marked for
// translation (evmc::app::translatedName shows them in the user's language).
const char* phaseName(PhaseKind p);

enum class MagnetRole : std::uint8_t { Launch, Hinge, Hold, Catch };
// "launch", "hinge", "hold", "catch": as the outputs spell them; marked for translation, like
// phaseName.
const char* roleName(MagnetRole r);

struct MagnetAssignment {
    int cube_id = 0;
    int magnet_id = 0; // 1..12, body frame
    int polarity = 0;  // body frame: -1, 0 (off), +1
    int duty = 255;    // PWM 0..255
    MagnetRole role = MagnetRole::Hinge;
    int pair = 0;           // magnets with the same pair number act on each other
    int world_polarity = 0; // along the positive world axis of the edge
    bool operator==(const MagnetAssignment&) const = default;
};

struct Phase {
    PhaseKind kind = PhaseKind::Launch;
    double duration_s = 0;
    // Switched at the start of the phase (polarity 0 switches a magnet off).
    std::vector<MagnetAssignment> assignments;
};

// Phase durations; the defaults follow the paper's measured totals (pivot 1.53 s, traversal
// 1.03 s on the air table): a short launching pulse, the swing, and a catch long enough to settle.
struct ManeuverTiming {
    double pivot_launch_s = 0.20, pivot_travel_s = 1.00, pivot_catch_s = 0.30;
    double traversal_launch_s = 0.15, traversal_travel_s = 0.60, traversal_catch_s = 0.25;
    int duty = 255;
    bool operator==(const ManeuverTiming&) const = default;
};

struct MagnetPlan {
    std::array<Phase, 3> phases;
    std::vector<MagnetAssignment> release; // at the end of Catch: every magnet used goes off
    double duration_s() const { return phases[0].duration_s + phases[1].duration_s + phases[2].duration_s; }
};

// `lattice` is the configuration before the maneuver.
MagnetPlan assignMagnets(const Lattice& lattice, const ResolvedManeuver& m, const ManeuverTiming& timing = {});

} // namespace evmc::core
