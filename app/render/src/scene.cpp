#include "evmc/render/scene.h"

#include <algorithm>
#include <cstdlib>

namespace evmc::app {

QVector3D toVector(const core::Vec3i& v) { return QVector3D(float(v.x), float(v.y), float(v.z)); }

QMatrix4x4 cubeMatrix(const core::Vec3i& cell, const core::Orientation& o)
{
    // Orientation maps body to world; its columns are the images of the body axes.
    QMatrix4x4 m(float(o.at(0, 0)), float(o.at(0, 1)), float(o.at(0, 2)), float(cell.x),
                 float(o.at(1, 0)), float(o.at(1, 1)), float(o.at(1, 2)), float(cell.y),
                 float(o.at(2, 0)), float(o.at(2, 1)), float(o.at(2, 2)), float(cell.z),
                 0, 0, 0, 1);
    return m;
}

Scene buildScene(const core::Lattice& lattice, const ViewState& view)
{
    Scene s;
    s.fidelity = view.fidelity;
    s.cubes.reserve(lattice.size());
    std::set<core::Vec3i> blocking(view.blocking.begin(), view.blocking.end());
    const core::Cube* moving = view.movingCube ? lattice.find(view.movingCube) : nullptr;
    for (const core::Cube& c : lattice.cubes()) {
        // A cube with all six faces against other cubes cannot be seen: leave it out (a solid
        // 10x10x10 block draws 488 of its 1,000). The moving cube's cell counts as open, since
        // it uncovers its neighbours as it turns.
        if (c.id != view.movingCube && lattice.faceNeighbourCount(c.cell) == 6 &&
            !(moving && std::abs(moving->cell.x - c.cell.x) + std::abs(moving->cell.y - c.cell.y) + std::abs(moving->cell.z - c.cell.z) == 1)) {
            ++s.hiddenCubes;
            continue;
        }
        CubeInstance in;
        in.id = c.id;
        in.model = cubeMatrix(c.cell, c.orientation);
        if (c.id == view.movingCube) in.model = view.movingTransform * in.model;
        in.colour = palette::body;
        if (blocking.contains(c.cell)) in.glow = palette::blocking;
        else if (view.selected.contains(c.id)) in.glow = palette::selected;
        else if (view.hovered == c.id) in.glow = palette::hovered;
        if (auto it = view.polarity.find(c.id); it != view.polarity.end())
            for (int k = 0; k < 12; ++k) in.polarity[k] = float(it->second[k]);
        s.cubes.push_back(in);
    }
    for (const auto& cell : view.mustBeEmpty) s.markers.push_back({toVector(cell), palette::mustBeEmpty});
    for (const auto& cell : view.mustBeOccupied) s.markers.push_back({toVector(cell), palette::mustBeOccupied});
    if (auto b = lattice.bounds()) {
        const auto& [lo, hi] = *b;
        s.groundY = float(lo.y) - 0.5f;
        s.gridCentre = QVector3D(float(lo.x + hi.x) / 2, 0, float(lo.z + hi.z) / 2);
        s.gridHalfExtent = std::max({hi.x - lo.x, hi.z - lo.z, 4}) / 2 + 4;
    }
    return s;
}

} // namespace evmc::app
