// The cube meshes, generated in code: a low-poly proxy, and the detailed cube (face panels, a frame
// of edge bars, eight corner connectors and the 12 edge magnets, numbered as in
// core/cube_geometry.h so the instance's polarities colour the right edges).
#pragma once

#include "evmc/core/vec3.h"

#include <QVector3D>

#include <cstdint>
#include <vector>

namespace evmc::app {

enum class Fidelity { Proxy, Detailed };

struct MeshVertex {
    float position[3];
    float normal[3];
    float colour[3];
    // -1: the instance's body colour; 0: the vertex colour; 1..12: the magnet with that ID (coloured
    // by the instance's polarity for it).
    float material;
};

// Cube centred at the origin, edge 1, body frame.
std::vector<MeshVertex> proxyCubeMesh();
std::vector<MeshVertex> detailedCubeMesh();
// The detailed cube for cubes small on screen (a few pixels per magnet): a frame-coloured box with
// a body-coloured panel on each face and each magnet as a strip on the two faces along its edge,
// about a tenth of the detailed mesh's triangles.
std::vector<MeshVertex> farDetailedCubeMesh();
// A unit box [-0.5, 0.5]^3 with material -1 (cell markers).
std::vector<MeshVertex> markerBoxMesh();

// The 26 cells around a cube's cell (6 across its faces, 12 across its edges, 8 across its corners).
// Each triangle of a mesh lies against one of them: the renderer leaves out the parts of a cube
// whose neighbouring cells are all occupied (a face against a neighbour, an edge bar and its magnet
// where the three cells around that edge are occupied), which in a block is most of every cube.
constexpr int kNeighbourGroups = 26;
constexpr std::uint32_t kAllGroups = (1u << kNeighbourGroups) - 1;
// The group of a body-frame offset (each component -1, 0 or +1, not all 0), and back.
int neighbourGroup(const core::Vec3i& offset);
core::Vec3i groupOffset(int group);
// The group of each triangle of a triangle list (body frame): the offset towards which its centroid
// lies, a coordinate counting when it is beyond 0.28 cell (past a magnet's end at 0.24 and short
// of a connector at 0.325, so a magnet goes with its edge and a connector with its corner).
std::vector<int> triangleGroups(const std::vector<MeshVertex>& mesh);

// Where magnet `id` (1..12) sits in the detailed mesh (body frame; for labels and tests).
QVector3D magnetCentre(int magnetId);

} // namespace evmc::app
