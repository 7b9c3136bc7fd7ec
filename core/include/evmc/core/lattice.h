// Cubes on integer cells: the configuration every maneuver acts on.
#pragma once

#include "evmc/core/cell_map.h"
#include "evmc/core/orientation.h"
#include "evmc/core/split_search.h"
#include "evmc/core/vec3.h"

#include <optional>
#include <string>
#include <vector>

namespace evmc::core {

// Cube IDs run from 1. The radio link addresses up to 511 (firmware/common/command.h); a lattice
// for planning may hold more.
constexpr int kMaxCubeIdInLattice = 1'000'000;

struct Cube {
    int id = 0;
    Vec3i cell;
    Orientation orientation;
    int type = 0; // optional cube type (SpOC-3); 0 when unused
    bool operator==(const Cube&) const = default;
};

class Lattice {
public:
    enum class AddError { None, BadId, DuplicateId, CellTaken, CellOutOfRange };

    AddError add(const Cube& cube);
    void reserve(std::size_t cubes); // room for this many cubes without growing
    bool remove(int id);
    // Moves cube `id` to `cell` with orientation `o`. The target must be empty (or its own cell).
    bool place(int id, const Vec3i& cell, const Orientation& o);

    const Cube* find(int id) const;
    const Cube* at(const Vec3i& cell) const;
    bool occupied(const Vec3i& cell) const { return cells_.contains(cell); }
    int idAt(const Vec3i& cell) const; // 0 when empty

    const std::vector<Cube>& cubes() const { return cubes_; }
    std::size_t size() const { return cubes_.size(); }
    bool empty() const { return cubes_.empty(); }
    int nextFreeId() const;
    int faceNeighbourCount(const Vec3i& cell) const;

    // Face connectivity of the whole configuration (an empty lattice counts as connected).
    bool isConnected() const;
    // Connected components, each a list of cube IDs (sorted), largest first.
    std::vector<std::vector<int>> components() const;
    // True when cube `id` is no articulation point: its leaving does not split the connected
    // component it belongs to (for a connected lattice: the rest stays connected). Cheap for the common
    // case (a local check of the 3x3x3 neighbourhood); otherwise by a search from the cube's face
    // neighbours until they meet (a few times per configuration, each walking at most a quarter of
    // the cubes plus 64), and beyond that from articulation points computed once per configuration
    // and kept until the next change. A replay asks once per configuration, a view listing the
    // cubes that can move asks for all of them.
    bool staysConnectedWithout(int id) const;

    // Bounding box of the occupied cells (min, max inclusive); nullopt when empty.
    std::optional<std::pair<Vec3i, Vec3i>> bounds() const;

    bool operator==(const Lattice& o) const;

private:
    int indexOf(int id) const;
    void invalidate()
    {
        articulationValid_ = false;
        searches_.since_change = 0;
    }
    void computeArticulationPoints() const;
    bool locallyReconnects(const Vec3i& cell) const;

    std::vector<Cube> cubes_;
    CellMap cells_; // cell -> index in cubes_
    CellMap ids_;   // (id, 0, 0) -> index in cubes_
    mutable std::vector<char> articulation_;
    mutable bool articulationValid_ = false;
    // The searches' working state: not copied with the lattice (a copy starts its own).
    struct Searches {
        SplitSearch search;
        int since_change = 0; // searches in this configuration
        Searches() = default;
        Searches(const Searches&) noexcept {}
        Searches& operator=(const Searches&) noexcept
        {
            since_change = 0;
            return *this;
        }
    };
    mutable Searches searches_;
};

} // namespace evmc::core
