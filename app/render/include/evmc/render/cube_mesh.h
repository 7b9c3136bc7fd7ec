// The cube meshes, generated in code: a low-poly proxy, and the detailed cube (face panels, a frame
// of edge bars, eight corner connectors and the 12 edge magnets, numbered as in
// core/cube_geometry.h so the instance's polarities colour the right edges).
#pragma once

#include <QVector3D>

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
// A unit box [-0.5, 0.5]^3 with material -1 (cell markers).
std::vector<MeshVertex> markerBoxMesh();

// Where magnet `id` (1..12) sits in the detailed mesh (body frame; for labels and tests).
QVector3D magnetCentre(int magnetId);

} // namespace evmc::app
