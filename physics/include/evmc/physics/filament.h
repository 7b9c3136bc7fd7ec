// A coil's wire as D straight elements (structure of arrays: the Ampere kernel streams them).
#pragma once

#include "evmc/physics/coil.h"
#include "evmc/physics/pair_geometry.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace evmc::physics {

// Helix: the real wire path, one helix per layer (layers alternate their axial direction, keep
// their sense of rotation), as the paper parameterizes it by radius, length, turns and pitch.
// Loops: each turn as a closed circle at the turn's mean axial position, the geometry of the
// semi-analytic loop method, so the two methods can be compared element for element.
enum class FilamentShape { Helix, Loops };

struct Elements {
    // Element midpoints (m) and element vectors dl (m), one entry per element.
    std::vector<double> x, y, z, dx, dy, dz;
    std::size_t size() const { return x.size(); }
    void reserve(std::size_t n);
    void push(const Vec3& mid, const Vec3& dl);
};

// A stretch of elements that repeats itself: element begin + i + period is element begin + i moved
// by shift_m, with the same dl. Helices repeat after whole turns, loop stacks after every loop; the
// periodic Ampere sum (ampere.h) uses this to evaluate each distinct pair term once.
struct ElementRun {
    std::size_t begin = 0, count = 0, period = 0;
    Vec3 shift_m;
};

struct Discretization {
    Elements elements;
    std::vector<ElementRun> runs;       // one per layer, covering every element in order
    std::optional<core::Message> error; // set when the request is impossible
};

// `elements` over the whole coil (the paper: 8,000 for 800 turns). Each element is the chord
// between two consecutive points of the exact curve, placed at the chord's midpoint, so every
// turn's polygon closes. Loops need a whole number >= 3 of elements per turn. The spec must be valid.
Discretization discretize(const CoilSpec& coil, const CoilPose& pose, long elements, FilamentShape shape);
// The same into `out`, whose arrays keep their capacity: a sweep that rediscretizes a coil many times
// (forces phase-sweep) allocates and frees nothing per step.
void discretizeInto(Discretization& out, const CoilSpec& coil, const CoilPose& pose, long elements,
                    FilamentShape shape);

} // namespace evmc::physics
