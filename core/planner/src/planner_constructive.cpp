// The constructive method: one cube at a time along a shortest legal path into an unfilled target
// cell. See planner.h for why every intermediate configuration stays connected.
#include "planner_problem.h"
#include "planner_trips.h"

#include <algorithm>
#include <deque>
#include <queue>

namespace evmc::core::planner_detail {

int Problem::countMatched() const
{
    int n = 0;
    for (std::size_t s = 0; s < cell_of.size(); ++s) n += matched(static_cast<int>(s));
    return n;
}

void Problem::move(const Step& s)
{
    grid.clear(s.from);
    grid.set(s.to, s.slot);
    cell_of[s.slot] = s.to;
}

void Problem::undo(const Step& s)
{
    grid.clear(s.to);
    grid.set(s.from, s.slot);
    cell_of[s.slot] = s.from;
}

void Problem::computeDepth(const std::vector<int>& targetCells)
{
    // Breadth-first inwards from the target cells that touch a non-target cell.
    depth.assign(grid.size(), -1);
    std::deque<int> queue;
    for (int c : targetCells) {
        bool surface = false;
        for (int f : grid.faceOffsets()) surface |= want[c + f] < 0;
        if (surface) {
            depth[c] = 0;
            queue.push_back(c);
        }
    }
    max_depth = 0;
    while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        max_depth = std::max(max_depth, depth[c]);
        for (int f : grid.faceOffsets()) {
            const int n = c + f;
            if (want[n] >= 0 && depth[n] < 0) {
                depth[n] = depth[c] + 1;
                queue.push_back(n);
            }
        }
    }
}

bool Watch::poll(int matched, int maneuvers)
{
    if (cancelled_) return false;
    if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) return !(cancelled_ = true);
    const double t = elapsed();
    if (options_.progress && t - lastReport_ >= 0.05) {
        lastReport_ = t;
        if (!options_.progress(PlanProgress{matched, total_, maneuvers, bestPlan_, t, cpu()}))
            return !(cancelled_ = true);
    }
    return true;
}

namespace {

struct Candidate {
    int cost = 0;
    int slot = -1;
    int first = -1; // the cell the cube moves to first
    int move = 0;   // the forward move into `first`
};

class Constructive {
public:
    Constructive(Problem& p, const ConstructiveSettings& s, Watch& w, std::vector<Step>& out)
        : p_(p), s_(s), watch_(w), out_(out), rng_(s.seed)
    {
        const int n = p.grid.size();
        dist_.assign(n, 0);
        stamp_.assign(n, 0);
        parent_.assign(n, -1);
        via_.assign(n, 0);
        for (int t : p.want) maxType_ = std::max(maxType_, t);
        excavated_.assign(n, 0);
        tabuUntil_.assign(n, 0);
        rank_ = p.depth;
        maxRank_ = p.max_depth;
        if (s.order == 7) {
            peelOrder();
        } else if (s.order > 0) {
            // Sweep: layers across the direction in turn, each layer row by row, so a cell fills
            // while the cells after it (above, and next in its layer) are still open.
            const Vec3i d = kFaceDirections[s.order - 1];
            const Vec3i a = kFaceDirections[((s.order - 1) / 2 * 2 + 2) % 6];
            const Vec3i b = kFaceDirections[((s.order - 1) / 2 * 2 + 4) % 6];
            std::vector<std::pair<std::array<int, 3>, int>> keyed;
            for (int c = 0; c < n; ++c)
                if (p.want[c] >= 0) {
                    const Vec3i v = p.grid.cell(c);
                    keyed.push_back({{dot(v, d), dot(v, a), dot(v, b)}, c});
                }
            std::sort(keyed.begin(), keyed.end());
            maxRank_ = static_cast<int>(keyed.size()) - 1;
            for (std::size_t k = 0; k < keyed.size(); ++k) rank_[keyed[k].second] = maxRank_ - static_cast<int>(k);
        }
    }

    bool run();
    bool capped() const { return capped_; }
    void peelOrder();

private:
    int jitter() { return s_.seed ? static_cast<int>(rng_() % static_cast<unsigned>(std::max(1, s_.jitter))) : 0; }
    void reverseSearch(int type, const std::vector<char>& art, std::vector<Candidate>& found, bool guarded);
    // Bit k set when a face neighbour along axis k is empty (`filled` counted as occupied).
    int openAxes(int cell, int filled) const;
    bool enterable(int cell, int filled) const;
    bool keepsNeighboursEnterable(int cell) const;
    bool forwardPath(int slot, const std::function<bool(int)>& goal, std::vector<Step>& path);
    bool pathFromSearch(const Candidate& c, std::vector<Step>& path);
    bool verify(int slot, std::vector<Step>& path);
    bool park(const std::vector<char>& art);
    bool excavate(const std::vector<char>& art);
    bool relocate(const std::vector<char>& art);
    bool migrate(const std::vector<char>& art);
    // Cubes that could come into `cell` with all others in place (a reverse search from it alone):
    // calls onCube(slot, firstCell, forwardMove) for each; false from it stops.
    template <class OnCube> void arrivals(int cell, OnCube&& onCube);
    bool fill(const std::vector<char>& art, bool guarded, std::vector<Step>& best);
    bool perturb(const std::vector<char>& art);
    bool loosen(int radius);
    bool trench(int which);
    static constexpr int kTrenches = 12;
    static constexpr int kLoosenings = 4;
    bool commit(const std::vector<Step>& path);
    int budget() const { return s_.move_cap > 0 ? s_.move_cap - static_cast<int>(out_.size()) : 1 << 30; }

    Problem& p_;
    const ConstructiveSettings& s_;
    Watch& watch_;
    std::vector<Step>& out_;
    std::mt19937 rng_;
    std::vector<int> dist_, stamp_, parent_; // the reverse searches'
    std::vector<std::uint8_t> via_;
    TripSearch trips_; // forward searches from one cube
    std::vector<char> seal_;
    std::vector<int> excavated_; // flat cell -> times a neighbour was moved away to open it
    std::vector<int> tabuUntil_; // flat cell -> not to be filled before this round
    int round_ = 0;
    std::vector<int> rank_; // flat cell -> priority of a target cell: higher fills first
    int maxRank_ = 0;       // flat cell -> filling it would cut empty target cells off (sealingCells)
    int epoch_ = 0;
    int maxType_ = 0;
    bool capped_ = false;
};

void Constructive::peelOrder()
{
    rank_ = peelRanks(p_, s_.keep_placed, s_.seed ? &rng_ : nullptr);
    maxRank_ = 0;
    for (int c = 0; c < p_.grid.size(); ++c)
        if (p_.want[c] >= 0) maxRank_ = std::max(maxRank_, rank_[c]);
}

int Constructive::openAxes(int cell, int filled) const
{
    const Grid& g = p_.grid;
    const auto& face = g.faceOffsets();
    int axes = 0;
    for (int k = 0; k < 6; ++k) {
        const int n = cell + face[k];
        if (n != filled && !g.occupied(n)) axes |= 1 << (k / 2);
    }
    return axes;
}

bool Constructive::enterable(int cell, int filled) const
{
    // A cube enters a cell either by a traversal (from D - j, with D - i empty) or by a pivot (with
    // D - i and D + j empty): both need two empty face neighbours on different axes.
    const int axes = openAxes(cell, filled);
    return axes != 0 && (axes & (axes - 1)) != 0;
}

bool Constructive::keepsNeighboursEnterable(int cell) const
{
    // Filling `cell` must not wall in an unfilled target cell next to it.
    const Grid& g = p_.grid;
    for (int f : g.faceOffsets()) {
        const int n = cell + f;
        if (p_.want[n] < 0 || enterable(n, cell)) continue;
        // An unfilled cell, or one held by a cube of the wrong type that must still get out
        // (leaving needs the same two empty neighbours as entering).
        if (!g.occupied(n) || !p_.matched(g.at(n))) return false;
    }
    return true;
}

void Constructive::reverseSearch(int type, const std::vector<char>& art, std::vector<Candidate>& found, bool guarded)
{
    // Dijkstra from every empty target cell of `type` at once, over the cells a travelling cube
    // could occupy with all cubes in place; a surplus cube whose cell is reached gets a candidate.
    ++epoch_;
    using Item = std::pair<int, int>; // cost, cell
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    const Grid& g = p_.grid;
    for (int c = 0; c < g.size(); ++c) {
        if (p_.want[c] != type || g.occupied(c)) continue;
        // Never seal target cells off, even when the guard is off: nothing would reach them again.
        if (tabuUntil_[c] > round_ || seal_[c] || (guarded && !keepsNeighboursEnterable(c))) continue;
        const int cost = s_.depth_weight * kMoveCost * (maxRank_ - rank_[c]);
        stamp_[c] = epoch_;
        dist_[c] = cost;
        parent_[c] = -1;
        queue.push({cost, c});
    }
    while (!queue.empty()) {
        const auto [cost, cell] = queue.top();
        queue.pop();
        if (cost != dist_[cell]) continue;
        for (int m = 0; m < 6; ++m) {
            g.movesInto(cell, m, [&](int dest, bool trav) {
                const int next = cost + kMoveCost + (trav ? kTraversalCost : 0) + jitter();
                const int slot = g.at(dest);
                if (slot >= 0) {
                    if (art[slot] || p_.matched(slot) || p_.type_of[slot] != type) return;
                    // Cube `slot` could come from `dest` to `cell` by the reverse move.
                    found.push_back({next, slot, cell, m ^ 1});
                    return;
                }
                if (stamp_[dest] == epoch_ && dist_[dest] <= next) return;
                stamp_[dest] = epoch_;
                dist_[dest] = next;
                parent_[dest] = cell;
                via_[dest] = static_cast<std::uint8_t>(m ^ 1); // forward: dest -> cell
                queue.push({next, dest});
            });
        }
    }
}

bool Constructive::pathFromSearch(const Candidate& c, std::vector<Step>& path)
{
    path.clear();
    int from = p_.cell_of[c.slot];
    path.push_back({c.slot, from, c.first, static_cast<std::uint8_t>(c.move), false});
    for (int cell = c.first; parent_[cell] >= 0; cell = parent_[cell])
        path.push_back({c.slot, cell, parent_[cell], via_[cell], false});
    return verify(c.slot, path);
}

bool Constructive::verify(int slot, std::vector<Step>& path)
{
    // The reverse search saw the cube's own cell as occupied: a path may lean on it, or a move may
    // turn from a traversal into a pivot once it is gone. Replay the path with the cell empty.
    Grid& g = p_.grid;
    const int home = p_.cell_of[slot];
    g.clear(home);
    bool ok = true;
    for (Step& st : path) {
        bool trav = false;
        if (g.legal(st.from, st.move, &trav) != st.to) {
            ok = false;
            break;
        }
        st.traversal = trav;
    }
    g.set(home, slot);
    return ok;
}

bool Constructive::forwardPath(int slot, const std::function<bool(int)>& goal, std::vector<Step>& path)
{
    const int reached = trips_.run(
        p_.grid, p_.cell_of[slot], [&](int cell, int) { return goal(cell); }, [&] { return jitter(); });
    path.clear();
    if (reached < 0) return false;
    path = trips_.path(slot, reached);
    return true;
}

bool Constructive::commit(const std::vector<Step>& path)
{
    if (static_cast<int>(path.size()) > budget()) {
        capped_ = true;
        return false;
    }
    for (const Step& st : path) {
        p_.move(st);
        out_.push_back(st);
    }
    return true;
}

bool Constructive::park(const std::vector<char>& art)
{
    // A cube on a target cell of another type may have nowhere of its own to go (its type's cells
    // held by others, and so on round): move it to the nearest cell off the target.
    std::vector<Step> path, best;
    for (std::size_t s = 0; s < p_.cell_of.size(); ++s) {
        const int slot = static_cast<int>(s);
        if (art[slot] || p_.matched(slot) || p_.want[p_.cell_of[slot]] < 0) continue;
        if (!forwardPath(
                slot, [&](int cell) { return p_.want[cell] < 0 && !seal_[cell]; }, path))
            continue;
        if (best.empty() || path.size() < best.size()) best = path;
    }
    return !best.empty() && commit(best);
}

bool Constructive::perturb(const std::vector<char>& art)
{
    // Nothing fills a target cell directly: move some cube a short random way and try again.
    std::vector<int> slots;
    for (std::size_t s = 0; s < p_.cell_of.size(); ++s)
        if (!art[s]) slots.push_back(static_cast<int>(s));
    std::shuffle(slots.begin(), slots.end(), rng_);
    std::vector<Step> path;
    for (int slot : slots) {
        const bool wasMatched = p_.matched(slot);
        auto goal = [&](int cell) {
            if (wasMatched && p_.want[cell] == p_.type_of[slot]) return true; // a swap at least
            return p_.want[cell] < 0 && !seal_[cell] && rng_() % 3 == 0;
        };
        if (forwardPath(slot, goal, path) && !path.empty()) return commit(path);
    }
    return false;
}

bool Constructive::trench(int which)
{
    // A cell left in a flat face (five neighbours filled) cannot be entered, nor can a cube there
    // leave: entering and leaving need two open sides on different axes. Take out the cubes along
    // the shortest way over the surface from it to an edge of the shape (a cell with two open
    // axes), from the edge inwards; refilled with the wall-in guard, the row then fills from the
    // inside out.
    const Grid& g = p_.grid;
    const auto& face = g.faceOffsets();
    std::vector<int> stuck;
    for (int c = 0; c < g.size(); ++c) {
        if (!g.usable(c)) continue;
        const bool hole = p_.want[c] >= 0 && (!g.occupied(c) || !p_.matched(g.at(c)));
        const bool trapped = p_.want[c] < 0 && g.occupied(c);
        if ((hole || trapped) && !enterable(c, -1)) stuck.push_back(c);
    }
    if (stuck.empty()) return false;
    const int h = stuck[static_cast<std::size_t>(which) % stuck.size()];
    // Breadth-first over cubes in place on the surface.
    ++epoch_;
    std::vector<int> queue{h};
    stamp_[h] = epoch_;
    parent_[h] = -1;
    int end = -1;
    for (std::size_t k = 0; k < queue.size() && end < 0; ++k) {
        const int c = queue[k];
        for (int f : face) {
            const int q = c + f;
            if (stamp_[q] == epoch_ || !g.occupied(q) || !p_.matched(g.at(q)) || openAxes(q, -1) == 0) continue;
            stamp_[q] = epoch_;
            parent_[q] = c;
            if (enterable(q, -1)) {
                end = q;
                break;
            }
            queue.push_back(q);
        }
    }
    if (end < 0) return false;
    std::vector<int> way; // edge first, inwards
    for (int c = end; c != h; c = parent_[c]) way.push_back(c);
    auto onWay = [&](int cell) {
        for (int c : way)
            for (int f : face)
                if (cell == c + f || cell == c) return true;
        return cell == h;
    };
    int moved = 0;
    std::vector<Step> path;
    for (int c : way) {
        const int slot = g.at(c);
        if (slot < 0) continue;
        if (articulationPoints(p_.grid, p_.cell_of)[slot]) break;
        seal_ = sealingCells(p_.grid, p_.want);
        auto goal = [&](int cell) { return p_.want[cell] < 0 && !seal_[cell] && !onWay(cell); };
        if (!forwardPath(slot, goal, path) || !commit(path)) break;
        ++moved;
    }
    // The cells taken out stay open for a while, so they refill after the stuck cell.
    for (int c : way) tabuUntil_[c] = round_ + 2;
    return moved > 0;
}

bool Constructive::loosen(int radius)
{
    // Stuck with a few cells left that no cube reaches (a pocket in a finished part): take the
    // cubes in place around them out of the target again, from the outside in, so the pocket opens
    // wide and fills anew (destroy and repair). Each call reaches further.
    const Grid& g = p_.grid;
    std::vector<Vec3i> holes;
    for (int c = 0; c < g.size(); ++c)
        if (p_.want[c] >= 0 && (!g.occupied(c) || !p_.matched(g.at(c)))) holes.push_back(g.cell(c));
    if (holes.empty()) return false;
    // The way out: from every hole the shortest way through any cells to an empty cell off the
    // target that is not cut off (where cubes roam); cubes within `radius` of the holes or of that
    // way (Chebyshev distance) are taken out.
    std::vector<Vec3i> dig = holes;
    {
        seal_ = sealingCells(p_.grid, p_.want);
        std::vector<char> outside(g.size(), 0);
        {
            // Empty cells joined to the border of the region.
            std::vector<int> queue;
            for (int c = 0; c < g.size(); ++c)
                if (g.usable(c) && !g.occupied(c))
                    for (int f : g.faceOffsets())
                        if (!g.usable(c + f)) {
                            outside[c] = 1;
                            queue.push_back(c);
                            break;
                        }
            for (std::size_t k = 0; k < queue.size(); ++k)
                for (int f : g.faceOffsets()) {
                    const int q = queue[k] + f;
                    if (g.usable(q) && !g.occupied(q) && !outside[q]) {
                        outside[q] = 1;
                        queue.push_back(q);
                    }
                }
        }
        for (const Vec3i& h0 : holes) {
            ++epoch_;
            const int h = g.index(h0);
            std::vector<int> queue{h};
            stamp_[h] = epoch_;
            parent_[h] = -1;
            int end = -1;
            for (std::size_t k = 0; k < queue.size() && end < 0; ++k)
                for (int f : g.faceOffsets()) {
                    const int q = queue[k] + f;
                    if (!g.usable(q) || stamp_[q] == epoch_) continue;
                    stamp_[q] = epoch_;
                    parent_[q] = queue[k];
                    if (outside[q] && p_.want[q] < 0) {
                        end = q;
                        break;
                    }
                    queue.push_back(q);
                }
            for (int c = end; c >= 0 && c != h; c = parent_[c]) dig.push_back(g.cell(c));
        }
    }
    auto nearHole = [&](int cell) {
        const Vec3i v = g.cell(cell);
        for (const Vec3i& h : dig) {
            const Vec3i d = v - h;
            if (std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) <= radius) return true;
        }
        return false;
    };
    std::vector<int> region;
    for (std::size_t s = 0; s < p_.cell_of.size(); ++s)
        if (p_.matched(static_cast<int>(s)) && nearHole(p_.cell_of[s])) region.push_back(static_cast<int>(s));
    // Outside first: shallow cells go before deep ones.
    std::sort(region.begin(), region.end(),
              [&](int a, int b) { return p_.depth[p_.cell_of[a]] < p_.depth[p_.cell_of[b]]; });
    int moved = 0;
    std::vector<Step> path;
    // A few cubes per cell left, more each call: enough to open a pocket, not to undo the work.
    const int most = std::min(static_cast<int>(region.size()), static_cast<int>(dig.size()) * 2 * radius);
    for (bool any = true; any && moved < most;) {
        any = false;
        const std::vector<char> art = articulationPoints(p_.grid, p_.cell_of);
        seal_ = sealingCells(p_.grid, p_.want);
        for (int slot : region) {
            if (art[slot] || !p_.matched(slot)) continue;
            auto goal = [&](int cell) { return p_.want[cell] < 0 && !seal_[cell] && !nearHole(cell); };
            if (!forwardPath(slot, goal, path) || !commit(path)) continue;
            ++moved;
            any = true;
            break;
        }
    }
    return moved > 0;
}

bool Constructive::fill(const std::vector<char>& art, bool guarded, std::vector<Step>& best)
{
    std::vector<char> emptyOfType(maxType_ + 1, 0);
    for (int c = 0; c < p_.grid.size(); ++c)
        if (p_.want[c] >= 0 && !p_.grid.occupied(c)) emptyOfType[p_.want[c]] = 1;
    std::vector<Candidate> found;
    std::vector<Step> path;
    best.clear();
    int bestCost = 1 << 30;
    for (int type = 0; type <= maxType_; ++type) {
        if (!emptyOfType[type]) continue;
        found.clear();
        reverseSearch(type, art, found, guarded);
        std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
        int tries = 0;
        bool any = false;
        for (const Candidate& c : found) {
            if (c.cost >= bestCost || ++tries > 40) break;
            if (pathFromSearch(c, path)) {
                best = path;
                bestCost = c.cost;
                any = true;
                break;
            }
        }
        if (any || found.empty()) continue;
        // The reverse search's paths all leaned on their own cube: search from the cubes.
        std::vector<int> tried;
        for (const Candidate& c : found) {
            if (std::find(tried.begin(), tried.end(), c.slot) != tried.end()) continue;
            if (tried.size() >= 12) break;
            tried.push_back(c.slot);
            auto goal = [&](int cell) {
                return p_.want[cell] == type && tabuUntil_[cell] <= round_ && !seal_[cell] &&
                       (!guarded || keepsNeighboursEnterable(cell));
            };
            if (!forwardPath(c.slot, goal, path)) continue;
            const int cost = static_cast<int>(path.size()) * kMoveCost +
                             s_.depth_weight * kMoveCost * (maxRank_ - rank_[path.back().to]);
            if (cost < bestCost) {
                best = path;
                bestCost = cost;
            }
        }
    }
    if (best.empty()) return false;
    return commit(best);
}

bool Constructive::excavate(const std::vector<char>& art)
{
    // An unfilled target cell with no two empty face neighbours on different axes cannot be
    // entered (it was walled in, often from the start): move a neighbour away to open it.
    const Grid& g = p_.grid;
    const auto& face = g.faceOffsets();
    std::vector<int> closed;
    for (int c = 0; c < g.size(); ++c)
        if ((p_.want[c] >= 0 || g.occupied(c)) && (!g.occupied(c) || (!p_.matched(g.at(c)) && !art[g.at(c)])) &&
            !enterable(c, -1))
            closed.push_back(c);
    std::sort(closed.begin(), closed.end(), [&](int a, int b) { return rank_[a] > rank_[b]; });
    std::vector<Step> path;
    for (int d : closed) {
        // Each walled-in cell gets a few tries: a cube refilling the opened cell would undo it.
        if (excavated_[d] >= 3) continue;
        int openAxes = 0;
        for (int k = 0; k < 6; ++k)
            if (!g.occupied(d + face[k])) openAxes |= 1 << (k / 2);
        for (int k = 0; k < 6; ++k) {
            const int n = d + face[k];
            const int slot = g.at(n);
            if (slot < 0 || art[slot] || (openAxes & (1 << (k / 2)))) continue;
            auto nearD = [&](int cell) {
                for (int f : face)
                    if (cell + f == d) return true;
                return cell == d;
            };
            auto goal = [&](int cell) {
                if (nearD(cell) || seal_[cell]) return false;
                if (p_.want[cell] < 0) return true;
                return p_.want[cell] == p_.type_of[slot] && keepsNeighboursEnterable(cell);
            };
            if (forwardPath(slot, goal, path)) {
                ++excavated_[d];
                tabuUntil_[n] = round_ + 4; // the opened cell stays open for a few rounds
                return commit(path);
            }
        }
    }
    return false;
}

bool Constructive::relocate(const std::vector<char>& art)
{
    // No cube reaches an unfilled cell of its type: move one that is free to go to the cell off the
    // target from which the nearest unfilled cell of its type is nearest (by the straight-line
    // bound, which must drop), so cubes creep towards their cells and free the ones behind them.
    const Grid& g = p_.grid;
    // L1 distance from every cell to the nearest unfilled cell of each type (a breadth-first
    // distance transform; obstacles do not count, it only ranks cells).
    std::vector<char> anyOpen(maxType_ + 1, 0);
    for (int c = 0; c < g.size(); ++c)
        if (p_.want[c] >= 0 && !g.occupied(c)) anyOpen[p_.want[c]] = 1;
    std::vector<std::vector<int>> dist(maxType_ + 1);
    for (int t = 0; t <= maxType_; ++t) {
        if (!anyOpen[t]) continue;
        std::vector<int>& d = dist[t];
        d.assign(g.size(), 1 << 20);
        std::vector<int> queue;
        for (int c = 0; c < g.size(); ++c)
            if (p_.want[c] == t && !g.occupied(c)) {
                d[c] = 0;
                queue.push_back(c);
            }
        for (std::size_t k = 0; k < queue.size(); ++k) {
            const int c = queue[k];
            for (int f : g.faceOffsets()) {
                const int q = c + f;
                if (q < 0 || q >= g.size() || !g.usable(q) || d[q] <= d[c] + 1) continue;
                d[q] = d[c] + 1;
                queue.push_back(q);
            }
        }
    }
    auto near = [&](int type, int cell) { return dist[type][cell]; };
    std::vector<char> open(maxType_ + 1);
    for (int t = 0; t <= maxType_; ++t) open[t] = anyOpen[t];
    std::vector<Step> path, best;
    int bestGain = 0;
    for (std::size_t s = 0; s < p_.cell_of.size(); ++s) {
        const int slot = static_cast<int>(s);
        if (art[slot] || p_.matched(slot) || !open[p_.type_of[slot]]) continue;
        const int now = near(p_.type_of[slot], p_.cell_of[slot]);
        int goalCell = -1, goalDist = now;
        // A bounded look at where the cube can go: the first cell that is a step closer.
        auto goal = [&](int cell) {
            if (p_.want[cell] >= 0 || seal_[cell]) return false;
            const int d = near(p_.type_of[slot], cell);
            if (d < goalDist - 1) {
                goalCell = cell;
                goalDist = d;
                return true;
            }
            return false;
        };
        if (!forwardPath(slot, goal, path) || goalCell < 0) continue;
        const int gain = now - goalDist;
        if (gain > bestGain) {
            bestGain = gain;
            best = path;
        }
    }
    return !best.empty() && commit(best);
}

template <class OnCube> void Constructive::arrivals(int cell, OnCube&& onCube)
{
    const Grid& g = p_.grid;
    ++epoch_;
    std::vector<int> queue{cell};
    stamp_[cell] = epoch_;
    parent_[cell] = -1;
    bool go = true;
    for (std::size_t k = 0; k < queue.size() && go; ++k) {
        const int c = queue[k];
        for (int m = 0; m < 6 && go; ++m) {
            g.movesInto(c, m, [&](int dest, bool) {
                if (!go) return;
                if (g.at(dest) >= 0) {
                    go = onCube(g.at(dest), c, m ^ 1);
                    return;
                }
                if (stamp_[dest] == epoch_) return;
                stamp_[dest] = epoch_;
                parent_[dest] = c;
                via_[dest] = static_cast<std::uint8_t>(m ^ 1);
                queue.push_back(dest);
            });
        }
    }
}

bool Constructive::migrate(const std::vector<char>& art)
{
    // An unfilled cell that only cubes already in place can reach (a pocket in a finished part):
    // let one of them, of the cell's type, move in, so the hole moves to where it came from, if
    // a cube off the target can reach that cell in turn.
    const Grid& g = p_.grid;
    std::vector<Step> path;
    for (int d = 0; d < g.size(); ++d) {
        if (p_.want[d] < 0 || g.occupied(d) || seal_[d]) continue;
        const int type = p_.want[d];
        bool reachable = false;
        std::vector<Candidate> movers;
        arrivals(d, [&](int slot, int first, int move) {
            if (p_.matched(slot)) {
                if (!art[slot] && p_.type_of[slot] == type) movers.push_back({0, slot, first, move});
                return true;
            }
            if (p_.type_of[slot] == type && !art[slot]) reachable = true;
            return !reachable;
        });
        if (reachable) continue;
        // The paths of the reverse search from d, rebuilt while arrivals() still holds its parents.
        std::vector<std::vector<Step>> paths;
        for (const Candidate& c : movers) {
            path.clear();
            path.push_back({c.slot, p_.cell_of[c.slot], c.first, static_cast<std::uint8_t>(c.move), false});
            for (int cell = c.first; parent_[cell] >= 0; cell = parent_[cell])
                path.push_back({c.slot, cell, parent_[cell], via_[cell], false});
            paths.push_back(path);
        }
        for (std::size_t k = 0; k < movers.size(); ++k) {
            const Candidate& c = movers[k];
            path = paths[k];
            if (!verify(c.slot, path)) continue;
            const int hole = p_.cell_of[c.slot];
            for (const Step& st : path) p_.move(st);
            bool helps = false;
            const std::vector<char> art2 = articulationPoints(p_.grid, p_.cell_of);
            arrivals(hole, [&](int slot, int, int) {
                helps = !p_.matched(slot) && p_.type_of[slot] == type && !art2[slot];
                return !helps;
            });
            for (auto it = path.rbegin(); it != path.rend(); ++it) p_.undo(*it);
            if (helps) return commit(path);
        }
    }
    return false;
}

bool Constructive::run()
{
    const int n = static_cast<int>(p_.cell_of.size());
    std::vector<Step> best;
    int perturbations = 0, searches = 0, loosenings = 0, trenches = 0;
    // Excavating, parking and shaking do not fill cells, and may undo each other: give up after
    // this many rounds without a new best.
    const int patience = std::min(n / 2 + 20, 60 + n / 20);
    int bestMatched = -1, stalled = 0;
    std::size_t bestLength = 0;
    for (;;) {
        const int matched = p_.countMatched();
        if (!watch_.poll(matched, static_cast<int>(out_.size()))) return false;
        if (matched == n || capped_) return true;
        if (s_.deadline_cpu_s > 0 && watch_.cpu() > s_.deadline_cpu_s) break;
        if (matched > bestMatched) {
            bestMatched = matched;
            bestLength = out_.size();
            stalled = 0;
        } else if (++stalled > patience) {
            if (trenches < kTrenches && trench(trenches++)) {
                stalled = 0;
                continue;
            }
            if (loosenings < kLoosenings && loosen(++loosenings)) {
                stalled = 0;
                continue;
            }
            break;
        }
        const std::vector<char> art = articulationPoints(p_.grid, p_.cell_of);
        seal_ = sealingCells(p_.grid, p_.want);
        ++round_;
        // In order of preference: move a cube of the wrong type off the target (before cubes
        // around it wall it in), fill a cell without walling in another, open a walled-in cell,
        // fill a cell anyway, search a few moves ahead, shake something.
        if (park(art) || (!capped_ && fill(art, true, best)) || (!capped_ && excavate(art)) ||
            (!capped_ && fill(art, false, best)) || (!capped_ && relocate(art)) || (!capped_ && migrate(art)))
            continue;
        if (capped_) return true;
        if (searches++ < (n > 200 ? 2 : 8) && searchOneMore(p_, out_, std::min(budget() + 1, 24), 5'000, watch_))
            continue;
        if (perturbations++ < s_.perturbations && perturb(art)) continue;
        if (trenches < kTrenches && trench(trenches++)) {
            stalled = 0;
            continue;
        }
        if (loosenings < kLoosenings && loosen(++loosenings)) {
            stalled = 0;
            continue;
        }
        break;
    }
    // Stuck: keep the plan up to where it was closest.
    if (p_.countMatched() < bestMatched) {
        while (out_.size() > bestLength) {
            p_.undo(out_.back());
            out_.pop_back();
        }
    }
    return true;
}

} // namespace

bool constructive(Problem& p, const ConstructiveSettings& s, Watch& watch, std::vector<Step>& out, bool& capped)
{
    Constructive c(p, s, watch, out);
    const bool ok = c.run();
    capped = c.capped();
    return ok;
}

} // namespace evmc::core::planner_detail
