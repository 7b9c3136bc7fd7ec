// Maneuver requests as in the paper (cube ID, rotation axis, direction) and their resolution into a
// 180-degree pivot or a 90-degree traversal under the occupancy and connectivity rules.
//
// Conventions. Direction is by the right-hand rule about the positive world axis: CCW is a positive
// rotation. For a pivot neighbour P = C + i (i perpendicular to the axis a) the moving cube C
// rotates about the edge it shares with P on the side of j, where j = i x a for CCW and a x i for
// CW. Then, with P occupied:
//   - P + j occupied -> traversal (90 degrees): C ends at C + j, against P + j. Must be empty: C + j,
//     C - i, C - i + j.
//   - P + j empty    -> pivot (180 degrees): C ends at C + i + j, on P's far face. Must be empty:
//     C + i + j, C + j, C + 2j, C + i + 2j, C - i, C - i + j.
// The other cubes must stay face-connected once C leaves.
//
// Which neighbour: both move kinds need C - i and C + j empty, so for one axis and direction at
// most one in-plane neighbour can give a legal move (the only other candidate, C - j, would move
// towards C + i, which P fills). The candidates are tried in the fixed order +B, +C, -B, -C, where
// (B, C) are the two in-plane axes in cyclic order after the rotation axis (X: Y, Z; Y: Z, X;
// Z: X, Y); the order only decides which obstruction a refusal reports (the one with the fewest
// blocking cells, earliest on ties). A request may name the pivot neighbour to check only that one.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/message.h"

#include <optional>
#include <vector>

namespace evmc::core {

enum class Direction : std::uint8_t { CCW, CW };
enum class ManeuverKind : std::uint8_t { Pivot, Traversal }; // 180 and 90 degrees

constexpr int directionSign(Direction d) { return d == Direction::CCW ? 1 : -1; }
const char* directionName(Direction d); // "CCW" / "CW"
const char* kindName(ManeuverKind k);   // "pivot" / "traversal"
int kindDegrees(ManeuverKind k);

struct ManeuverRequest {
    int cube_id = 0;
    Axis axis = Axis::Z;
    Direction direction = Direction::CCW;
    int pivot_id = 0; // 0: choose; otherwise the face neighbour to pivot on
    bool operator==(const ManeuverRequest&) const = default;
};

enum class RefusalKind : std::uint8_t {
    UnknownCube,       // no cube with that ID
    UnknownPivot,      // the named pivot cube does not exist
    PivotNotNeighbour, // the named pivot is not a face neighbour in the rotation plane
    NoNeighbour,       // no face neighbour in the rotation plane
    Obstructed,        // cells on the path are occupied
    WouldSplit         // the others would lose face connectivity
};

struct Refusal {
    RefusalKind kind = RefusalKind::UnknownCube;
    ManeuverRequest request;
    int pivot_id = 0;                  // the neighbour the report is about (Obstructed)
    std::vector<Vec3i> blocking_cells; // Obstructed: occupied cells on the path
    std::vector<int> blocking_ids;     // Obstructed: the cubes in them, same order
    Message message() const;
};

struct ResolvedManeuver {
    ManeuverRequest request;
    ManeuverKind kind = ManeuverKind::Pivot;
    int cube_id = 0;
    int pivot_id = 0;       // origin: the cube the hinge forms with (P)
    int destination_id = 0; // the cube that catches: P for a pivot, P + j for a traversal
    Vec3i from, to;         // cells of the moving cube before and after
    Vec3i pivot_cell;       // P
    Vec3i i, j;             // unit vectors: towards P, and the direction of motion
    Vec3i hinge_centre2;    // hinge edge midpoint, world, half cube lengths
    Orientation rotation;   // world rotation applied to the moving cube
    Orientation final_orientation;
    std::vector<Vec3i> required_empty;    // swept cells (and the destination)
    std::vector<Vec3i> required_occupied; // P (and P + j for a traversal)
};

struct Resolution {
    std::optional<ResolvedManeuver> maneuver;
    std::optional<Refusal> refusal;
    bool ok() const { return maneuver.has_value(); }
};

Resolution resolve(const Lattice& lattice, const ManeuverRequest& request);
// Moves the cube as resolved; `lattice` must be the one it was resolved on.
void apply(Lattice& lattice, const ResolvedManeuver& m);

// The rotation plane's in-plane face directions in candidate order (+B, +C, -B, -C).
std::array<Vec3i, 4> inPlaneDirections(Axis axis);
// The direction of motion for pivot direction i.
Vec3i motionDirection(Axis axis, Direction d, const Vec3i& i);

} // namespace evmc::core
