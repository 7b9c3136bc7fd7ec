// The constructive method's last resort for a pocket nothing reaches: a bounded search over the
// cubes around it (those in place may step aside and come back), with a cube off the target first
// brought next to it.
#include "planner_constructive.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace evmc::core::planner_detail {

namespace {

int chebyshev(const Vec3i& a, const Vec3i& b)
{
    const Vec3i d = a - b;
    return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
}

std::uint64_t mix(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

int cavityCount(const Problem& p)
{
    const std::vector<char> outside = outsideCells(p.grid);
    int n = 0;
    for (int c = 0; c < p.grid.size(); ++c) n += p.want[c] >= 0 && !p.grid.occupied(c) && !outside[c];
    return n;
}

} // namespace

std::vector<std::vector<int>> Constructive::pocketGroups() const
{
    // The unfilled cells, grouped into pockets (cells within one of each other, Chebyshev).
    const Grid& g = p_.grid;
    std::vector<int> holes;
    for (int c = 0; c < g.size(); ++c)
        if (p_.want[c] >= 0 && (!g.occupied(c) || !p_.matched(g.at(c)))) holes.push_back(c);
    std::vector<int> group(holes.size(), -1);
    std::vector<std::vector<int>> groups;
    for (std::size_t h = 0; h < holes.size(); ++h) {
        if (group[h] >= 0) continue;
        std::vector<std::size_t> queue{h};
        group[h] = static_cast<int>(groups.size());
        for (std::size_t k = 0; k < queue.size(); ++k)
            for (std::size_t o = 0; o < holes.size(); ++o)
                if (group[o] < 0 && chebyshev(g.cell(holes[queue[k]]), g.cell(holes[o])) <= 1) {
                    group[o] = group[h];
                    queue.push_back(o);
                }
        groups.emplace_back();
        for (std::size_t k : queue) groups.back().push_back(holes[k]);
    }
    return groups;
}

std::uint64_t Constructive::surroundings(const std::vector<int>& cells) const
{
    // What stands in the 5 x 5 x 5 block round each cell: empty, in place or not.
    const Grid& g = p_.grid;
    std::uint64_t signature = 0;
    for (int cell : cells) {
        const Vec3i v = g.cell(cell);
        for (int dz = -2; dz <= 2; ++dz)
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const Vec3i q = v + Vec3i{dx, dy, dz};
                    if (!g.contains(q)) continue;
                    const int c = g.index(q);
                    const std::uint64_t state = !g.occupied(c) ? 0u : p_.matched(g.at(c)) ? 1u : 2u;
                    signature += mix(static_cast<std::uint64_t>(c) * 4 + state);
                }
    }
    return signature;
}

bool Constructive::pocket(int which)
{
    Grid& g = p_.grid;
    const std::vector<std::vector<int>> groups = pocketGroups();
    if (groups.empty()) return false;
    std::size_t holes = 0;
    for (const auto& group : groups) holes += group.size();
    constexpr std::size_t kMaxCells = 12;
    // The pockets in turn from `which`, skipping those whose surroundings are as they were when the
    // search last failed there (it would fail again).
    std::vector<Vec3i> pocketCells;
    std::vector<char> needType(maxType_ + 1, 0);
    std::uint64_t signature = 0;
    const int count = static_cast<int>(groups.size());
    for (int t = 0; t < count && pocketCells.empty(); ++t) {
        const std::vector<int>& group = groups[static_cast<std::size_t>((which + t) % count)];
        // The search is for the small pockets left at the end; a large one is the build's business.
        if (group.size() > kMaxCells) continue;
        signature = surroundings(group);
        if (failedPockets_.count(signature)) continue;
        for (int c : group) pocketCells.push_back(g.cell(c));
    }
    if (pocketCells.empty()) return false;
    for (const Vec3i& v : pocketCells) needType[p_.want[g.index(v)]] = 1;
    auto near = [&](int cell, int r) {
        const Vec3i v = g.cell(cell);
        for (const Vec3i& q : pocketCells)
            if (chebyshev(v, q) <= r) return true;
        return false;
    };
    // The cubes round the pocket (within one cell of it, Chebyshev) may step aside, and the cubes
    // off the target within two cells of it may come in; they stay within two cells of it.
    constexpr int kWalls = 1;
    constexpr int kWindow = 2;
    const int n = static_cast<int>(p_.cell_of.size());
    std::vector<int> active;
    bool supply = false;
    for (int s = 0; s < n; ++s) {
        const bool spare = !p_.matched(s) && needType[p_.type_of[s]];
        if (near(p_.cell_of[s], spare ? kWindow : kWalls)) {
            active.push_back(s);
            supply |= spare;
        }
    }
    // A cube off the target first comes next to the pocket (to a cell off the target, so the
    // search starts with one to place).
    std::vector<Step> staged;
    if (!supply) {
        std::vector<std::pair<int, int>> far; // distance to the pocket, slot
        const std::vector<char> art = articulationPoints(g, p_.cell_of);
        for (int s = 0; s < n; ++s) {
            if (p_.matched(s) || art[s] || !needType[p_.type_of[s]]) continue;
            int d = 1 << 20;
            for (const Vec3i& q : pocketCells) d = std::min(d, chebyshev(g.cell(p_.cell_of[s]), q));
            far.push_back({d, s});
        }
        std::sort(far.begin(), far.end());
        std::vector<Step> path;
        for (std::size_t k = 0; k < far.size() && k < 16 && staged.empty(); ++k) {
            const int s = far[k].second;
            if (forwardPath(
                    s, [&](int cell) { return p_.want[cell] < 0 && !seal_[cell] && near(cell, kWindow); }, path) &&
                !path.empty()) {
                staged = path;
                for (const Step& st : staged) p_.move(st);
                active.push_back(s);
            }
        }
        if (staged.empty()) {
            failedPockets_.insert(signature);
            return false;
        }
    }
    auto unstage = [&] {
        for (auto it = staged.rbegin(); it != staged.rend(); ++it) p_.undo(*it);
    };
    // Weighted A* over single maneuvers of the active cubes; the goal is one more of them in place
    // without a cavity sealed. Estimate: the cubes still to place, and how far the nearest cube
    // that must be placed is from the pocket.
    const int k = static_cast<int>(active.size());
    auto matchedNow = [&] {
        int m = 0;
        for (int s : active) m += p_.matched(s);
        return m;
    };
    const int goal = matchedNow() + 1;
    const int cavities = cavityCount(p_);
    std::vector<int> windowTargets;
    for (int c = 0; c < g.size(); ++c)
        if (p_.want[c] >= 0 && near(c, kWindow)) windowTargets.push_back(c);
    // Each cube not in place to the nearest empty target cell of its type near the pocket (the
    // move bound), at least the cubes still to place; the grid holds the state being scored.
    auto estimate = [&](int matched, const int* cells) {
        int sum = 0;
        for (int a = 0; a < k; ++a) {
            const int t = p_.type_of[active[a]];
            if (p_.want[cells[a]] == t) continue;
            int d = 1 << 10;
            for (int c : windowTargets) {
                if (p_.want[c] != t || g.occupied(c)) continue;
                const Vec3i v = g.cell(c) - g.cell(cells[a]);
                const int ax = std::abs(v.x), ay = std::abs(v.y), az = std::abs(v.z);
                d = std::min(d, std::max({ax, ay, az, (ax + ay + az + 1) / 2}));
            }
            sum += d;
        }
        return std::max(goal - matched, sum);
    };
    auto key = [&](const int* cells) {
        std::uint64_t h = 0;
        for (int a = 0; a < k; ++a)
            h ^= mix(static_cast<std::uint64_t>(cells[a]) * 64 + static_cast<std::uint64_t>(p_.type_of[active[a]]));
        return h;
    };
    struct Node {
        int parent;
        Step step;
        int g;
        int matched;
    };
    std::vector<Node> nodes;
    std::vector<int> pool;
    std::vector<int> home(k);
    for (int a = 0; a < k; ++a) home[a] = p_.cell_of[active[a]];
    nodes.push_back({-1, {}, 0, goal - 1});
    pool.insert(pool.end(), home.begin(), home.end());
    std::unordered_map<std::uint64_t, int> bestG{{key(home.data()), 0}};
    using Item = std::pair<int, int>; // f (doubled), node
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    open.push({2 * estimate(goal - 1, home.data()), 0});
    auto load = [&](const int* cells) {
        for (int a = 0; a < k; ++a) g.clear(p_.cell_of[active[a]]);
        for (int a = 0; a < k; ++a) {
            p_.cell_of[active[a]] = cells[a];
            g.set(cells[a], active[a]);
        }
    };
    // Half a second a try, and never past the attempt's deadline. The end game (a handful of
    // cells left to fill in all) gets a deeper search, up to 2 s but at most an eighth of the time
    // the attempt has left: there the pockets left are the ones every cheaper repair has failed
    // on. (With 2 s whatever was left, a typed 30-cube pair at a 1 s budget stopped at 28 of 30.)
    if (timeUp()) return false;
    const double left = s_.deadline_cpu_s > 0 ? replayDeadline() - watch_.cpu() : 1e9;
    const bool endGame = holes <= kEndGameCells && left / 8 > 0.5;
    const std::size_t maxNodes = endGame ? 250'000 : 50'000;
    const int maxDepth = endGame ? 30 : 20;
    const double seconds = endGame ? std::min(2.0, left / 8) : 0.5;
    const double deadline =
        s_.deadline_cpu_s > 0 ? std::min(watch_.cpu() + seconds, replayDeadline()) : watch_.cpu() + seconds;
    std::vector<int> cells(k);
    std::vector<Step> found;
    int expanded = 0;
    while (!open.empty() && nodes.size() < maxNodes) {
        const int id = open.top().second;
        open.pop();
        if (++expanded > 1 && watch_.cpu() > deadline) break;
        const Node node = nodes[id];
        std::copy(pool.begin() + static_cast<std::ptrdiff_t>(id) * k,
                  pool.begin() + static_cast<std::ptrdiff_t>(id + 1) * k, cells.begin());
        if (bestG[key(cells.data())] < node.g) continue;
        load(cells.data());
        if (node.matched >= goal && cavityCount(p_) <= cavities) {
            for (int q = id; q > 0; q = nodes[q].parent) found.push_back(nodes[q].step);
            std::reverse(found.begin(), found.end());
            break;
        }
        if (node.g >= maxDepth) continue;
        const std::vector<char> art = articulationPoints(g, p_.cell_of);
        for (int a = 0; a < k; ++a) {
            const int s = active[a];
            if (art[s]) continue;
            const int from = cells[a];
            g.clear(from);
            for (int m = 0; m < 6; ++m) {
                bool trav = false;
                const int to = g.legal(from, m, &trav);
                if (to < 0 || !near(to, kWindow)) continue;
                cells[a] = to;
                g.set(to, s);
                const int matched = node.matched - (p_.want[from] == p_.type_of[s]) + (p_.want[to] == p_.type_of[s]);
                const std::uint64_t h = key(cells.data());
                auto it = bestG.find(h);
                if (it == bestG.end() || it->second > node.g + 1) {
                    bestG[h] = node.g + 1;
                    nodes.push_back({id, Step{s, from, to, static_cast<std::uint8_t>(m), trav}, node.g + 1, matched});
                    pool.insert(pool.end(), cells.begin(), cells.end());
                    open.push({2 * (node.g + 1) + 4 * estimate(matched, cells.data()) + (trav ? 1 : 0),
                               static_cast<int>(nodes.size()) - 1});
                }
                g.clear(to);
                cells[a] = from;
            }
            g.set(from, s);
        }
    }
    load(home.data());
    unstage();
    if (found.empty()) {
        failedPockets_.insert(signature);
        return false;
    }
    std::vector<Step> all = staged;
    all.insert(all.end(), found.begin(), found.end());
    return commit(all);
}

} // namespace evmc::core::planner_detail
