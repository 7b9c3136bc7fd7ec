// 2D drawing over the 3D view with QPainter: cube and magnet ID labels and the axis gizmo. Shared
// by the viewport and `evmc render --ids`.
#pragma once

#include "evmc/render/camera.h"
#include "evmc/render/scene.h"

#include <QPainter>

namespace evmc::app {

struct OverlayOptions {
    bool cubeIds = false;
    bool magnetIds = false;       // magnet IDs with their polarities
    std::set<int> magnetCubes;    // the cubes whose magnets get labels (empty: every cube)
    bool axisGizmo = true;
};

// `size`: logical pixels of the view.
void drawOverlay(QPainter& p, const Scene& scene, const Camera& camera, const QSize& size, const OverlayOptions& o);

} // namespace evmc::app
