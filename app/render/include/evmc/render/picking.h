// Which cube, and which of its faces, a ray through the view hits first.
#pragma once

#include "evmc/render/camera.h"

#include "evmc/core/lattice.h"

#include <optional>

namespace evmc::app {

struct Pick {
    int id = 0;
    core::Vec3i cell;
    core::Vec3i normal; // the face hit, outward
    float distance = 0;
};

// Brute force over every cube's box: 10,000 slab tests take well under a millisecond, and the
// animation never needs picking.
std::optional<Pick> pickCube(const core::Lattice& lattice, const Ray& ray);

} // namespace evmc::app
