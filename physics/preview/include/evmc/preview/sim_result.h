// What a physics preview run reports: outcome and reason, duration, and telemetry over time.
#pragma once

#include "evmc/core/magnet_assignment.h"
#include "evmc/core/message.h"
#include "evmc/physics/quaternion.h"
#include "evmc/physics/vec3.h"

#include <optional>
#include <vector>

namespace evmc::preview {

enum class Outcome : std::uint8_t { Caught, DidNotReach, Overshot, HingeOpened, Collision, NotSimulated };
const char* outcomeName(Outcome o); // "caught", "did not reach", ...

// A cube's pose in the world: centre (m) and rotation as a unit quaternion (w, x, y, z), with the
// centre's velocity and the angular velocity (world frame) where the simulation recorded them.
struct CubePose {
    int cube_id = 0;
    physics::Vec3 position_m;
    physics::Quaternion quaternion;
    physics::Vec3 velocity_m_s;
    physics::Vec3 angular_velocity_rad_s;
    bool operator==(const CubePose&) const = default;
};

// One energized pair at one instant.
struct PairForce {
    core::MagnetRole role = core::MagnetRole::Hinge;
    int cube_a = 0, magnet_a = 0, cube_b = 0, magnet_b = 0;
    double gap_m = 0;
    double force_N = 0; // along the line between the coils: > 0 repels, < 0 attracts
    bool operator==(const PairForce&) const = default;
};

struct TelemetrySample {
    double t_s = 0; // from the start of the run (the script's clock)
    int step = 0;   // 0-based maneuver index
    core::PhaseKind phase = core::PhaseKind::Launch;
    double hinge_angle_rad = 0; // mover relative to origin about the hinge, 0 at launch
    double hinge_rate_rad_s = 0;
    double kinetic_J = 0;   // all cubes
    double potential_J = 0; // gravity, relative to the start of the maneuver
    // Work done by the magnet forces since the start of the maneuver: each step's force times the
    // displacement of its coil at the mean of the coil's velocities before and after the step
    // (trapezoidal, second order).
    double magnet_work_J = 0;
    physics::Vec3 momentum_kg_m_s;          // free cubes, total
    physics::Vec3 angular_momentum_kg_m2_s; // free cubes, about the world origin
    std::vector<PairForce> pairs;
    std::vector<CubePose> poses; // the cubes that can move (SimConfig::record_poses)
    bool operator==(const TelemetrySample&) const = default;
};

struct ManeuverResult {
    int step = 0;
    int cube_id = 0;
    core::ManeuverKind kind = core::ManeuverKind::Pivot;
    Outcome outcome = Outcome::NotSimulated;
    std::optional<core::Message> reason; // for failures: what happened, with cube IDs
    double start_s = 0;                  // on the run's clock
    // Launch to the faces meeting in the final pose (the swing: what the paper's durations time);
    // for a failure, launch to the failure. caught_s: launch to the catch bond (-1: never).
    double duration_s = 0;
    double arrival_s = -1;
    double caught_s = -1;
    double target_angle_rad = 0;
    double max_angle_rad = 0;
    double impact_rate_rad_s = 0; // first arrival at the final pose
    double impact_speed_m_s = 0;  // the mover's centre relative to the hinge line, at arrival
    double peak_rate_rad_s = 0;   // largest |hinge rate| from launch to arrival (or the end)
    std::vector<TelemetrySample> samples;
    std::vector<CubePose> start_poses; // every cube at the start (the ones not in samples stay there)
    bool ok() const { return outcome == Outcome::Caught; }
    bool operator==(const ManeuverResult&) const; // every field; reasons by their text
};

struct RunResult {
    std::vector<ManeuverResult> maneuvers;
    std::vector<CubePose> initial_poses; // every cube at the start of the run
    std::optional<core::Message> error;  // an illegal step, or a step the environment cannot run
    bool illegal_step = false;           // error is core's refusal of a step
    int error_step = -1;                 // the script step (0-based) the error is about, -1 for none
    double duration_s = 0;
    double wall_s = 0; // time spent simulating
    bool ok() const;
};

} // namespace evmc::preview
