#include "planner_step_check.h"

#include <algorithm>
#include <limits>

#include "evmc/core/articulation_points.h"

namespace evmc::core::planner_detail {

StepCheck::StepCheck(const Grid& g)
{
    // Flat offsets of the 3x3x3 block around a cell (the grid is dense, so they are the same
    // everywhere).
    const Vec3i o = g.cell(0);
    int k = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) near_[k++] = g.index(o + Vec3i{dx, dy, dz}) - g.index(o);
    stamp_.assign(static_cast<std::size_t>(g.size()), 0);
    colour_.assign(static_cast<std::size_t>(g.size()), 0);
    auto local = [](int x, int y, int z) { return x + kSide * (y + kSide * z); };
    for (int z = 0; z < kSide; ++z)
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) {
                const auto i = static_cast<std::size_t>(local(x, y, z));
                region_[i] = g.index(o + Vec3i{x - kRegion, y - kRegion, z - kRegion}) - g.index(o);
                const std::array<Vec3i, 6> next{Vec3i{x + 1, y, z}, Vec3i{x - 1, y, z}, Vec3i{x, y + 1, z},
                                                Vec3i{x, y - 1, z}, Vec3i{x, y, z + 1}, Vec3i{x, y, z - 1}};
                for (std::size_t f = 0; f < 6; ++f) {
                    const Vec3i& v = next[f];
                    const bool inside = v.x >= 0 && v.x < kSide && v.y >= 0 && v.y < kSide && v.z >= 0 && v.z < kSide;
                    regionNext_[i][f] = inside ? local(v.x, v.y, v.z) : -1;
                }
            }
}

bool StepCheck::reconnectsAround(const Grid& g, int c) const
{
    bool occ[27] = {};
    for (int k = 0; k < 27; ++k) occ[k] = k != 13 && g.occupied(c + near_[k]);
    return reconnectsLocally(occ);
}

bool StepCheck::leavesConnected(const Grid& g, int c, std::size_t /*cubes*/)
{
    ++checks_;
    bool occ[27] = {};
    for (int k = 0; k < 27; ++k) occ[k] = k != 13 && g.occupied(c + near_[k]);
    if (reconnectsLocally(occ)) return true;
    return wider(g, c);
}

bool StepCheck::leavesConnectedAfter(const Grid& g, int c, std::size_t cubes, const Moved* moved, std::size_t count)
{
    ++checks_;
    bool occ[27] = {};
    for (int k = 0; k < 27; ++k) occ[k] = k != 13 && g.occupied(c + near_[k]);
    if (reconnectsLocally(occ)) return true;
    if (count > kMaxMoved) return wider(g, c);
    // The known configuration without the cube at c: every moved cube back on its `was` cell. From
    // there each is taken off (where a way round it shows) and put down on its `now` cell next to
    // another cube; what is left is this configuration without the cube at c.
    std::array<int, 2 * kMaxMoved + 1> cell{};
    std::array<bool, 2 * kMaxMoved + 1> value{};
    std::size_t overrides = 0;
    auto set = [&](int at, bool v) {
        for (std::size_t i = 0; i < overrides; ++i)
            if (cell[i] == at) {
                value[i] = v;
                return;
            }
        cell[overrides] = at;
        value[overrides++] = v;
    };
    auto occupied = [&](int at) {
        for (std::size_t i = 0; i < overrides; ++i)
            if (cell[i] == at) return value[i];
        return g.occupied(at);
    };
    set(c, false);
    for (std::size_t m = 0; m < count; ++m) {
        if (moved[m].was < 0) return wider(g, c);
        if (moved[m].was != moved[m].now) set(moved[m].now, false);
    }
    for (std::size_t m = 0; m < count; ++m)
        if (moved[m].was != moved[m].now) set(moved[m].was, true);
    for (std::size_t m = 0; m < count; ++m) {
        const int x = moved[m].was;
        if (x == moved[m].now) continue;
        for (int k = 0; k < 27; ++k) occ[k] = k != 13 && occupied(x + near_[k]);
        if (!reconnectsLocally(occ) && !joinsNear(x, occupied)) return wider(g, c);
        set(x, false);
    }
    // A moved cube with no other cube beside it here is cut off from the rest: no pass needed.
    if (cubes > 2)
        for (std::size_t m = 0; m < count; ++m) {
            const int y = moved[m].now;
            bool alone = true;
            for (int f : g.faceOffsets()) alone = alone && (y + f == c || !g.occupied(y + f));
            if (alone) return false;
        }
    for (std::size_t m = 0; m < count; ++m) {
        const int y = moved[m].now;
        if (y == moved[m].was) continue;
        bool joined = false;
        for (int f : g.faceOffsets()) joined = joined || occupied(y + f);
        if (!joined) return wider(g, c);
        set(y, true);
    }
    return true;
}

bool StepCheck::pass(const Grid& g, int c)
{
    // One breadth-first search from each of c's neighbours, a cell of each in turn; where two meet,
    // their pieces are one. The configuration is connected with the cube at c (the local checks
    // assume it too), so every piece left without it holds one of its neighbours: once all have
    // met, nothing is cut off, and a piece whose searches have all run dry before meeting the rest
    // is cut off. So the smallest piece decides: a few cubes hanging on the one at c are told
    // after a few cells, not after a pass over all cubes (session 11; it was a third of the
    // journeys pass's time on JWST).
    ++passes_;
    if (++epoch_ == std::numeric_limits<int>::max()) { // a stale mark would join pieces that are not
        std::fill(stamp_.begin(), stamp_.end(), 0);
        epoch_ = 1;
    }
    stamp_[static_cast<std::size_t>(c)] = epoch_;
    std::array<std::size_t, 6> group{};
    std::size_t lanes = 0;
    for (int f : g.faceOffsets()) {
        const int q = c + f;
        if (!g.occupied(q)) continue;
        lane_[lanes].clear();
        lane_[lanes].push_back(q);
        head_[lanes] = 0;
        stamp_[static_cast<std::size_t>(q)] = epoch_;
        colour_[static_cast<std::size_t>(q)] = static_cast<std::uint8_t>(lanes);
        group[lanes] = lanes;
        ++lanes;
    }
    std::size_t pieces = lanes;
    if (pieces <= 1) return true;
    auto find = [&group](std::size_t k) {
        while (group[k] != k) k = group[k];
        return k;
    };
    for (bool any = true; any;) {
        any = false;
        for (std::size_t k = 0; k < lanes; ++k) {
            if (head_[k] == lane_[k].size()) continue;
            any = true;
            const int q = lane_[k][head_[k]++];
            ++visited_;
            for (int f : g.faceOffsets()) {
                const int r = q + f;
                if (r == c || !g.occupied(r)) continue;
                const std::size_t ur = static_cast<std::size_t>(r);
                if (stamp_[ur] == epoch_) {
                    const std::size_t a = find(k), b = find(colour_[ur]);
                    if (a != b) {
                        group[a] = b;
                        if (--pieces == 1) return true;
                    }
                    continue;
                }
                stamp_[ur] = epoch_;
                colour_[ur] = static_cast<std::uint8_t>(k);
                lane_[k].push_back(r);
            }
            if (head_[k] < lane_[k].size()) continue;
            // This search ran dry: its piece is cut off once every search of it has.
            const std::size_t a = find(k);
            bool dry = true;
            for (std::size_t m = 0; m < lanes && dry; ++m) dry = find(m) != a || head_[m] == lane_[m].size();
            if (dry) return false;
        }
    }
    return pieces == 1;
}

std::size_t StepCheck::applyTrip(Problem& p, const std::vector<Step>& steps, const Moved* moved, std::size_t count,
                                 int* connectedOut)
{
    std::size_t done = 0;
    int connected = -1; // not checked yet
    for (; done < steps.size(); ++done) {
        const Step& s = steps[done];
        // One cube's trip only: the check once per trip holds for nothing else.
        if (s.slot != steps.front().slot || p.cell_of[s.slot] != s.from) break;
        bool trav = false;
        if (p.grid.legal(s.from, s.move, &trav) != s.to || trav != s.traversal) break;
        if (connected < 0)
            connected = (moved ? leavesConnectedAfter(p.grid, s.from, p.cell_of.size(), moved, count)
                               : leavesConnected(p.grid, s.from, p.cell_of.size()))
                            ? 1
                            : 0;
        if (connected == 0) break;
        p.move(s);
    }
    if (connectedOut) *connectedOut = connected;
    return done;
}

} // namespace evmc::core::planner_detail
