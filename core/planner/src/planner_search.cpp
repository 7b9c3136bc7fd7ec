// The search for small cases: weighted A* over single maneuvers, bounded by the best plan known.
//
// A cube off the target must move at least to the nearest target cell, and one maneuver changes a
// cube's cell by at most one along any axis and by at most two in L1 (a pivot moves it diagonally),
// so max(Linf, ceil(L1 / 2)) summed over the cubes off the target bounds the remaining maneuvers
// from below; that bound prunes. The guiding estimate measures to the unfilled target cells only.
#include "planner_problem.h"

#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <queue>
#include <unordered_map>

namespace evmc::core::planner_detail {

std::atomic<std::size_t> searchNodeCells{0};

namespace {

struct Node {
    int parent = -1;
    Step step;
    int g = 0;
};

class Search {
public:
    Search(Problem& p, Watch& w) : p_(p), watch_(w), n_(static_cast<int>(p.cell_of.size()))
    {
        for (int c = 0; c < p.grid.size(); ++c)
            if (p.want[c] >= 0) targets_.push_back(c);
    }

    // Returns a plan shorter than `limit` steps that ends with at least `goalMatched` cubes in
    // place, or an empty vector. Only cubes with active[slot] move (all when empty).
    std::vector<Step> run(int limit, double weight, double deadline_s, std::size_t maxNodes, int goalMatched,
                          const std::vector<char>& active = {});

private:
    // A hash of where the cubes that move stand (the others stand where they did): a random
    // number per (cell, type), made from the two (splitmix64), XORed over the movers.
    std::uint64_t key(const int* cells) const
    {
        std::uint64_t h = 0;
        for (int s : movers_) {
            std::uint64_t z = static_cast<std::uint64_t>(cells[s]) * 8 + static_cast<std::uint64_t>(p_.type_of[s] & 7) +
                              0x9e3779b97f4a7c15ULL;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            h ^= z ^ (z >> 31);
        }
        return h;
    }
    int lb(int a, int b) const
    {
        const Vec3i d = p_.grid.cell(a) - p_.grid.cell(b);
        const int ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
        return std::max({ax, ay, az, (ax + ay + az + 1) / 2});
    }
    // Lower bound (to any target cell of the type) and guide (to unfilled ones) of the current grid.
    void estimate(const int* cells, int& bound, int& guide) const
    {
        bound = guide = 0;
        for (int s = 0; s < n_; ++s) {
            const int c = cells[s];
            if (p_.want[c] == p_.type_of[s]) continue;
            int b = 1 << 20, gd = 1 << 20;
            for (int t : targets_) {
                if (p_.want[t] != p_.type_of[s]) continue;
                const int d = lb(c, t);
                b = std::min(b, d);
                const int holder = p_.grid.at(t);
                if (holder < 0 || p_.type_of[holder] != p_.want[t]) gd = std::min(gd, d);
            }
            bound += b;
            guide += std::min(gd, b + 4);
        }
    }
    void load(const int* cells)
    {
        for (int s = 0; s < n_; ++s) p_.grid.clear(p_.cell_of[s]);
        for (int s = 0; s < n_; ++s) {
            p_.cell_of[s] = cells[s];
            p_.grid.set(cells[s], s);
        }
    }

    Problem& p_;
    Watch& watch_;
    int n_;
    std::vector<int> targets_;
    std::vector<int> movers_; // the slots that may move in this run
};

std::vector<Step> Search::run(int limit, double weight, double deadline_s, std::size_t maxNodes, int goalMatched,
                              const std::vector<char>& active)
{
    std::vector<Node> nodes;
    // Per node the cells of the movers only: the others never move. At 10,000 cubes a node of all
    // the cells took 40 kB, and the 5,000 nodes of searchOneMore() 200 MB (the planner's peak).
    movers_.clear();
    for (int s = 0; s < n_; ++s)
        if (active.empty() || active[s]) movers_.push_back(s);
    const std::size_t width = movers_.size();
    searchNodeCells = width;
    std::vector<int> pool; // width cells per node
    auto keep = [&](const std::vector<int>& all) {
        for (int s : movers_) pool.push_back(all[static_cast<std::size_t>(s)]);
    };
    std::unordered_map<std::uint64_t, int> bestG;
    using Item = std::pair<double, int>; // f, node
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;

    const std::vector<int> home = p_.cell_of;
    nodes.push_back({});
    keep(home);
    bestG[key(home.data())] = 0;
    {
        int b, gd;
        estimate(home.data(), b, gd);
        open.push({weight * gd, 0});
    }
    std::vector<int> cells = home;
    std::vector<Step> result;
    int expanded = 0;
    while (!open.empty()) {
        const int id = open.top().second;
        open.pop();
        if ((++expanded & 15) == 0 && (watch_.cpu() > deadline_s || !watch_.poll(n_, limit))) break;
        if (nodes.size() > maxNodes) break;
        const int g = nodes[id].g;
        for (std::size_t k = 0; k < width; ++k)
            cells[static_cast<std::size_t>(movers_[k])] = pool[static_cast<std::size_t>(id) * width + k];
        if (bestG[key(cells.data())] < g) continue;
        load(cells.data());
        if (p_.countMatched() >= goalMatched) {
            for (int k = id; k > 0; k = nodes[k].parent) result.push_back(nodes[k].step);
            std::reverse(result.begin(), result.end());
            break;
        }
        const std::vector<char> art = articulationPoints(p_.grid, p_.cell_of);
        for (int s = 0; s < n_; ++s) {
            if (art[s] || (!active.empty() && !active[s])) continue;
            const int from = cells[s];
            p_.grid.clear(from);
            for (int m = 0; m < 6; ++m) {
                bool trav = false;
                const int to = p_.grid.legal(from, m, &trav);
                if (to < 0) continue;
                cells[s] = to;
                p_.grid.set(to, s);
                int b, gd;
                estimate(cells.data(), b, gd);
                p_.grid.clear(to);
                const int ng = g + 1;
                if (ng + b < limit) {
                    const std::uint64_t k = key(cells.data());
                    auto it = bestG.find(k);
                    if (it == bestG.end() || it->second > ng) {
                        bestG[k] = ng;
                        const int child = static_cast<int>(nodes.size());
                        nodes.push_back({id, Step{s, from, to, static_cast<std::uint8_t>(m), trav}, ng});
                        keep(cells);
                        // Traversals count a little against a node, so ties prefer pivots.
                        open.push({ng + weight * gd + (trav ? 0.01 : 0.0), child});
                    }
                }
                cells[s] = from;
            }
            p_.grid.set(from, s);
        }
    }
    load(home.data());
    return result;
}

} // namespace

bool searchShorter(Problem& p, std::vector<Step>& best, double budget_s, Watch& watch)
{
    Search search(p, watch);
    const double deadline = watch.cpu() + budget_s;
    bool improved = false;
    // Greedier weightings first: they find shorter plans quickly; the later ones tighten.
    for (double weight : {3.0, 2.0, 1.5, 1.2}) {
        if (watch.cpu() > deadline || watch.cancelled()) break;
        std::vector<Step> plan =
            search.run(static_cast<int>(best.size()), weight, deadline, 3'000'000, static_cast<int>(p.cell_of.size()));
        if (!plan.empty() && plan.size() < best.size()) {
            best = std::move(plan);
            improved = true;
        }
    }
    return improved;
}

bool searchOneMore(Problem& p, std::vector<Step>& out, int maxSteps, std::size_t maxNodes, Watch& watch)
{
    // Only cubes near the unfilled target cells or off the target take part: the puzzles left at
    // the end are local (a pocket whose entry needs a support that is not there).
    const Grid& g = p.grid;
    std::vector<Vec3i> hot;
    for (int c = 0; c < g.size(); ++c) {
        if (p.want[c] < 0) continue;
        const int holder = g.at(c);
        if (holder < 0 || !p.matched(holder)) hot.push_back(g.cell(c));
    }
    // Its estimate costs (cubes off the target) x (target cells) per node: an endgame tool only.
    if (hot.size() > 12) return false;
    const int n = static_cast<int>(p.cell_of.size());
    std::vector<char> active(n, 0);
    for (int s = 0; s < n; ++s) {
        if (!p.matched(s)) {
            active[s] = 1;
            continue;
        }
        const Vec3i c = g.cell(p.cell_of[s]);
        for (const Vec3i& h : hot) {
            const Vec3i d = c - h;
            if (std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) <= 2) {
                active[s] = 1;
                break;
            }
        }
    }
    Search search(p, watch);
    std::vector<Step> plan = search.run(maxSteps, 2.0, watch.cpu() + 0.3, maxNodes, p.countMatched() + 1, active);
    if (plan.empty()) return false;
    // The constructive method never seals a cavity (nothing could fill it again); neither may this.
    auto cavities = [&] {
        const std::vector<char> outside = outsideCells(g);
        int sealed = 0;
        for (int c = 0; c < g.size(); ++c) sealed += p.want[c] >= 0 && !g.occupied(c) && !outside[c];
        return sealed;
    };
    const int before = cavities();
    for (const Step& st : plan) p.move(st);
    if (cavities() > before) {
        for (auto it = plan.rbegin(); it != plan.rend(); ++it) p.undo(*it);
        return false;
    }
    out.insert(out.end(), plan.begin(), plan.end());
    return true;
}

} // namespace evmc::core::planner_detail
