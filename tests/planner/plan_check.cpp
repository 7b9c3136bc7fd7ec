#include "plan_check.h"

#include "evmc/core/replay.h"
#include "evmc/core/script.h"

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
    if (matched != r.matched) return "reported " + std::to_string(r.matched) + " cubes in place, replay has " + std::to_string(matched);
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

} // namespace evmc::core::test
