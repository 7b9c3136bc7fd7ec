#include "evmc/render/scene.h"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace evmc::app {

namespace {

// Occupancy of the lattice's bounding box (one cell of margin) as a dense array: the 27 look-ups
// per cube for its open groups are then array reads rather than hash look-ups (10,000 cubes a frame).
// A box too large for that (a long thin diagonal) falls back to the lattice's own look-up.
class Occupancy {
public:
    Occupancy(const core::Lattice& lattice, const std::set<core::Vec3i>& open) : lattice_(lattice), open_(open)
    {
        const auto b = lattice.bounds();
        if (!b) return;
        lo_ = b->first - core::Vec3i{1, 1, 1};
        const core::Vec3i hi = b->second + core::Vec3i{1, 1, 1};
        for (int k = 0; k < 3; ++k) n_[k] = hi[k] - lo_[k] + 1;
        const long long volume = 1LL * n_[0] * n_[1] * n_[2];
        if (volume > (1LL << 24)) return;
        dense_.assign(std::size_t(volume), 0);
        for (const core::Cube& c : lattice.cubes())
            if (!open.contains(c.cell)) dense_[index(c.cell)] = 1;
    }
    bool operator()(const core::Vec3i& c) const
    {
        if (!dense_.empty()) {
            for (int k = 0; k < 3; ++k)
                if (c[k] < lo_[k] || c[k] >= lo_[k] + n_[k]) return false;
            return dense_[index(c)] != 0;
        }
        return lattice_.occupied(c) && !open_.contains(c);
    }

private:
    std::size_t index(const core::Vec3i& c) const
    {
        return std::size_t((c.x - lo_.x) + n_[0] * ((c.y - lo_.y) + std::size_t(n_[1]) * (c.z - lo_.z)));
    }
    const core::Lattice& lattice_;
    const std::set<core::Vec3i>& open_;
    core::Vec3i lo_;
    int n_[3] = {0, 0, 0};
    std::vector<char> dense_;
};

// For each of the 24 orientations and each body group, the world neighbours (as bits of the 27
// offsets, index (dx+1)*9 + (dy+1)*3 + dz+1) that lie around that part: one for a face, three for
// an edge, seven for a corner.
const std::array<std::array<std::uint32_t, kNeighbourGroups>, 24>& groupCells()
{
    static const auto table = [] {
        std::array<std::array<std::uint32_t, kNeighbourGroups>, 24> t{};
        for (int o = 0; o < 24; ++o) {
            const core::Orientation r = core::Orientation::fromIndex(o);
            for (int g = 0; g < kNeighbourGroups; ++g) {
                const core::Vec3i w = r.apply(groupOffset(g));
                std::uint32_t bits = 0;
                // Every non-zero offset whose components are 0 or those of w.
                for (int sx : {0, 1})
                    for (int sy : {0, 1})
                        for (int sz : {0, 1}) {
                            const core::Vec3i e{w.x * sx, w.y * sy, w.z * sz};
                            if (e == core::Vec3i{0, 0, 0}) continue;
                            bits |= 1u << ((e.x + 1) * 9 + (e.y + 1) * 3 + (e.z + 1));
                        }
                t[o][g] = bits;
            }
        }
        return t;
    }();
    return table;
}

} // namespace

QVector3D toVector(const core::Vec3i& v) { return QVector3D(float(v.x), float(v.y), float(v.z)); }

QMatrix4x4 cubeMatrix(const core::Vec3i& cell, const core::Orientation& o)
{
    // Orientation maps body to world; its columns are the images of the body axes.
    QMatrix4x4 m(float(o.at(0, 0)), float(o.at(0, 1)), float(o.at(0, 2)), float(cell.x), float(o.at(1, 0)),
                 float(o.at(1, 1)), float(o.at(1, 2)), float(cell.y), float(o.at(2, 0)), float(o.at(2, 1)),
                 float(o.at(2, 2)), float(cell.z), 0, 0, 0, 1);
    return m;
}

Scene buildScene(const core::Lattice& lattice, const ViewState& view)
{
    Scene s;
    s.fidelity = view.fidelity;
    s.cubes.reserve(lattice.size());
    std::set<core::Vec3i> blocking(view.blocking.begin(), view.blocking.end());
    // The moving cube and the preview's cubes leave their cells, uncovering their neighbours.
    std::set<int> loose = view.unanchored;
    if (view.moving_cube) loose.insert(view.moving_cube);
    std::set<core::Vec3i> open;
    for (int id : loose)
        if (const core::Cube* c = lattice.find(id)) open.insert(c->cell);
    const Occupancy occupied(lattice, open);
    const auto& cellsOf = groupCells();
    for (const core::Cube& c : lattice.cubes()) {
        std::uint32_t open_groups = kAllGroups;
        if (!loose.contains(c.id)) {
            std::uint32_t empty = 0;
            for (int k = 0; k < 27; ++k)
                if (k != 13 && !occupied(c.cell + core::Vec3i{k / 9 - 1, (k / 3) % 3 - 1, k % 3 - 1})) empty |= 1u << k;
            const auto& cells = cellsOf[c.orientation.index()];
            open_groups = 0;
            for (int g = 0; g < kNeighbourGroups; ++g)
                if (cells[g] & empty) open_groups |= 1u << g;
        }
        // A cube with every neighbour occupied cannot be seen (a solid 10x10x10 block draws 488 of
        // its 1,000).
        if (open_groups == 0) {
            ++s.hidden_cubes;
            continue;
        }
        CubeInstance in;
        in.id = c.id;
        in.model = cubeMatrix(c.cell, c.orientation);
        if (c.id == view.moving_cube) in.model = view.moving_transform * in.model;
        in.open_groups = open_groups;
        in.colour = palette::body;
        if (blocking.contains(c.cell))
            in.glow = palette::blocking;
        else if (view.selected.contains(c.id))
            in.glow = palette::selected;
        else if (view.hovered == c.id)
            in.glow = palette::hovered;
        if (auto it = view.polarity.find(c.id); it != view.polarity.end())
            for (int k = 0; k < 12; ++k) in.polarity[k] = float(it->second[k]);
        s.cubes.push_back(in);
    }
    for (const auto& cell : view.must_be_empty)
        s.markers.push_back({toVector(cell), palette::must_be_empty, lattice.occupied(cell)});
    for (const auto& cell : view.must_be_occupied)
        s.markers.push_back({toVector(cell), palette::must_be_occupied, lattice.occupied(cell)});
    for (const auto& cell : view.target) s.markers.push_back({toVector(cell), palette::target, lattice.occupied(cell)});
    if (auto b = lattice.bounds()) {
        const auto& [lo, hi] = *b;
        s.ground_y = float(lo.y) - 0.5f;
        s.grid_centre = QVector3D(float(lo.x + hi.x) / 2, 0, float(lo.z + hi.z) / 2);
        s.grid_half_extent = std::max({hi.x - lo.x, hi.z - lo.z, 4}) / 2 + 4;
    }
    return s;
}

} // namespace evmc::app
