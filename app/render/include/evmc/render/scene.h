// What the renderer draws, built on the CPU from the lattice and the view state (selection,
// highlights, magnet polarities, the cube in motion). Building needs no GL, so tests check it.
#pragma once

#include "evmc/render/cube_mesh.h"

#include "evmc/core/lattice.h"

#include <QColor>
#include <QMatrix4x4>
#include <QVector4D>

#include <array>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace evmc::app {

struct CubeInstance {
    int id = 0;
    QMatrix4x4 model;                 // body -> world (cell units)
    QVector4D colour;                 // body colour, alpha
    std::array<float, 12> polarity{}; // body-frame polarity per magnet: -1, 0, +1
    QVector4D glow;                   // highlight colour (rgb) and strength (a)
    // The neighbour groups (cube_mesh.h, body frame) that can be seen: bit g is clear when every
    // cell around that part of the cube is occupied. Computed from the lattice, not the camera.
    std::uint32_t open_groups = kAllGroups;
};

// A cell outlined by its 12 edges (opaque bars); an empty cell also gets a light translucent
// fill, a cell with a cube in it is outlined just outside the cube and never tinted.
struct CellMarker {
    QVector3D centre;
    QVector4D colour; // rgb of the outline; a: the fill's opacity (empty cells)
    bool around_cube = false;
};

struct Scene {
    Fidelity fidelity = Fidelity::Detailed;
    std::vector<CubeInstance> cubes; // the visible ones
    int hidden_cubes = 0;            // enclosed by all 26 neighbours, so not drawn
    std::vector<CellMarker> markers;
    bool grid = true;
    float ground_y = -0.5f;
    QVector3D grid_centre;
    int grid_half_extent = 10;
    QColor background{QColor(46, 52, 64)};
};

// Colours used across the viewport, the offscreen renderer and the tests.
namespace palette {
inline const QVector4D body{0.86f, 0.84f, 0.78f, 1.0f};
inline const QVector4D selected{1.0f, 0.62f, 0.15f, 0.55f};  // glow
inline const QVector4D hovered{1.0f, 1.0f, 0.55f, 0.30f};    // glow
inline const QVector4D blocking{0.95f, 0.10f, 0.10f, 0.70f}; // glow
inline const QVector4D must_be_empty{0.20f, 0.85f, 0.35f, 0.12f};
inline const QVector4D must_be_occupied{0.95f, 0.75f, 0.10f, 0.12f};
inline const QVector4D target{0.35f, 0.70f, 1.00f, 0.10f}; // a planned target's cells
inline const QVector3D positive{0.86f, 0.12f, 0.10f};      // red, as in the paper
inline const QVector3D negative{0.12f, 0.30f, 0.90f};      // blue
inline const QVector3D off{0.55f, 0.55f, 0.55f};           // grey
} // namespace palette

struct ViewState {
    Fidelity fidelity = Fidelity::Detailed;
    std::set<int> selected;
    int hovered = 0;
    std::vector<core::Vec3i> blocking;      // cells that stop the refused maneuver
    std::vector<core::Vec3i> must_be_empty; // occupancy requirements shown
    std::vector<core::Vec3i> must_be_occupied;
    std::vector<core::Vec3i> target;             // a target shape's cells where a plan would put it (a ghost)
    std::map<int, std::array<int, 12>> polarity; // cube ID -> body polarities of magnets 1..12
    int moving_cube = 0;                         // the animated cube, 0 when none
    QMatrix4x4 moving_transform;                 // world transform applied to it on top of its cell
    // Cubes drawn away from their cells (a physics preview's poses): drawn whole, and their cells
    // count as empty for their neighbours.
    std::set<int> unanchored;
};

QMatrix4x4 cubeMatrix(const core::Vec3i& cell, const core::Orientation& o);
QVector3D toVector(const core::Vec3i& v);
Scene buildScene(const core::Lattice& lattice, const ViewState& view);

} // namespace evmc::app
