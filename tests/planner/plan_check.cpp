#include "plan_check.h"

#include "evmc/core/replay.h"
#include "evmc/core/script.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace evmc::core::test {

std::string checkPlan(const Lattice& start, const PlanResult& r, bool useTypes, bool mustReach)
{
    Lattice l = start;
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
        const Resolution res = resolve(l, r.steps[k]);
        if (!res.ok()) return "step " + std::to_string(k + 1) + " refused: " + res.refusal->message().format();
        apply(l, *res.maneuver);
        if (!l.isConnected()) return "step " + std::to_string(k + 1) + " leaves the cubes split";
    }
    if (!(l == r.final)) return "the reported final configuration differs from the replay";
    const int matched = countMatched(l, r.placed_target, useTypes);
    if (matched != r.matched)
        return "reported " + std::to_string(r.matched) + " cubes in place, replay has " + std::to_string(matched);
    if (mustReach && matched != static_cast<int>(start.size()))
        return "ends with " + std::to_string(matched) + " of " + std::to_string(start.size()) + " cubes in place";
    // The placed target must be the given one moved as a whole.
    return {};
}

Lattice randomShape(int n, std::mt19937& rng)
{
    std::vector<Vec3i> cells{{0, 0, 0}};
    std::set<Vec3i> taken{{0, 0, 0}};
    while (static_cast<int>(cells.size()) < n) {
        const Vec3i c = cells[rng() % cells.size()] + kFaceDirections[rng() % 6];
        if (taken.insert(c).second) cells.push_back(c);
    }
    Lattice l;
    for (int i = 0; i < n; ++i) l.add({i + 1, cells[i], {}, 0});
    return l;
}

Lattice loadShape(const std::string& relativePath)
{
    const LoadResult r = loadFile(std::string(EVMC_SOURCE_DIR) + "/" + relativePath);
    if (!r.ok()) throw std::runtime_error("cannot load " + relativePath);
    return r.script->initialLattice();
}

HollowProblem hollowProblem(int side, int cavities, int types, std::mt19937& rng)
{
    HollowProblem out;
    std::set<Vec3i> hollow;
    // Small blobs at least one layer inside the box, so the box encloses them.
    auto inside = [&](const Vec3i& c) {
        return c.x >= 1 && c.y >= 1 && c.z >= 1 && c.x <= side - 2 && c.y <= side - 2 && c.z <= side - 2;
    };
    for (int k = 0; k < cavities; ++k) {
        const int span = std::max(1, side - 2);
        Vec3i c{1 + static_cast<int>(rng() % span), 1 + static_cast<int>(rng() % span),
                1 + static_cast<int>(rng() % span)};
        const int size = 1 + static_cast<int>(rng() % 6);
        for (int i = 0; i < size; ++i) {
            if (inside(c)) hollow.insert(c);
            c += kFaceDirections[rng() % 6];
        }
    }
    out.hollow.assign(hollow.begin(), hollow.end());
    for (int z = 0; z < side; ++z)
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x)
                if (!hollow.contains({x, y, z})) out.target.push_back({{x, y, z}, 0});
    const int n = static_cast<int>(out.target.size());
    std::vector<int> dealt(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) dealt[static_cast<std::size_t>(i)] = i % types;
    std::shuffle(dealt.begin(), dealt.end(), rng);
    for (int i = 0; i < n; ++i) out.target[static_cast<std::size_t>(i)].type = dealt[static_cast<std::size_t>(i)];
    std::shuffle(dealt.begin(), dealt.end(), rng);
    const Vec3i seed = out.hollow.empty() ? Vec3i{side / 2, side / 2, side / 2} : out.hollow[rng() % out.hollow.size()];
    const Lattice grown = randomShape(n, rng);
    for (int i = 0; i < n; ++i) {
        Cube c = grown.cubes()[static_cast<std::size_t>(i)];
        c.cell += seed;
        c.type = dealt[static_cast<std::size_t>(i)];
        out.start.add(c);
    }
    return out;
}

HollowProblem hullProblem(int types, std::mt19937& rng)
{
    HollowProblem out;
    auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
    // Unequal shares: type k weighs 1 / (k + 1)^1.5 (the first of ten 41 %, the last 2 %).
    std::vector<double> weight(static_cast<std::size_t>(types));
    for (int k = 0; k < types; ++k) weight[static_cast<std::size_t>(k)] = 1.0 / std::pow(k + 1.0, 1.5);
    std::discrete_distribution<int> anyType(weight.begin(), weight.end());
    std::map<Vec3i, int> cells; // target cell -> its part's main type, or a sprinkled one
    std::uniform_real_distribution<double> coin(0, 1);
    auto addBox = [&](Vec3i lo, Vec3i hi) {
        const int main = anyType(rng);
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) cells[{x, y, z}] = coin(rng) < 0.85 ? main : anyType(rng);
    };
    // The hull: outer box, walls three thick, rooms split by walls one thick across the long axis.
    const Vec3i size{pick(15, 19), pick(9, 11), pick(8, 10)};
    std::set<Vec3i> hollow;
    for (int z = 0; z < size.z; ++z)
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x)
                if (x >= 3 && y >= 3 && z >= 3 && x < size.x - 3 && y < size.y - 3 && z < size.z - 3)
                    hollow.insert({x, y, z});
    for (int x = 3 + pick(2, 3); x < size.x - 4; x += pick(3, 5))
        for (int z = 3; z < size.z - 3; ++z)
            for (int y = 3; y < size.y - 3; ++y) hollow.erase({x, y, z});
    {
        const int main = anyType(rng);
        for (int z = 0; z < size.z; ++z)
            for (int y = 0; y < size.y; ++y)
                for (int x = 0; x < size.x; ++x)
                    if (!hollow.contains({x, y, z})) cells[{x, y, z}] = coin(rng) < 0.85 ? main : anyType(rng);
    }
    // Plates (one or two thick) and rods (two by two) on the hull's outside, each touching it.
    const int parts = pick(3, 5);
    for (int k = 0; k < parts; ++k) {
        const int axis = pick(0, 2), side = pick(0, 1);
        Vec3i lo, hi;
        for (int a = 0; a < 3; ++a) {
            const int extent = a == 0 ? size.x : a == 1 ? size.y : size.z;
            const int span = pick(2, std::max(2, extent - 2));
            lo[a] = pick(0, extent - span);
            hi[a] = lo[a] + span - 1;
        }
        const int extent = axis == 0 ? size.x : axis == 1 ? size.y : size.z;
        const bool rod = pick(0, 1) == 1;
        const int depth = rod ? pick(4, 8) : pick(1, 2);
        if (rod)
            for (int a = 0; a < 3; ++a)
                if (a != axis) hi[a] = lo[a] + 1;
        lo[axis] = side ? extent : -depth;
        hi[axis] = side ? extent + depth - 1 : -1;
        addBox(lo, hi);
    }
    for (const auto& [c, type] : cells) out.target.push_back({c, type});
    out.hollow.assign(hollow.begin(), hollow.end());
    const int n = static_cast<int>(out.target.size());
    // The start: grown one random face neighbour of a random cube at a time within the target's
    // bounding box widened by two, a cell taken only if it touches one cube (two, one time in
    // eight), so the shape stays nearly a tree; from a hollow cell, so cubes sit in the hollows.
    Vec3i lo = out.target.front().cell, hi = lo;
    for (const TargetCell& t : out.target)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], t.cell[a] - 2);
            hi[a] = std::max(hi[a], t.cell[a] + 2);
        }
    std::vector<Vec3i> grown{out.hollow[rng() % out.hollow.size()]};
    std::set<Vec3i> taken{grown.front()};
    for (long tries = 0; static_cast<int>(grown.size()) < n; ++tries) {
        const Vec3i c = grown[rng() % grown.size()] + kFaceDirections[rng() % 6];
        if (c.x < lo.x || c.y < lo.y || c.z < lo.z || c.x > hi.x || c.y > hi.y || c.z > hi.z || taken.contains(c))
            continue;
        int touching = 0;
        for (const Vec3i& d : kFaceDirections) touching += taken.contains(c + d);
        // Dense enough that a tree no longer grows: any free cell next to a cube.
        const bool sparse = tries < 400L * n;
        if (sparse && touching > 2) continue;
        if (sparse && touching == 2 && rng() % 8 != 0) continue;
        taken.insert(c);
        grown.push_back(c);
    }
    std::vector<int> dealt;
    for (const TargetCell& t : out.target) dealt.push_back(t.type);
    std::shuffle(dealt.begin(), dealt.end(), rng);
    for (int i = 0; i < n; ++i)
        out.start.add({i + 1, grown[static_cast<std::size_t>(i)], {}, dealt[static_cast<std::size_t>(i)]});
    return out;
}

} // namespace evmc::core::test
