#include "evmc/core/vec3.h"

namespace evmc::core {

const std::array<Vec3i, 6> kFaceDirections = {Vec3i{1, 0, 0},  Vec3i{-1, 0, 0}, Vec3i{0, 1, 0},
                                              Vec3i{0, -1, 0}, Vec3i{0, 0, 1},  Vec3i{0, 0, -1}};

char axisName(Axis a) { return "XYZ"[axisIndex(a)]; }

std::string toString(const Vec3i& v)
{
    std::string s("(");
    s.append(std::to_string(v.x))
        .append(", ")
        .append(std::to_string(v.y))
        .append(", ")
        .append(std::to_string(v.z))
        .append(")");
    return s;
}

} // namespace evmc::core
