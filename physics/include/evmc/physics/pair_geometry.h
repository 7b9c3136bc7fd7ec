// Two coils in any relative pose, and the two arrangements EVMC needs. Pair frame: coil 1 sits at
// the origin with its axis along +z; the presets put coil 2 along +x (side by side) or +z (end to end).
#pragma once

#include "evmc/physics/coil.h"
#include "evmc/physics/vec3.h"

#include <optional>
#include <string>
#include <vector>

namespace evmc::physics {

struct CoilPose {
    Vec3 center;             // m
    Vec3 axis{0, 0, 1};      // unit; the winding advances along it
    Vec3 reference{1, 0, 0}; // unit, perpendicular to axis: where the helix starts (angle 0)
};

enum class Arrangement { CubeEdge, Coaxial, Custom };
const char* arrangementName(Arrangement a); // "edge", "coaxial", "custom"
std::optional<Arrangement> arrangementFromName(const std::string& name);

struct PairGeometry {
    CoilSpec coil1, coil2;
    CoilPose pose1, pose2;
    // Signed drive currents: equal signs are like polarities (side by side they repel; end to end
    // they attract), opposite signs unlike.
    double current1_A = 1.2, current2_A = 1.2;
    Arrangement arrangement = Arrangement::Custom;
    double gap_m = 0; // the presets' gap between the windings

    // Unit vector from coil 1's centre to coil 2's centre (the direction a repulsion pushes coil 2).
    Vec3 separationDirection() const;
};

// The cube-edge arrangement: parallel axes side by side, `gap_m` between the windings' outsides
// (axis distance = outer radius 1 + outer radius 2 + gap), coil 2 along +x.
PairGeometry cubeEdgePair(const CoilSpec& coil, double gap_m, double current_A);
// End to end on one axis, `gap_m` between the windings' ends, coil 2 along +z.
PairGeometry coaxialPair(const CoilSpec& coil, double gap_m, double current_A);
PairGeometry makePair(Arrangement a, const CoilSpec& coil, double gap_m, double current_A);

// Problems with a pair (invalid coil, bad pose, coils that overlap); empty when usable.
// Overlap is judged on the windings' bounding cylinders: for parallel axes exactly, otherwise
// conservatively from the distance between the axis segments.
std::vector<core::Message> validate(const PairGeometry& pair);

} // namespace evmc::physics
