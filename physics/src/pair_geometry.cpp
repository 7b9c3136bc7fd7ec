#include "evmc/physics/pair_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace evmc::physics {

namespace {

std::string mm(double m)
{
    std::ostringstream s;
    s << m * 1e3;
    return s.str();
}

// Closest distance between segments p0 + s u (s in [-a, a]) and q0 + t v (t in [-b, b]); u, v unit.
double segmentDistance(Vec3 p0, Vec3 u, double a, Vec3 q0, Vec3 v, double b)
{
    // Coarse-to-fine search is plenty here: this only guards against overlapping input.
    double best = 1e300;
    const int n = 64;
    for (int i = 0; i <= n; ++i) {
        const Vec3 p = p0 + u * (-a + 2 * a * i / n);
        // Closest t on the second segment for this p.
        const double t = std::clamp(dot(p - q0, v), -b, b);
        best = std::min(best, norm(p - (q0 + v * t)));
    }
    return best;
}

} // namespace

const char* arrangementName(Arrangement a)
{
    switch (a) {
    case Arrangement::CubeEdge: return "edge";
    case Arrangement::Coaxial: return "coaxial";
    case Arrangement::Custom: break;
    }
    return "custom";
}

std::optional<Arrangement> arrangementFromName(const std::string& n)
{
    if (n == "edge") return Arrangement::CubeEdge;
    if (n == "coaxial") return Arrangement::Coaxial;
    return std::nullopt;
}

Vec3 PairGeometry::separationDirection() const
{
    const Vec3 d = pose2.center - pose1.center;
    const double n = norm(d);
    return n > 0 ? d / n : Vec3{1, 0, 0};
}

PairGeometry cubeEdgePair(const CoilSpec& coil, double gap_m, double current_A)
{
    PairGeometry p;
    p.coil1 = p.coil2 = coil;
    p.current1_A = p.current2_A = current_A;
    p.arrangement = Arrangement::CubeEdge;
    p.gap_m = gap_m;
    const double r_out = coil.core_radius_m + coil.layers * derive(coil).wire_outer_diameter_m;
    p.pose2.center = {2 * r_out + gap_m, 0, 0};
    return p;
}

PairGeometry coaxialPair(const CoilSpec& coil, double gap_m, double current_A)
{
    PairGeometry p;
    p.coil1 = p.coil2 = coil;
    p.current1_A = p.current2_A = current_A;
    p.arrangement = Arrangement::Coaxial;
    p.gap_m = gap_m;
    p.pose2.center = {0, 0, derive(coil).winding_length_m + gap_m};
    return p;
}

PairGeometry makePair(Arrangement a, const CoilSpec& coil, double gap_m, double current_A)
{
    return a == Arrangement::Coaxial ? coaxialPair(coil, gap_m, current_A) : cubeEdgePair(coil, gap_m, current_A);
}

std::vector<core::Message> validate(const PairGeometry& p)
{
    std::vector<core::Message> out;
    for (const auto& m : validate(p.coil1)) out.push_back({EVMC_MSG("coil 1: %1"), {m.format()}});
    for (const auto& m : validate(p.coil2)) out.push_back({EVMC_MSG("coil 2: %1"), {m.format()}});
    if (!out.empty()) return out;
    if (p.arrangement != Arrangement::Custom && !(p.gap_m > 0))
        out.push_back({EVMC_MSG("the gap between the coils must be positive (got %1 mm)"), {mm(p.gap_m)}});
    const std::size_t gap_errors = out.size();
    for (const CoilPose* pose : {&p.pose1, &p.pose2}) {
        if (std::fabs(norm(pose->axis) - 1) > 1e-9 || std::fabs(norm(pose->reference) - 1) > 1e-9 ||
            std::fabs(dot(pose->axis, pose->reference)) > 1e-9)
            out.push_back({EVMC_MSG("coil %1's axis and reference must be perpendicular unit vectors"),
                           {pose == &p.pose1 ? "1" : "2"}});
    }
    if (out.size() > gap_errors) return out;
    const CoilDerived d1 = derive(p.coil1), d2 = derive(p.coil2);
    const double h1 = 0.5 * d1.winding_length_m, h2 = 0.5 * d2.winding_length_m;
    const Vec3 c = p.pose2.center - p.pose1.center;
    const double along = dot(c, p.pose1.axis);
    bool overlap = false;
    double clearance = 0;
    if (std::fabs(std::fabs(dot(p.pose1.axis, p.pose2.axis)) - 1) < 1e-12) {
        const double lateral = norm(c - p.pose1.axis * along);
        const double radial_clear = lateral - (d1.outer_radius_m + d2.outer_radius_m);
        const double axial_clear = std::fabs(along) - (h1 + h2);
        overlap = radial_clear <= 0 && axial_clear <= 0;
        clearance = std::max(radial_clear, axial_clear);
    } else {
        const double dist = segmentDistance(p.pose1.center, p.pose1.axis, h1, p.pose2.center, p.pose2.axis, h2);
        clearance = dist - (d1.outer_radius_m + d2.outer_radius_m);
        overlap = clearance <= 0;
    }
    if (overlap && clearance < 0)
        out.push_back({EVMC_MSG("the coils overlap: their windings interpenetrate by %1 mm"), {mm(-clearance)}});
    return out;
}

} // namespace evmc::physics
