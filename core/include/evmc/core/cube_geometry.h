// The 12 edge electromagnets of an ElectroVoxel, numbered in the cube's body frame.
//
// Every cube is wired identically. Edge positions are given in half cube lengths from the cube's
// centre, so they stay integers: an edge parallel to body axis A sits at +-1 along each of the
// other two axes (B, C) taken in cyclic order (X -> Y, Z; Y -> Z, X; Z -> X, Y):
//
//   ID   axis  (B, C) offset        ID   axis  (B, C) offset       ID   axis  (B, C) offset
//    1    X    (y-, z-)              5    Y    (z-, x-)             9    Z    (x-, y-)
//    2    X    (y+, z-)              6    Y    (z+, x-)            10    Z    (x+, y-)
//    3    X    (y+, z+)              7    Y    (z+, x+)            11    Z    (x+, y+)
//    4    X    (y-, z+)              8    Y    (z-, x+)            12    Z    (x-, y+)
//
// Polarity convention: +1 means the magnet's moment points along the positive body axis parallel
// to its edge, -1 the opposite, 0 off. docs/magnets.md has the drawing.
#pragma once

#include "evmc/core/orientation.h"
#include "evmc/core/vec3.h"

#include <array>

namespace evmc::core {

constexpr int kMagnetsPerCube = 12;

struct EdgeGeometry {
    Axis axis;     // body axis the edge (and the coil) runs along
    Vec3i offset2; // edge midpoint from the cube centre, in half cube lengths
};

// magnetId in 1..12.
const EdgeGeometry& edgeGeometry(int magnetId);
// The magnet whose edge midpoint lies at offset2 (half lengths, body frame); 0 if none.
int magnetAtOffset(const Vec3i& offset2);

// A magnet seen in the world: the line it lies on and the world axis its positive moment points
// along.
struct WorldEdge {
    Vec3i centre2;          // edge midpoint in half cube lengths, world frame (2 * cell + offset)
    Axis axis;              // world axis the edge is parallel to
    int body_to_world_sign; // +1 if the magnet's positive body direction is the positive world axis
};

WorldEdge worldEdge(const Vec3i& cell, const Orientation& o, int magnetId);
// The magnet of a cube at `cell` with orientation `o` that lies at world edge midpoint centre2
// (half lengths); 0 if that point is not an edge midpoint of this cube.
int magnetAtWorldEdge(const Vec3i& cell, const Orientation& o, const Vec3i& centre2);
// Converts a polarity judged along the positive world axis of the edge into the cube's body
// polarity for that magnet.
int bodyPolarity(const Orientation& o, int magnetId, int worldPolarity);

} // namespace evmc::core
