// An independent model of ElectroVoxel geometry for the tests: written from the documented rules
// (docs/magnets.md, facts.md section 1) with its own arithmetic, not with the code under test.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/magnet_assignment.h"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace evmc::test {

using core::Vec3i;

// Doubled coordinates: cell centres at even numbers, edges and faces at odd.
struct P2 {
    int v[3];
    bool operator==(const P2& o) const { return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2]; }
    bool operator<(const P2& o) const
    {
        for (int k = 0; k < 3; ++k)
            if (v[k] != o.v[k]) return v[k] < o.v[k];
        return false;
    }
};

// The documented magnet table: axis and (half-length) offset of each ID, straight from docs/magnets.md.
struct DocEdge {
    int axis;
    int off[3];
};
inline const std::array<DocEdge, 12>& documentedEdges()
{
    static const std::array<DocEdge, 12> t = {{
        {0, {0, -1, -1}},
        {0, {0, 1, -1}},
        {0, {0, 1, 1}},
        {0, {0, -1, 1}}, // 1-4 along X: (y, z)
        {1, {-1, 0, -1}},
        {1, {-1, 0, 1}},
        {1, {1, 0, 1}},
        {1, {1, 0, -1}}, // 5-8 along Y: (z, x)
        {2, {-1, -1, 0}},
        {2, {1, -1, 0}},
        {2, {1, 1, 0}},
        {2, {-1, 1, 0}}, // 9-12 along Z: (x, y)
    }};
    return t;
}

// The orientation as a plain matrix, read entry by entry.
inline void matrixOf(const core::Orientation& o, int m[3][3])
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m[r][c] = o.at(r, c);
}

struct WorldMagnet {
    P2 centre; // doubled world coordinates of the edge midpoint
    int axis;  // world axis index
    int sign;  // +1 if the body's positive direction is the positive world axis
};

inline WorldMagnet worldMagnet(const Vec3i& cell, const core::Orientation& o, int id)
{
    const DocEdge& e = documentedEdges()[id - 1];
    int m[3][3];
    matrixOf(o, m);
    WorldMagnet w{};
    for (int r = 0; r < 3; ++r) {
        int s = 0;
        for (int c = 0; c < 3; ++c) s += m[r][c] * e.off[c];
        w.centre.v[r] = 2 * cell[r] + s;
    }
    for (int r = 0; r < 3; ++r)
        if (m[r][e.axis] != 0) {
            w.axis = r;
            w.sign = m[r][e.axis];
        }
    return w;
}

// Rotates doubled point p about the line through h parallel to world axis `axis` by +-90 degrees.
inline P2 quarterAbout(const P2& p, const P2& h, int axis, int sign)
{
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    P2 out = p;
    const int db = p.v[b] - h.v[b], dc = p.v[c] - h.v[c];
    // Right-hand rule: +90 about axis maps b -> c and c -> -b.
    out.v[b] = h.v[b] - sign * dc;
    out.v[c] = h.v[c] + sign * db;
    return out;
}

inline P2 doubled(const Vec3i& v) { return {{2 * v.x, 2 * v.y, 2 * v.z}}; }
inline Vec3i cellOf(const P2& p) { return {p.v[0] / 2, p.v[1] / 2, p.v[2] / 2}; }

struct Expectation {
    bool legal = false;
    bool traversal = false;
    Vec3i to;
    Vec3i j; // motion direction
};

// The rules of facts.md section 1 for one pivot neighbour i, derived geometrically: the hinge is the
// edge of the shared face about which the requested quarter turn does not carry the cube into P.
inline Expectation expectFor(const core::Lattice& lat, const Vec3i& c, const Vec3i& i, int axis, int sign)
{
    Expectation e;
    const P2 centre = doubled(c);
    const int b = (axis + 1) % 3, cc = (axis + 2) % 3;
    const int other = (i[b] != 0) ? cc : b; // the in-plane axis not along i
    for (int s : {1, -1}) {
        Vec3i jj;
        jj[other] = s;
        P2 hinge = centre;
        for (int k = 0; k < 3; ++k) hinge.v[k] += i[k] + jj[k];
        const P2 after90 = quarterAbout(centre, hinge, axis, sign);
        if (after90 == doubled(c + i)) continue; // would go into P
        e.j = jj;
        const P2 after180 = quarterAbout(after90, hinge, axis, sign);
        e.traversal = lat.occupied(c + i + jj);
        e.to = e.traversal ? cellOf(after90) : cellOf(after180);
    }
    const Vec3i j = e.j;
    std::vector<Vec3i> empty = e.traversal
                                   ? std::vector<Vec3i>{c + j, c - i, c - i + j}
                                   : std::vector<Vec3i>{c + i + j, c + j, c + j + j, c + i + j + j, c - i, c - i + j};
    e.legal = lat.occupied(c + i);
    for (const Vec3i& x : empty)
        if (lat.occupied(x)) e.legal = false;
    return e;
}

// Face connectivity of the lattice without cube `skipId`, by plain BFS over a std::set.
inline bool connectedWithout(const core::Lattice& lat, int skipId)
{
    std::set<std::array<int, 3>> cells;
    for (const auto& cube : lat.cubes())
        if (cube.id != skipId) cells.insert({cube.cell.x, cube.cell.y, cube.cell.z});
    if (cells.empty()) return true;
    std::set<std::array<int, 3>> seen{*cells.begin()};
    std::vector<std::array<int, 3>> todo{*cells.begin()};
    while (!todo.empty()) {
        auto p = todo.back();
        todo.pop_back();
        for (int k = 0; k < 3; ++k)
            for (int s : {1, -1}) {
                auto q = p;
                q[k] += s;
                if (cells.count(q) && seen.insert(q).second) todo.push_back(q);
            }
    }
    return seen.size() == cells.size();
}

// Checks every physical-consistency rule of a magnet plan against the lattice before the move.
// Returns an empty string when all hold, else a description of the first violation.
std::string checkPlan(const core::Lattice& before, const core::ResolvedManeuver& m, const core::MagnetPlan& plan);

} // namespace evmc::test
