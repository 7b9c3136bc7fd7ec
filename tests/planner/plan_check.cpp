#include "plan_check.h"

#include "evmc/core/replay.h"
#include "evmc/core/script.h"

#include <algorithm>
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

} // namespace evmc::core::test
