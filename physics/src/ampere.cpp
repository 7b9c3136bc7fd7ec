#include "evmc/physics/ampere.h"

#include <cmath>

namespace evmc::physics {

Vec3 ampereSumScalar(const Elements& t, const Elements& s)
{
    Vec3 f;
    for (std::size_t p = 0; p < t.size(); ++p) {
        for (std::size_t q = 0; q < s.size(); ++q) {
            const Vec3 r{t.x[p] - s.x[q], t.y[p] - s.y[q], t.z[p] - s.z[q]};
            const Vec3 lp{t.dx[p], t.dy[p], t.dz[p]}, lq{s.dx[q], s.dy[q], s.dz[q]};
            const double rn = norm(r);
            f += cross(lp, cross(lq, r)) / (rn * rn * rn);
        }
    }
    return f;
}

CoilPose turnedPose2(const PairGeometry& pair, const AmpereOptions& o)
{
    CoilPose pose2 = pair.pose2;
    if (o.helix_phase_rad != 0) {
        const Vec3 u = pose2.reference, v = cross(pose2.axis, pose2.reference);
        pose2.reference = u * std::cos(o.helix_phase_rad) + v * std::sin(o.helix_phase_rad);
    }
    return pose2;
}

AmpereResult ampereForce(const PairGeometry& pair, const AmpereOptions& o, const Discretization* coil1,
                         const Discretization* coil2_at_1)
{
    AmpereResult out;
    const CoilPose pose2 = turnedPose2(pair, o);
    Discretization own;
    if (!coil1) {
        own = discretize(pair.coil1, pair.pose1, o.elements_per_coil, o.shape);
        coil1 = &own;
    }
    const double scale = kMu0 / (4 * kPi) * pair.current1_A * pair.current2_A;
    const bool copy =
        pair.coil1 == pair.coil2 && pose2.axis == pair.pose1.axis && pose2.reference == pair.pose1.reference;
    if (copy && o.use_periodicity) {
        if (coil1->error) {
            out.error = coil1->error;
            return out;
        }
        out.force_on_2_N = ampereSumPeriodic(*coil1, *coil1, o.threads, pose2.center - pair.pose1.center) * scale;
        return out;
    }
    if (coil2_at_1 && o.use_periodicity && pair.coil1 == pair.coil2) {
        if (coil1->error || coil2_at_1->error) {
            out.error = coil1->error ? coil1->error : coil2_at_1->error;
            return out;
        }
        out.force_on_2_N = ampereSumPeriodic(*coil2_at_1, *coil1, o.threads, pose2.center - pair.pose1.center) * scale;
        return out;
    }
    Discretization b = discretize(pair.coil2, pose2, o.elements_per_coil, o.shape);
    if (coil1->error || b.error) {
        out.error = coil1->error ? coil1->error : b.error;
        return out;
    }
    const Vec3 sum =
        o.use_periodicity ? ampereSumPeriodic(b, *coil1, o.threads) : ampereSum(b.elements, coil1->elements, o.threads);
    out.force_on_2_N = sum * scale;
    return out;
}

} // namespace evmc::physics
