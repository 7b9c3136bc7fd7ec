// One of the 24 proper rotations of a cube, held exactly as a signed permutation matrix.
// R maps body coordinates to world coordinates: world = R * body. Column k is where body axis k
// points in the world. Composition is integer arithmetic, so no drift accumulates however many
// maneuvers a cube makes.
#pragma once

#include "evmc/core/vec3.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace evmc::core {

class Orientation {
public:
    constexpr Orientation() : m_{1, 0, 0, 0, 1, 0, 0, 0, 1} {}

    static Orientation identity() { return {}; }
    // A quarter turn about a world axis, by the right-hand rule: +1 counter-clockwise seen from the
    // positive end of the axis, -1 clockwise.
    static Orientation quarterTurn(Axis axis, int sign);
    // All 24, in a fixed order; index() is the position in this list.
    static const std::array<Orientation, 24>& all();
    static Orientation fromIndex(int index);
    // The axis-mapping notation used in files: the world directions of body X, Y and Z, e.g.
    // "+X+Y+Z" (identity) or "+Y-X+Z" (a quarter turn about Z). nullopt if not a proper rotation.
    static std::optional<Orientation> parse(std::string_view text);

    int index() const;
    std::string toString() const;

    int at(int row, int col) const { return m_[row * 3 + col]; }
    Vec3i apply(const Vec3i& body) const;              // body -> world
    Vec3i applyInverse(const Vec3i& world) const;      // world -> body
    Orientation operator*(const Orientation& o) const; // this after o
    Orientation inverse() const;
    // The world axis that body axis k maps to, and its sign.
    Axis worldAxisOf(Axis body) const;
    int worldSignOf(Axis body) const;

    // True when this is an exact proper rotation of the cube (entries in {-1,0,1}, one non-zero
    // per row and column, determinant +1). Always true for values built through this class; tests
    // use it to prove that nothing drifted.
    bool isProperRotation() const;

    bool operator==(const Orientation&) const = default;

private:
    std::array<signed char, 9> m_;
};

} // namespace evmc::core
