// Everything a physics preview run depends on besides the script: cubes, magnets, environment,
// integration. SI units. The defaults are the paper's parameters; nothing is fitted to the paper's
// results (docs/preview.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace evmc::preview {

// Microgravity: 3D, no gravity, nothing pinned. AirTable: cubes confined to the world XY plane
// (table normal +Z), frictionless support, optional linear air drag. Gravity: weight along -Y
// (the paper's shapes have y up) on a table under the lowest cubes.
enum class Environment : std::uint8_t { Microgravity, AirTable, Gravity };
const char* environmentName(Environment e); // "microgravity", "airtable", "gravity"
std::optional<Environment> environmentFromName(std::string_view s);

// Free: every cube a free body (the paper's 2- and 3-cube experiments). Anchored: the cubes that
// take no part in a maneuver (neither moving, origin nor destination) are held in place, as a
// larger structure would hold them (otherwise the origin's recoil pushes it out of a big shape).
// Auto: free up to 3 cubes, anchored above.
enum class Support : std::uint8_t { Auto, Free, Anchored };
const char* supportName(Support s);
std::optional<Support> supportFromName(std::string_view s);

struct SimConfig {
    Environment environment = Environment::Microgravity;
    Support support = Support::Auto;

    // Cubes: the paper's 60 mm, 103 g, uniform density (inertia about an edge 2/3 m a^2).
    double cube_size_m = 0.060;
    double cube_mass_kg = 0.103;

    // Magnets: coil axes inset from both faces of their edge so that touching cubes leave the
    // paper's smallest measured winding gap, 0.5 mm, between their coils.
    double contact_gap_m = 0.5e-3;
    double max_current_A = 1.2; // at duty 255
    double current_scale = 1.0; // Monte Carlo: weaker batteries / drivers

    // The launching pair's pulse for every maneuver, replacing the script's launch durations (travel
    // and catch keep the script's timing). Negative (the default): the script's own. (It was once
    // fitted so that launch + travel + catch matched the paper's schedule lengths, which made the
    // preview's durations the schedule rather than a prediction.)
    double launch_pulse_s = -1;

    // Contact between cube shells (3D-printed corners): restitution at the hinge stops and in
    // collisions, Coulomb friction on the table and between cubes.
    double restitution = 0.2;
    double friction = 0.5;
    double gravity_m_s2 = 9.81;
    double air_drag_N_s_m = 0; // air table: linear drag on each cube's speed (0: none)

    // Catch: the mover counts as caught when it is within catch_angle_rad of its final pose and
    // slower than catch_speed_rad_s for catch_dwell_s while the catching pair attracts.
    double catch_angle_rad = 0.5 * 3.14159265358979323846 / 180;
    double catch_speed_rad_s = 0.2;
    double catch_dwell_s = 0.02;
    // A hinge opens when holding it would need a pull the contact cannot give for this long.
    double hinge_open_dwell_s = 0.005;
    double hinge_open_tolerance_N = 2e-3;
    // How long to keep simulating after the schedule ends when the mover was not caught.
    double grace_s = 0.5;

    // Integration: dWorldStep (deterministic) with a fixed step.
    double dt_s = 2e-4;
    double sample_interval_s = 0.005; // telemetry
    bool record_poses = true;

    // Monte Carlo: per-magnet offsets of the coil from its nominal place, metres (see margins.h).
    std::uint64_t misalignment_seed = 0;
    double misalignment_m = 0;
};

} // namespace evmc::preview
