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

AmpereResult ampereForce(const PairGeometry& pair, const AmpereOptions& o)
{
    AmpereResult out;
    Discretization a = discretize(pair.coil1, pair.pose1, o.elements_per_coil, o.shape);
    Discretization b = discretize(pair.coil2, pair.pose2, o.elements_per_coil, o.shape);
    if (a.error || b.error) {
        out.error = a.error ? a.error : b.error;
        return out;
    }
    const Vec3 sum = ampereSum(b.elements, a.elements, o.threads);
    out.force_on_2_N = sum * (kMu0 / (4 * kPi) * pair.current1_A * pair.current2_A);
    return out;
}

} // namespace evmc::physics
