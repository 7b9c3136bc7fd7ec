#include "evmc/preview/playback.h"

#include <algorithm>
#include <cmath>

namespace evmc::preview {

namespace {

CubePose blend(const CubePose& a, const CubePose& b, double f)
{
    CubePose p = a;
    p.position_m = a.position_m + (b.position_m - a.position_m) * f;
    const double s = dot(a.quaternion, b.quaternion) < 0 ? -1 : 1; // the shorter way round
    const physics::Quaternion &qa = a.quaternion, &qb = b.quaternion;
    physics::Quaternion q{qa.w * (1 - f) + s * qb.w * f, qa.x * (1 - f) + s * qb.x * f, qa.y * (1 - f) + s * qb.y * f,
                          qa.z * (1 - f) + s * qb.z * f};
    const double n = std::sqrt(dot(q, q));
    p.quaternion = {q.w / n, q.x / n, q.y / n, q.z / n};
    return p;
}

void overlay(std::vector<CubePose>& out, const std::vector<CubePose>& moved)
{
    for (const CubePose& m : moved)
        for (CubePose& o : out)
            if (o.cube_id == m.cube_id) o = m;
}

std::vector<CubePose> within(const ManeuverResult& m, double t)
{
    std::vector<CubePose> out = m.start_poses;
    if (m.samples.empty()) return out;
    auto it = std::upper_bound(m.samples.begin(), m.samples.end(), t,
                               [](double v, const TelemetrySample& s) { return v < s.t_s; });
    if (it == m.samples.begin()) {
        overlay(out, m.samples.front().poses);
        return out;
    }
    const TelemetrySample& a = *(it - 1);
    if (it == m.samples.end() || a.poses.size() != it->poses.size()) {
        overlay(out, a.poses);
        return out;
    }
    const TelemetrySample& b = *it;
    const double f = b.t_s > a.t_s ? (t - a.t_s) / (b.t_s - a.t_s) : 0;
    std::vector<CubePose> moved;
    for (std::size_t k = 0; k < a.poses.size(); ++k) moved.push_back(blend(a.poses[k], b.poses[k], f));
    overlay(out, moved);
    return out;
}

} // namespace

std::vector<CubePose> posesAt(const RunResult& run, double t)
{
    if (run.maneuvers.empty() || t < run.maneuvers.front().start_s) return run.initial_poses;
    const ManeuverResult* current = &run.maneuvers.front();
    for (const ManeuverResult& m : run.maneuvers)
        if (m.start_s <= t) current = &m;
    return within(*current, t);
}

const TelemetrySample* sampleAt(const RunResult& run, double t)
{
    const TelemetrySample* best = nullptr;
    for (const ManeuverResult& m : run.maneuvers) {
        if (m.samples.empty() || m.samples.front().t_s > t) break;
        auto it = std::upper_bound(m.samples.begin(), m.samples.end(), t,
                                   [](double v, const TelemetrySample& s) { return v < s.t_s; });
        best = &*(it - 1);
    }
    return best;
}

double runStart(const RunResult& run) { return run.maneuvers.empty() ? 0 : run.maneuvers.front().start_s; }

double runEnd(const RunResult& run)
{
    for (auto it = run.maneuvers.rbegin(); it != run.maneuvers.rend(); ++it)
        if (!it->samples.empty()) return it->samples.back().t_s;
    return runStart(run);
}

} // namespace evmc::preview
