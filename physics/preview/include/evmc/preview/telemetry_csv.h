// Telemetry as CSV: one row per sample, forces summed per magnet role.
#pragma once

#include "evmc/preview/sim_result.h"

#include <string>

namespace evmc::preview {

// Header: t_s,step,phase,hinge_angle_deg,hinge_rate_deg_s,kinetic_J,potential_J,magnet_work_J,
// energy_balance_J (kinetic + potential - magnet work), px..pz_kg_m_s, Lx..Lz_kg_m2_s (free cubes,
// about the world origin), launch_N,hinge_N,hold_N,catch_N (> 0 repels, < 0 attracts), then per
// recorded cube cubeN_x_m..z_m, qw..qz, vx..vz_m_s, wx..wz_rad_s (world frame; empty where a
// maneuver did not record that cube). Poses need SimConfig::record_poses.
std::string telemetryCsv(const RunResult& run);

} // namespace evmc::preview
