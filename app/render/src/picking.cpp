#include "evmc/render/picking.h"

#include <limits>

namespace evmc::app {

std::optional<Pick> pickCube(const core::Lattice& lattice, const Ray& ray)
{
    std::optional<Pick> best;
    for (const core::Cube& c : lattice.cubes()) {
        float tNear = -std::numeric_limits<float>::infinity(), tFar = std::numeric_limits<float>::infinity();
        int nearAxis = -1;
        float nearSign = 0;
        bool miss = false;
        for (int a = 0; a < 3 && !miss; ++a) {
            const float o = ray.origin[a], d = ray.direction[a];
            const float lo = float(c.cell[a]) - 0.5f, hi = float(c.cell[a]) + 0.5f;
            if (std::abs(d) < 1e-9f) {
                if (o < lo || o > hi) miss = true;
                continue;
            }
            float t1 = (lo - o) / d, t2 = (hi - o) / d;
            float s = -1; // entering through the low face
            if (t1 > t2) {
                std::swap(t1, t2);
                s = 1;
            }
            if (t1 > tNear) {
                tNear = t1;
                nearAxis = a;
                nearSign = s;
            }
            tFar = std::min(tFar, t2);
            if (tNear > tFar || tFar < 0) miss = true;
        }
        if (miss || nearAxis < 0 || tNear < 0) continue;
        if (best && best->distance <= tNear) continue;
        Pick p;
        p.id = c.id;
        p.cell = c.cell;
        p.normal[nearAxis] = int(nearSign);
        p.distance = tNear;
        best = p;
    }
    return best;
}

} // namespace evmc::app
