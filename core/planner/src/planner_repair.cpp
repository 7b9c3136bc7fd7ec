// The constructive method when no fill is possible: shake, open walled-in cells, move cubes closer,
// let a cube in place move into a pocket, and destroy and repair (trenches, loosening).
#include "planner_constructive.h"

#include "evmc/core/articulation_points.h"

#include <algorithm>

namespace evmc::core::planner_detail {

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
            // A swap at least, but never one that seals a cavity.
            if (wasMatched && p_.want[cell] == p_.type_of[slot]) return !seal_[cell];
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
    // Unfilled cells first: a trapped cube off the target only matters when no other can go.
    std::vector<int> stuck, trapped;
    for (int c = 0; c < g.size(); ++c) {
        if (!g.usable(c) || enterable(c, -1)) continue;
        if (p_.want[c] >= 0 && (!g.occupied(c) || !p_.matched(g.at(c))))
            stuck.push_back(c);
        else if (p_.want[c] < 0 && g.occupied(c))
            trapped.push_back(c);
    }
    if (stuck.empty()) stuck = trapped;
    if (stuck.empty()) return false;
    const int h = stuck[static_cast<std::size_t>(which) % stuck.size()];
    // Breadth-first over cubes in place on the surface; the nearest few edges, in turn, until
    // the cubes of one way can be taken out (the one nearest may be held: an articulation point,
    // or no way off the target).
    ++epoch_;
    std::vector<int> queue{h}, ends;
    stamp_[h] = epoch_;
    parent_[h] = -1;
    constexpr std::size_t kEnds = 6;
    for (std::size_t k = 0; k < queue.size() && ends.size() < kEnds; ++k) {
        const int c = queue[k];
        for (int f : face) {
            const int q = c + f;
            if (stamp_[q] == epoch_ || !g.occupied(q) || !p_.matched(g.at(q)) || openAxes(q, -1) == 0) continue;
            stamp_[q] = epoch_;
            parent_[q] = c;
            if (enterable(q, -1))
                ends.push_back(q);
            else
                queue.push_back(q);
        }
    }
    std::vector<std::vector<int>> ways; // each edge first, inwards
    for (int end : ends) {
        ways.emplace_back();
        for (int c = end; c != h; c = parent_[c]) ways.back().push_back(c);
    }
    for (const std::vector<int>& way : ways) {
        auto onWay = [&](int cell) {
            for (int c : way)
                for (int f : face)
                    if (cell == c + f || cell == c) return true;
            return cell == h;
        };
        int moved = 0;
        std::vector<Step> path;
        for (int c : way) {
            if (timeUp()) break;
            const int slot = g.at(c);
            if (slot < 0) continue;
            LocalCuts cuts(p_.grid, p_.cell_of, p_.want);
            if (cuts.articulation(slot)) break;
            cuts.home = c;
            auto goal = [&](int cell) { return p_.want[cell] < 0 && !cuts.seals(cell) && !onWay(cell); };
            if (!forwardPath(slot, goal, path) || !commit(path)) break;
            ++moved;
        }
        if (moved == 0) continue;
        // The cells taken out stay open for a while, so they refill after the stuck cell.
        for (int c : way) tabuUntil_[c] = round_ + 2;
        return true;
    }
    return false;
}

// The widest a funnel dug for a walled-in cube gets at its mouth, beyond the loosening's radius.
constexpr int kConeWidest = 3;

bool Constructive::loosen(int radius, Holes which)
{
    // Stuck with a few cells left that no cube reaches (a pocket in a finished part): take the
    // cubes in place around them out of the target again, from the outside in, so the pocket opens
    // wide and fills anew (destroy and repair). Each call reaches further. Cavities: only the
    // unfilled cells that no empty cell joins to the outside, each a few times. Trapped: the cubes
    // still to place all stand where they cannot move (random pairs of 1,000 cubes ended with
    // 5-11 such cubes, start cubes off the target inside the part built round them, while 7-9
    // cells stayed unfilled elsewhere): they are dug out the same way, and leave the dug region
    // at once (evacuate()). AnyTrapped: every cube still to place that cannot move, also while
    // others can (the stuck handling's end game).
    const Grid& g = p_.grid;
    const bool sealedOnly = which != Holes::Unfilled;
    // Which empty cells join the outside: a search over the whole grid, so the check for trapped
    // cubes, which runs every round and mostly finds none, makes it only when it finds some.
    std::vector<char> outside;
    std::vector<Vec3i> holes;
    if (which == Holes::Trapped || which == Holes::AnyTrapped) {
        std::vector<char> open(maxType_ + 1, 0), free(maxType_ + 1, 0);
        for (int c = 0; c < g.size(); ++c)
            if (p_.want[c] >= 0 && !g.occupied(c)) open[p_.want[c]] = 1;
        auto canMove = [&](int slot) {
            for (int m = 0; m < 6; ++m)
                if (g.legal(p_.cell_of[slot], m) >= 0) return true;
            return false;
        };
        const int n = static_cast<int>(p_.cell_of.size());
        for (int s = 0; s < n; ++s)
            if (!p_.matched(s) && open[p_.type_of[s]] && canMove(s)) free[p_.type_of[s]] = 1;
        for (int s = 0; s < n; ++s)
            if (!p_.matched(s) && open[p_.type_of[s]] &&
                (which == Holes::AnyTrapped ? !canMove(s) : !free[p_.type_of[s]]) &&
                unsealed_[p_.cell_of[s]] < kUnseals)
                holes.push_back(g.cell(p_.cell_of[s]));
    } else {
        outside = outsideCells(g);
        for (int c = 0; c < g.size(); ++c) {
            if (p_.want[c] < 0 || (g.occupied(c) && p_.matched(g.at(c)))) continue;
            if (sealedOnly && (g.occupied(c) || outside[c] || unsealed_[c] >= kUnseals)) continue;
            holes.push_back(g.cell(c));
        }
    }
    if (holes.empty()) return false;
    if (outside.empty()) outside = outsideCells(g);
    if (sealedOnly)
        for (const Vec3i& h : holes) ++unsealed_[g.index(h)];
    // The way out: from every hole the shortest way through any cells to an empty cell off the
    // target that is not cut off (where cubes roam); cubes within `radius` of the holes or of that
    // way (Chebyshev distance) are taken out. fromEdge: the way ends beside an edge of the shape
    // (a cell with two open axes), not in a flat face, where no cube of the dig can leave.
    // cone: the cubes round the way within a distance that grows by one per cell towards its
    // mouth, a funnel, whose every layer has a rim of cubes with two open axes; in a shaft as wide
    // at the bottom as at the top every layer is a flat face, no cube of it can leave, and the
    // cube at the bottom stays walled in.
    std::vector<Vec3i> dig;
    std::vector<int> digRadius;
    std::vector<int> region;
    auto nearHole = [&](int cell) {
        const Vec3i v = g.cell(cell);
        for (std::size_t k = 0; k < dig.size(); ++k) {
            const Vec3i d = v - dig[k];
            if (std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) <= digRadius[k]) return true;
        }
        return false;
    };
    auto digOut = [&](const std::vector<Vec3i>& from, bool fromEdge, bool cone = false) {
        dig = from;
        digRadius.assign(dig.size(), radius);
        for (const Vec3i& h0 : from) {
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
                        // fromEdge: an end the way reaches from a flat face is passed over, and the
                        // open space behind it is not searched on (from there any cell of it would
                        // end the way, one cell past the same flat face).
                        if (!fromEdge || !g.occupied(queue[k]) || (queue[k] != h && enterable(queue[k], -1))) {
                            end = q;
                            break;
                        }
                        if (fromEdge) continue;
                    }
                    queue.push_back(q);
                }
            int along = 0;
            for (int c = end; c >= 0 && c != h; c = parent_[c]) ++along;
            for (int c = end; c >= 0 && c != h; c = parent_[c]) {
                dig.push_back(g.cell(c));
                digRadius.push_back(cone ? radius + std::min(along--, kConeWidest) : radius);
            }
        }
        region.clear();
        for (std::size_t s = 0; s < p_.cell_of.size(); ++s)
            if (p_.matched(static_cast<int>(s)) && nearHole(p_.cell_of[s])) region.push_back(static_cast<int>(s));
        // Outside first: shallow cells go before deep ones.
        std::sort(region.begin(), region.end(),
                  [&](int a, int b) { return p_.depth[p_.cell_of[a]] < p_.depth[p_.cell_of[b]]; });
        int done = 0;
        std::vector<Step> path;
        // A few cubes per cell left, more each call: enough to open a pocket, not to undo the work.
        // A cavity is dug open all the way (the cubes around its way out), so a cube can get in.
        const int most = sealedOnly
                             ? static_cast<int>(region.size())
                             : std::min(static_cast<int>(region.size()), static_cast<int>(dig.size()) * 2 * radius);
        for (bool any = true; any && done < most && !timeUp();) {
            any = false;
            LocalCuts cuts(p_.grid, p_.cell_of, p_.want);
            for (int slot : region) {
                if (timeUp()) break;
                if (!p_.matched(slot) || cuts.articulation(slot)) continue;
                cuts.home = p_.cell_of[slot];
                auto goal = [&](int cell) { return p_.want[cell] < 0 && !cuts.seals(cell) && !nearHole(cell); };
                if (!forwardPath(slot, goal, path) || !commit(path)) continue;
                ++done;
                any = true;
                break;
            }
        }
        return done;
    };
    int moved = digOut(holes, false);
    if ((which == Holes::Trapped || which == Holes::AnyTrapped) && s_.dig_deep) {
        moved += evacuate(holes, outside, nearHole);
        // A cube the dig did not free is dug again: the way ending beside an edge of the shape
        // (a way out that ends in a flat face takes nothing out there), then as a funnel.
        std::vector<Vec3i> still = holes;
        for (int retry = 0; retry < 2 && !timeUp(); ++retry) {
            std::erase_if(still, [&](const Vec3i& v) {
                const int slot = g.at(g.index(v));
                if (slot < 0 || p_.matched(slot)) return true;
                for (int m = 0; m < 6; ++m)
                    if (g.legal(g.index(v), m) >= 0) return true;
                return false;
            });
            if (still.empty()) break;
            moved += digOut(still, retry == 0, retry == 1);
            moved += evacuate(still, outside, nearHole);
        }
    }
    // The rebuild follows a fresh peel of the target with the cubes now in place taken last (so
    // built first): the old order filled the cells taken out before the pocket they were taken
    // out for and walled it in again (a 1,000-cube pair: the same seven-cell pocket after each of
    // four loosenings). With it, the first attempt on that pair placed 993 instead of 988.
    // This holds for every build order and direction, also the digging of walled-in cubes (what
    // session 8 measured; not tried: keeping the attempt's own order outside order 7).
    if (moved > 0 && which != Holes::Cavities) {
        peelOrder(true);
        if (s_.stats) ++s_.stats->fresh_peels;
    }
    if (moved > 0 && which == Holes::Unfilled && s_.stats) ++s_.stats->loosenings;
    return moved > 0;
}

bool Constructive::digPocket(int which)
{
    // A pocket that no cube can reach and no repair so far has filled (at 10,000 cubes: winding
    // one-cell tunnels and staircases, 8-18 cells long, through solid parts; in a one-cell tunnel
    // no cube can move at all, a move needing an empty cell beside the mover): dig out what the
    // target's own taking apart would take out before it reached the pocket. With the pocket's
    // cells filled, the cells that can leave (a legal move, the rest joined) go one at a time:
    // the pocket's own first, else the cell in place nearest to what is left of the pocket. The
    // cubes in place that go before the pocket's last cell are taken out, in that order (from the
    // outside in), and the pocket and those cells are built first, in the reverse order. Where a
    // loosening takes out every cube round every pocket (700-1,700 at 10,000 cubes), this takes
    // out one pocket's way in.
    Grid& g = p_.grid;
    std::vector<std::vector<int>> groups = pocketGroups();
    // With the deep digs, a cube still to place that cannot move is dug out the same way, its cell
    // standing for the pocket, and leaves at once (at 10,000 cubes the last cube off the target
    // stood walled in on all six sides).
    const int n = static_cast<int>(p_.cell_of.size());
    for (int s = 0; s < n && s_.dig_deep; ++s) {
        if (p_.matched(s)) continue;
        bool moves = false;
        for (int m = 0; m < 6 && !moves; ++m) moves = g.legal(p_.cell_of[s], m) >= 0;
        if (!moves) groups.push_back({p_.cell_of[s]});
    }
    const int count = static_cast<int>(groups.size());
    const std::vector<int>* pick = nullptr;
    // Pockets of at most this many cells (the tunnels it is for had 8-18): a larger unfilled region
    // would take the dig's whole budget (its region and its passes grow with the pocket) and push
    // the build order's ranks far up.
    constexpr std::size_t kMostPocketCells = 64;
    for (int t = 0; t < count && !pick; ++t) {
        const std::vector<int>& group = groups[static_cast<std::size_t>((which + t) % count)];
        if (group.size() <= kMostPocketCells && dugPockets_.insert(surroundings(group)).second) pick = &group;
    }
    if (!pick) return false;
    const std::vector<int>& pocket = *pick;
    // The cells in place within reach of the pocket may be taken out.
    constexpr int kReach = 6;
    constexpr std::size_t kMostOut = 400;
    ++epoch_;
    std::vector<int> region;
    for (int c : pocket) {
        const Vec3i v = g.cell(c);
        for (int dz = -kReach; dz <= kReach; ++dz)
            for (int dy = -kReach; dy <= kReach; ++dy)
                for (int dx = -kReach; dx <= kReach; ++dx) {
                    const Vec3i q = v + Vec3i{dx, dy, dz};
                    if (!g.contains(q)) continue;
                    const int cell = g.index(q);
                    if (stamp_[cell] == epoch_ || !g.occupied(cell) || !p_.matched(g.at(cell))) continue;
                    stamp_[cell] = epoch_;
                    region.push_back(cell);
                }
    }
    // The grid as it would be with the pocket filled (its cells get slots after the cubes'), in
    // which the rebuild must find a way in for every cell, and the grid as it is, in which the cubes
    // must find a way out: a cell leaves where it can in both.
    Grid v = g, r = g;
    std::vector<int> cellOf = p_.cell_of;
    for (int c : pocket) {
        if (v.occupied(c)) continue; // a cube of another type stands there: it counts as filled
        v.set(c, static_cast<int>(cellOf.size()));
        cellOf.push_back(c);
    }
    const int nodes = static_cast<int>(cellOf.size());
    std::vector<char> gone(static_cast<std::size_t>(nodes), 0), artV, artR;
    SplitSearch split(g.size()); // the whole computation only where it cannot tell
    const int most = std::max(512, nodes / 8);
    auto joined = [&](const Grid& w, int cell, std::vector<char>& art, int slots) {
        bool block[27];
        const Vec3i at = w.cell(cell);
        int i = 0;
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int q = w.index(at + Vec3i{dx, dy, dz});
                    block[i++] = q != cell && w.occupied(q);
                }
        if (reconnectsLocally(block)) return true;
        if (art.empty()) {
            if (const int way = split.joinedWithout(w, cell, most); way >= 0) return way == 1;
            const auto& face = w.faceOffsets();
            core::articulationPoints(
                slots, [&](int u, int f) { return gone[u] ? -1 : w.at(cellOf[u] + face[f]); }, art);
        }
        return !art[w.at(cell)];
    };
    auto free = [](const Grid& w, int cell) {
        for (int m = 0; m < 6; ++m)
            if (w.legal(cell, m) >= 0) return true;
        return false;
    };
    auto canLeave = [&](int cell) {
        if (!free(v, cell) || !joined(v, cell, artV, nodes)) return false;
        if (!r.occupied(cell)) return true; // a cell of the pocket
        return free(r, cell) && joined(r, cell, artR, n);
    };
    std::vector<int> left = pocket, seq;
    std::vector<std::pair<std::pair<int, int>, int>> order; // (distance to the pocket, depth), cell
    while (!left.empty()) {
        if (seq.size() >= kMostOut + pocket.size() || timeUp()) return false;
        artV.clear();
        artR.clear();
        int next = -1;
        for (int c : left)
            if (canLeave(c)) {
                next = c;
                break;
            }
        if (next < 0) {
            order.clear();
            for (int c : region) {
                if (!v.occupied(c)) continue;
                int d = 1 << 20;
                for (int h : left) {
                    const Vec3i e = g.cell(c) - g.cell(h);
                    d = std::min(d, std::max({std::abs(e.x), std::abs(e.y), std::abs(e.z)}));
                }
                order.push_back({{d, p_.depth[c]}, c});
            }
            std::sort(order.begin(), order.end());
            for (const auto& [key, c] : order)
                if (canLeave(c)) {
                    next = c;
                    break;
                }
        }
        if (next < 0) return false;
        gone[v.at(next)] = 1;
        v.clear(next);
        r.clear(next);
        seq.push_back(next);
        std::erase(left, next);
    }
    // Take the cubes out, from the outside in, to cells off the target clear of the dug cells.
    std::vector<char> dug(g.size(), 0);
    constexpr int kClear = 2;
    for (int c : seq)
        for (int dz = -kClear; dz <= kClear; ++dz)
            for (int dy = -kClear; dy <= kClear; ++dy)
                for (int dx = -kClear; dx <= kClear; ++dx) {
                    const Vec3i q = g.cell(c) + Vec3i{dx, dy, dz};
                    if (g.contains(q)) dug[g.index(q)] = 1;
                }
    int moved = 0;
    std::vector<Step> path;
    for (bool any = true; any && !timeUp();) {
        any = false;
        LocalCuts cuts(g, p_.cell_of, p_.want);
        for (int c : seq) {
            if (timeUp()) break;
            const int slot = g.at(c);
            if (slot < 0 || slot >= n || !p_.matched(slot) || cuts.articulation(slot)) continue;
            cuts.home = c;
            auto goal = [&](int cell) { return p_.want[cell] < 0 && !cuts.seals(cell) && !dug[cell]; };
            if (!forwardPath(slot, goal, path) || !commit(path)) continue;
            ++moved;
            any = true;
            break;
        }
    }
    // A dug-out cube still to place leaves at once (left where it stood, the rebuild walls it in
    // again): into an unfilled cell of its type, or off the target clear of the dug cells.
    if (const int slot = g.at(pocket.front()); slot >= 0 && !p_.matched(slot) && !timeUp()) {
        seal_ = sealingCells(g, p_.want);
        const std::vector<char> outside = outsideCells(g);
        auto goal = [&](int cell) {
            if (seal_[cell]) return false;
            if (p_.want[cell] == p_.type_of[slot]) return keepsNeighboursEnterable(cell);
            return p_.want[cell] < 0 && outside[cell] && !dug[cell];
        };
        if (!articulationPoints(g, p_.cell_of)[slot] && forwardPath(slot, goal, path) && !path.empty() && commit(path))
            ++moved;
    }
    if (moved == 0) return false;
    // Built first, the last cell taken apart first, each a few moves' cost before the next (one
    // apart, the fill took a cell later in the order whose way was a move shorter, and walled in
    // the pocket again).
    constexpr int kSpacing = 16;
    for (std::size_t k = 0; k < seq.size(); ++k) rank_[seq[k]] = maxRank_ + kSpacing * (1 + static_cast<int>(k));
    maxRank_ += kSpacing * static_cast<int>(seq.size());
    if (s_.stats) ++s_.stats->pocket_digs;
    return true;
}

template <class NearHole>
int Constructive::evacuate(const std::vector<Vec3i>& cells, const std::vector<char>& outside, NearHole&& nearHole)
{
    // The cubes just dug out leave at once, into an unfilled cell of their type or to the open
    // space beyond the dug region: left where they stood, the rebuild filled the cells round them
    // first (they were the farthest supply from the holes) and walled them in again.
    const Grid& g = p_.grid;
    int moved = 0;
    std::vector<Step> path;
    for (const Vec3i& v : cells) {
        if (timeUp()) break;
        const int slot = g.at(g.index(v));
        if (slot < 0 || p_.matched(slot)) continue;
        LocalCuts cuts(p_.grid, p_.cell_of, p_.want);
        if (cuts.articulation(slot)) continue;
        cuts.home = p_.cell_of[slot];
        const int type = p_.type_of[slot];
        auto goal = [&](int cell) {
            if (cuts.seals(cell)) return false;
            if (p_.want[cell] == type) return keepsNeighboursEnterable(cell);
            return p_.want[cell] < 0 && outside[cell] && !nearHole(cell);
        };
        if (forwardPath(slot, goal, path) && !path.empty() && commit(path)) ++moved;
    }
    return moved;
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
        // A cell off the target is at least one from an unfilled cell, so the cube gains at most
        // now - 1, and nothing at all from two or less: its search would find no goal and
        // spread over every cell it can reach (at 10,000 cubes most of relocate()'s time, its
        // cubes standing next to the pockets left).
        if (now < 3 || now - 1 <= bestGain) continue;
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
    // An unfilled cell that only cubes already in place can reach (a pocket in a finished part,
    // a dent in a flat face): let one of them, of the cell's type, move in, so the hole moves to
    // where it came from, and so on (a breadth-first search over where the hole can go, a few
    // hundred states), until a cube off the target can reach the hole. A dent walks along its
    // face that way to an edge, where cubes get in.
    const Grid& g = p_.grid;
    constexpr std::size_t kStates = 300;
    constexpr std::size_t kDepth = 12;
    struct State {
        std::vector<Step> steps; // the relay so far, from the configuration now
        int hole = -1;
    };
    std::vector<Step> path;
    for (int d = 0; d < g.size() && !timeUp(); ++d) {
        if (p_.want[d] < 0 || g.occupied(d) || seal_[d]) continue;
        const int type = p_.want[d];
        std::vector<State> states{{{}, d}};
        std::vector<int> seen{d};
        for (std::size_t k = 0; k < states.size() && states.size() < kStates && !timeUp(); ++k) {
            const State st = states[k];
            if (st.steps.size() >= kDepth) continue;
            for (const Step& x : st.steps) p_.move(x);
            // Asked about the hole and the cubes round it only (LocalCuts).
            LocalCuts cuts(p_.grid, p_.cell_of, p_.want);
            auto artNow = [&](int slot) { return st.steps.empty() ? art[slot] != 0 : cuts.articulation(slot); };
            bool reachable = false;
            std::vector<Candidate> movers;
            if (!(st.steps.empty() ? seal_[st.hole] != 0 : cuts.seals(st.hole)))
                arrivals(st.hole, [&](int slot, int first, int move) {
                    if (p_.matched(slot)) {
                        if (p_.type_of[slot] == type && !artNow(slot)) movers.push_back({0, slot, first, move});
                        return true;
                    }
                    if (p_.type_of[slot] == type && !artNow(slot)) reachable = true;
                    return !reachable;
                });
            if (reachable && !st.steps.empty()) {
                // A cube off the target reaches the hole where the relay leaves it.
                for (auto it = st.steps.rbegin(); it != st.steps.rend(); ++it) p_.undo(*it);
                return commit(st.steps);
            }
            if (!reachable) {
                // The paths of the search from the hole, rebuilt while arrivals() holds its parents.
                std::vector<std::vector<Step>> paths;
                for (const Candidate& c : movers) {
                    path.clear();
                    path.push_back({c.slot, p_.cell_of[c.slot], c.first, static_cast<std::uint8_t>(c.move), false});
                    for (int cell = c.first; parent_[cell] >= 0; cell = parent_[cell])
                        path.push_back({c.slot, cell, parent_[cell], via_[cell], false});
                    paths.push_back(path);
                }
                for (std::size_t m = 0; m < movers.size() && states.size() < kStates; ++m) {
                    const int from = p_.cell_of[movers[m].slot];
                    if (std::find(seen.begin(), seen.end(), from) != seen.end()) continue;
                    if (!verify(movers[m].slot, paths[m])) continue;
                    seen.push_back(from);
                    State next{st.steps, from};
                    next.steps.insert(next.steps.end(), paths[m].begin(), paths[m].end());
                    states.push_back(std::move(next));
                }
            }
            for (auto it = st.steps.rbegin(); it != st.steps.rend(); ++it) p_.undo(*it);
            if (reachable) break; // reachable from the start: the fill's business, not this
        }
    }
    return false;
}

} // namespace evmc::core::planner_detail
