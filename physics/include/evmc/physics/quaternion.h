// A rotation as a unit quaternion (w, x, y, z), the orientation companion of Vec3 in results that
// report poses (the preview's cube poses).
#pragma once

#include "evmc/physics/vec3.h"

namespace evmc::physics {

struct Quaternion {
    double w = 1, x = 0, y = 0, z = 0;
    constexpr bool operator==(const Quaternion&) const = default;
};

constexpr double dot(const Quaternion& a, const Quaternion& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

} // namespace evmc::physics
