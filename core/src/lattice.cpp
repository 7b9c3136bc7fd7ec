#include "evmc/core/lattice.h"

#include "evmc/core/articulation_points.h"

#include <algorithm>
#include <cstdlib>
#include <type_traits>

namespace evmc::core {

namespace {
Vec3i idKey(int id) { return {id, 0, 0}; }
bool inRange(const Vec3i& c)
{
    return std::abs(c.x) <= kMaxCoordinate && std::abs(c.y) <= kMaxCoordinate && std::abs(c.z) <= kMaxCoordinate;
}
} // namespace

int Lattice::indexOf(int id) const { return ids_.find(idKey(id)); }

void Lattice::reserve(std::size_t n)
{
    cubes_.reserve(n);
    cells_.reserve(n);
    ids_.reserve(n);
}

Lattice::AddError Lattice::add(const Cube& cube)
{
    if (cube.id < 1 || cube.id > kMaxCubeIdInLattice) return AddError::BadId;
    if (!inRange(cube.cell)) return AddError::CellOutOfRange;
    if (indexOf(cube.id) != CellMap::kNone) return AddError::DuplicateId;
    if (cells_.contains(cube.cell)) return AddError::CellTaken;
    const int index = static_cast<int>(cubes_.size());
    cubes_.push_back(cube);
    cells_.set(cube.cell, index);
    ids_.set(idKey(cube.id), index);
    invalidate();
    return AddError::None;
}

bool Lattice::remove(int id)
{
    const int index = indexOf(id);
    if (index == CellMap::kNone) return false;
    cells_.erase(cubes_[index].cell);
    ids_.erase(idKey(id));
    const int last = static_cast<int>(cubes_.size()) - 1;
    if (index != last) {
        cubes_[index] = cubes_[last];
        cells_.set(cubes_[index].cell, index);
        ids_.set(idKey(cubes_[index].id), index);
    }
    cubes_.pop_back();
    invalidate();
    return true;
}

bool Lattice::place(int id, const Vec3i& cell, const Orientation& o)
{
    const int index = indexOf(id);
    if (index == CellMap::kNone || !inRange(cell)) return false;
    Cube& c = cubes_[index];
    if (cell != c.cell) {
        if (cells_.contains(cell)) return false;
        cells_.erase(c.cell);
        cells_.set(cell, index);
        c.cell = cell;
        invalidate();
    }
    c.orientation = o;
    return true;
}

const Cube* Lattice::find(int id) const
{
    const int index = indexOf(id);
    return index == CellMap::kNone ? nullptr : &cubes_[index];
}

const Cube* Lattice::at(const Vec3i& cell) const
{
    const int index = cells_.find(cell);
    return index == CellMap::kNone ? nullptr : &cubes_[index];
}

int Lattice::idAt(const Vec3i& cell) const
{
    const int index = cells_.find(cell);
    return index == CellMap::kNone ? 0 : cubes_[index].id;
}

int Lattice::nextFreeId() const
{
    int maxId = 0;
    for (const Cube& c : cubes_) maxId = std::max(maxId, c.id);
    return maxId + 1;
}

int Lattice::faceNeighbourCount(const Vec3i& cell) const
{
    int n = 0;
    for (const Vec3i& d : kFaceDirections) n += cells_.contains(cell + d);
    return n;
}

std::vector<std::vector<int>> Lattice::components() const
{
    std::vector<std::vector<int>> out;
    std::vector<char> seen(cubes_.size(), 0);
    std::vector<int> stack;
    for (std::size_t start = 0; start < cubes_.size(); ++start) {
        if (seen[start]) continue;
        std::vector<int> comp;
        seen[start] = 1;
        stack.push_back(static_cast<int>(start));
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            comp.push_back(cubes_[i].id);
            for (const Vec3i& d : kFaceDirections) {
                const int j = cells_.find(cubes_[i].cell + d);
                if (j != CellMap::kNone && !seen[j]) {
                    seen[j] = 1;
                    stack.push_back(j);
                }
            }
        }
        std::sort(comp.begin(), comp.end());
        out.push_back(std::move(comp));
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    return out;
}

bool Lattice::isConnected() const { return components().size() <= 1; }

bool Lattice::locallyReconnects(const Vec3i& cell) const
{
    bool occ[27] = {};
    for (int i = 0; i < 27; ++i) {
        const Vec3i off{i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1};
        if (i != 13) occ[i] = cells_.contains(cell + off);
    }
    return reconnectsLocally(occ);
}

// Searches per configuration before the articulation points are computed instead: a replay asks
// about one cube per configuration, a view of the cubes that can move about every cube. Where every
// search gives up (long loops and corridors), a configuration costs its searches on top of the
// articulation points: up to about 1.25 times what they alone cost with one question, about twice
// with four or more.
constexpr int kSearchesPerConfiguration = 4;
// Vectors of lattices move them when they grow, rather than copy them.
static_assert(std::is_nothrow_move_constructible_v<Lattice> && std::is_nothrow_move_assignable_v<Lattice>);

void Lattice::computeArticulationPoints() const
{
    articulationPoints(
        static_cast<int>(cubes_.size()),
        [&](int u, int k) {
            const int v = cells_.find(cubes_[u].cell + kFaceDirections[k]);
            return v == CellMap::kNone ? -1 : v;
        },
        articulation_);
    articulationValid_ = true;
}

bool Lattice::staysConnectedWithout(int id) const
{
    const int index = indexOf(id);
    if (index == CellMap::kNone) return false;
    // A local detour around the cell proves it is no articulation point.
    if (locallyReconnects(cubes_[index].cell)) return true;
    if (!articulationValid_ && searches_.since_change < kSearchesPerConfiguration) {
        ++searches_.since_change;
        const int n = static_cast<int>(cubes_.size());
        searches_.search.resize(n);
        const int joined = searches_.search.joinedWithout(
            index,
            [&](int u, int k) {
                const int v = cells_.find(cubes_[static_cast<std::size_t>(u)].cell + kFaceDirections[k]);
                return v == CellMap::kNone ? -1 : v;
            },
            n / 4 + 64);
        if (joined >= 0) return joined == 1;
    }
    if (!articulationValid_) computeArticulationPoints();
    return !articulation_[index];
}

std::optional<std::pair<Vec3i, Vec3i>> Lattice::bounds() const
{
    if (cubes_.empty()) return std::nullopt;
    Vec3i lo = cubes_.front().cell, hi = lo;
    for (const Cube& c : cubes_)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], c.cell[k]);
            hi[k] = std::max(hi[k], c.cell[k]);
        }
    return std::make_pair(lo, hi);
}

bool Lattice::operator==(const Lattice& o) const
{
    if (size() != o.size()) return false;
    for (const Cube& c : cubes_) {
        const Cube* other = o.find(c.id);
        if (!other || !(*other == c)) return false;
    }
    return true;
}

} // namespace evmc::core
