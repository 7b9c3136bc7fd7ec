// Integer lattice vectors and the three world axes.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace evmc::core {

enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

constexpr int axisIndex(Axis a) { return static_cast<int>(a); }
constexpr Axis axisFromIndex(int i) { return static_cast<Axis>(i); }
char axisName(Axis a);

struct Vec3i {
    int x = 0, y = 0, z = 0;

    constexpr int operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr int& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec3i operator+(const Vec3i& o) const { return {x + o.x, y + o.y, z + o.z}; }
    constexpr Vec3i operator-(const Vec3i& o) const { return {x - o.x, y - o.y, z - o.z}; }
    constexpr Vec3i operator-() const { return {-x, -y, -z}; }
    constexpr Vec3i operator*(int s) const { return {x * s, y * s, z * s}; }
    constexpr Vec3i& operator+=(const Vec3i& o)
    {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    constexpr bool operator==(const Vec3i&) const = default;
    constexpr auto operator<=>(const Vec3i&) const = default;
};

constexpr Vec3i unit(Axis a, int sign = 1)
{
    Vec3i v;
    v[axisIndex(a)] = sign;
    return v;
}
constexpr int dot(const Vec3i& a, const Vec3i& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3i cross(const Vec3i& a, const Vec3i& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// "(1, -2, 3)"
std::string toString(const Vec3i& v);

// The six face directions, in the fixed order +X, -X, +Y, -Y, +Z, -Z.
extern const std::array<Vec3i, 6> kFaceDirections;

struct Vec3iHash {
    std::size_t operator()(const Vec3i& v) const noexcept
    {
        std::uint64_t h = static_cast<std::uint32_t>(v.x) * 0x9E3779B185EBCA87ull;
        h ^= (static_cast<std::uint32_t>(v.y) + 0x7F4A7C15ull) * 0xC2B2AE3D27D4EB4Full;
        h ^= (static_cast<std::uint32_t>(v.z) + 0x165667B1ull) * 0x27D4EB2F165667C5ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

} // namespace evmc::core
