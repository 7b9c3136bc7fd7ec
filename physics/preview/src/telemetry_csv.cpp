#include "evmc/preview/telemetry_csv.h"

#include <cstdio>
#include <string>
#include <vector>

namespace evmc::preview {

std::string telemetryCsv(const RunResult& run)
{
    // Cube columns for every cube that appears in a sample, in the run's cube order.
    std::vector<int> ids;
    for (const CubePose& p : run.initial_poses) {
        bool seen = false;
        for (const ManeuverResult& m : run.maneuvers)
            for (const TelemetrySample& s : m.samples)
                for (const CubePose& q : s.poses) seen = seen || q.cube_id == p.cube_id;
        if (seen) ids.push_back(p.cube_id);
    }
    std::string out =
        "t_s,step,phase,hinge_angle_deg,hinge_rate_deg_s,kinetic_J,potential_J,magnet_work_J,energy_balance_J,"
        "px_kg_m_s,py_kg_m_s,pz_kg_m_s,Lx_kg_m2_s,Ly_kg_m2_s,Lz_kg_m2_s,launch_N,hinge_N,hold_N,catch_N";
    for (int id : ids)
        for (const char* c : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s",
                              "wy_rad_s", "wz_rad_s"})
            out += ",cube" + std::to_string(id) + "_" + c;
    out += "\n";
    constexpr double kDeg = 180 / 3.14159265358979323846;
    char line[512];
    for (const ManeuverResult& m : run.maneuvers)
        for (const TelemetrySample& s : m.samples) {
            double role[4] = {0, 0, 0, 0};
            for (const PairForce& p : s.pairs) role[static_cast<int>(p.role)] += p.force_N;
            // Kinetic + potential - magnet work: constant while only the magnets do work (impacts and
            // friction lower it).
            const double balance = s.kinetic_J + s.potential_J - s.magnet_work_J;
            std::snprintf(line, sizeof line,
                          "%.4f,%d,%s,%.4f,%.4f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.6f,%.6f,%.6f,%.6f",
                          s.t_s, s.step + 1, core::phaseName(s.phase), s.hinge_angle_rad * kDeg,
                          s.hinge_rate_rad_s * kDeg, s.kinetic_J, s.potential_J, s.magnet_work_J, balance,
                          s.momentum_kg_m_s.x, s.momentum_kg_m_s.y, s.momentum_kg_m_s.z, s.angular_momentum_kg_m2_s.x,
                          s.angular_momentum_kg_m2_s.y, s.angular_momentum_kg_m2_s.z, role[0], role[1], role[2],
                          role[3]);
            out += line;
            for (int id : ids) {
                const CubePose* p = nullptr;
                for (const CubePose& q : s.poses)
                    if (q.cube_id == id) p = &q;
                if (!p) {
                    out += ",,,,,,,,,,,,,";
                    continue;
                }
                std::snprintf(line, sizeof line, ",%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e",
                              p->position_m.x, p->position_m.y, p->position_m.z, p->quaternion.w, p->quaternion.x,
                              p->quaternion.y, p->quaternion.z, p->velocity_m_s.x, p->velocity_m_s.y, p->velocity_m_s.z,
                              p->angular_velocity_rad_s.x, p->angular_velocity_rad_s.y, p->angular_velocity_rad_s.z);
                out += line;
            }
            out += "\n";
        }
    return out;
}

bool ManeuverResult::operator==(const ManeuverResult& o) const
{
    const auto text = [](const std::optional<core::Message>& m) { return m ? m->format() : std::string(); };
    return step == o.step && cube_id == o.cube_id && kind == o.kind && outcome == o.outcome &&
           text(reason) == text(o.reason) && start_s == o.start_s && duration_s == o.duration_s &&
           arrival_s == o.arrival_s && caught_s == o.caught_s && target_angle_rad == o.target_angle_rad &&
           max_angle_rad == o.max_angle_rad && impact_rate_rad_s == o.impact_rate_rad_s &&
           impact_speed_m_s == o.impact_speed_m_s && peak_rate_rad_s == o.peak_rate_rad_s && samples == o.samples &&
           start_poses == o.start_poses;
}

} // namespace evmc::preview
