// 2D drawing over the 3D view with QPainter: cube and magnet ID labels and the axis gizmo. Shared
// by the viewport and `evmc render --ids`. A label is drawn only where its anchor can be seen (a
// walk through the lattice's cells from the anchor to the eye finds no cube in between), and never
// over another label: nearest first, a label that would overlap one already placed moves beside
// its anchor (with a leader line) or is left out. The text keeps its size at any zoom.
#pragma once

#include "evmc/render/camera.h"
#include "evmc/render/scene.h"

#include <QPainter>

namespace evmc::app {

struct OverlayOptions {
    bool cube_ids = false;
    bool magnet_ids = false;    // magnet IDs with their polarities
    std::set<int> magnet_cubes; // the cubes whose magnets get labels (empty: every cube)
    bool axis_gizmo = true;
    // The cubes that hide labels behind them (the scene's lattice); none when null.
    const core::Lattice* occluders = nullptr;
    std::set<int> loose; // cubes away from their cells (moving, previewed): they hide nothing
};

// Whether world point `from` can be seen from `eye` past the occupied cells of `lattice` (other
// than `ownCell` and the cells of the `loose` cubes).
bool pointVisible(const core::Lattice& lattice, const std::set<int>& loose, const core::Vec3i& ownCell,
                  const QVector3D& from, const QVector3D& eye);

// `size`: logical pixels of the view. Returns the labels drawn (text and where), for tests.
struct PlacedLabel {
    QString text;
    QRectF rect;
};
std::vector<PlacedLabel> drawOverlay(QPainter& p, const Scene& scene, const Camera& camera, const QSize& size,
                                     const OverlayOptions& o);

} // namespace evmc::app
