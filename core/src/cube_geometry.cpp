#include "evmc/core/cube_geometry.h"

#include <stdexcept>

namespace evmc::core {

namespace {

std::array<EdgeGeometry, kMagnetsPerCube> buildEdges()
{
    std::array<EdgeGeometry, kMagnetsPerCube> edges{};
    const int signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int k = 0; k < 4; ++k) {
            Vec3i off;
            off[b] = signs[k][0];
            off[c] = signs[k][1];
            edges[a * 4 + k] = {axisFromIndex(a), off};
        }
    }
    return edges;
}

const std::array<EdgeGeometry, kMagnetsPerCube>& edges()
{
    static const auto list = buildEdges();
    return list;
}

} // namespace

const EdgeGeometry& edgeGeometry(int magnetId)
{
    if (magnetId < 1 || magnetId > kMagnetsPerCube) throw std::out_of_range("magnet id");
    return edges()[magnetId - 1];
}

int magnetAtOffset(const Vec3i& offset2)
{
    // An edge midpoint has exactly one zero coordinate and two of magnitude 1.
    int zeros = 0, axis = -1;
    for (int k = 0; k < 3; ++k) {
        if (offset2[k] == 0) {
            ++zeros;
            axis = k;
        } else if (offset2[k] != 1 && offset2[k] != -1)
            return 0;
    }
    if (zeros != 1) return 0;
    const int b = offset2[(axis + 1) % 3], c = offset2[(axis + 2) % 3];
    int k;
    if (b < 0 && c < 0)
        k = 0;
    else if (b > 0 && c < 0)
        k = 1;
    else if (b > 0 && c > 0)
        k = 2;
    else
        k = 3;
    return axis * 4 + k + 1;
}

WorldEdge worldEdge(const Vec3i& cell, const Orientation& o, int magnetId)
{
    const EdgeGeometry& e = edgeGeometry(magnetId);
    return {cell * 2 + o.apply(e.offset2), o.worldAxisOf(e.axis), o.worldSignOf(e.axis)};
}

int magnetAtWorldEdge(const Vec3i& cell, const Orientation& o, const Vec3i& centre2)
{
    return magnetAtOffset(o.applyInverse(centre2 - cell * 2));
}

int bodyPolarity(const Orientation& o, int magnetId, int worldPolarity)
{
    return worldPolarity * o.worldSignOf(edgeGeometry(magnetId).axis);
}

} // namespace evmc::core
