#include "evmc/preview/telemetry_csv.h"

#include <cstdio>

namespace evmc::preview {

std::string telemetryCsv(const RunResult& run)
{
    std::string out = "t_s,step,phase,hinge_angle_deg,hinge_rate_deg_s,kinetic_J,potential_J,magnet_work_J,launch_N,hinge_N,hold_N,catch_N\n";
    constexpr double kDeg = 180 / 3.14159265358979323846;
    char line[320];
    for (const ManeuverResult& m : run.maneuvers)
        for (const TelemetrySample& s : m.samples) {
            double role[4] = {0, 0, 0, 0};
            for (const PairForce& p : s.pairs) role[static_cast<int>(p.role)] += p.force_N;
            std::snprintf(line, sizeof line, "%.4f,%d,%s,%.4f,%.4f,%.6e,%.6e,%.6e,%.6f,%.6f,%.6f,%.6f\n", s.t_s, s.step + 1,
                          core::phaseName(s.phase), s.hinge_angle_rad * kDeg, s.hinge_rate_rad_s * kDeg, s.kinetic_J, s.potential_J,
                          s.magnet_work_J, role[0], role[1], role[2], role[3]);
            out += line;
        }
    return out;
}

bool ManeuverResult::operator==(const ManeuverResult& o) const
{
    const auto text = [](const std::optional<core::Message>& m) { return m ? m->format() : std::string(); };
    return step == o.step && cube_id == o.cube_id && kind == o.kind && outcome == o.outcome && text(reason) == text(o.reason) &&
           start_s == o.start_s && duration_s == o.duration_s && arrival_s == o.arrival_s && caught_s == o.caught_s &&
           target_angle_rad == o.target_angle_rad && max_angle_rad == o.max_angle_rad && impact_rate_rad_s == o.impact_rate_rad_s &&
           impact_speed_m_s == o.impact_speed_m_s && peak_rate_rad_s == o.peak_rate_rad_s &&
           samples == o.samples && start_poses == o.start_poses;
}

} // namespace evmc::preview
