// The constructive method: one cube at a time along a shortest legal path into an unfilled target
// cell. See planner.h for why every intermediate configuration stays connected.
#include "planner_constructive.h"

#include <algorithm>
#include <deque>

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

// Above this many cubes of a type the fill is not steered by an assignment: the first one costs up
// to n^3, each cube that then goes elsewhere than its assigned cell n^2.
constexpr std::size_t kAssignMaxCubesPerType = 1'500;

Constructive::Constructive(Problem& p, const ConstructiveSettings& s, Watch& w, std::vector<Step>& out)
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
    unsealed_.assign(n, 0);
    rank_ = p.depth;
    maxRank_ = p.max_depth;
    if (s.assign_permille > 0) {
        assign_.resize(static_cast<std::size_t>(maxType_) + 1);
        rowOf_.assign(p.cell_of.size(), -1);
        columnOf_.assign(n, -1);
        slotPot_.assign(p.cell_of.size(), 0);
        reachable_.assign(p.cell_of.size(), 0);
        for (std::size_t slot = 0; slot < p.cell_of.size(); ++slot) {
            auto& rows = assign_[static_cast<std::size_t>(p.type_of[slot])].slots;
            rowOf_[slot] = static_cast<int>(rows.size());
            rows.push_back(static_cast<int>(slot));
        }
        for (int c = 0; c < n; ++c)
            if (p.want[c] >= 0) {
                auto& cols = assign_[static_cast<std::size_t>(p.want[c])].cells;
                columnOf_[c] = static_cast<int>(cols.size());
                cols.push_back(c);
            }
        for (TypeAssignment& t : assign_)
            if (!t.slots.empty() && t.slots.size() == t.cells.size() && t.slots.size() <= kAssignMaxCubesPerType)
                t.a.emplace(static_cast<int>(t.slots.size()), static_cast<int>(t.cells.size()), cellsL1,
                            kMoveCost + kTraversalCost);
    }
    if (s.order == 7) {
        peelOrder(s_.keep_placed);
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

void Constructive::peelOrder(bool keepPlaced)
{
    rank_ = peelRanks(p_, keepPlaced, s_.seed ? &rng_ : nullptr, s_.peel_from);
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

bool Constructive::syncAssignment(int type)
{
    if (assign_.empty() || !assign_[static_cast<std::size_t>(type)].a) return false;
    TypeAssignment& t = assign_[static_cast<std::size_t>(type)];
    Assignment& a = *t.a;
    const Grid& g = p_.grid;
    // The rows are the cubes the fill's search reached (reachable_), not every cube still to
    // place: on BM_Hollow/2 after clearing, the cube the whole assignment gave the cell the build
    // order chose was out of reach (inside the cleared shape, or holding it together) in 2,320 of
    // 3,794 fills, and steering by it made the build churn (2,185-2,690 of 2,700 placed).
    auto wanted = [&](int slot) { return !p_.matched(slot) && reachable_[slot]; };
    // What changed since the last round: cubes placed, moved or out of reach again (their rows go,
    // and come back where they stand now), cells filled or emptied. A cube placed in its assigned
    // cell leaves the rest optimal; any other change leaves rows unmatched, each matched again by
    // one shortest augmenting path.
    for (std::size_t r = 0; r < t.slots.size(); ++r) {
        const int slot = t.slots[r];
        const int row = static_cast<int>(r);
        if (a.hasRow(row) && (!wanted(slot) || a.rowCell(row) != g.cell(p_.cell_of[slot]))) a.removeRow(row);
    }
    auto open = [&](int cell) { return !g.occupied(cell) || !p_.matched(g.at(cell)); };
    for (std::size_t c = 0; c < t.cells.size(); ++c)
        if (a.hasColumn(static_cast<int>(c)) && !open(t.cells[c])) a.removeColumn(static_cast<int>(c));
    for (std::size_t c = 0; c < t.cells.size(); ++c)
        if (!a.hasColumn(static_cast<int>(c)) && open(t.cells[c])) a.addColumn(static_cast<int>(c), g.cell(t.cells[c]));
    for (std::size_t r = 0; r < t.slots.size(); ++r) {
        const int slot = t.slots[r];
        if (!a.hasRow(static_cast<int>(r)) && wanted(slot)) a.addRow(static_cast<int>(r), g.cell(p_.cell_of[slot]));
    }
    if (!a.augment()) {
        t.a.reset();
        return false;
    }
    const long long permille = s_.assign_permille;
    for (std::size_t r = 0; r < t.slots.size(); ++r)
        if (a.hasRow(static_cast<int>(r)))
            slotPot_[t.slots[r]] = static_cast<int>(a.rowPotential(static_cast<int>(r)) * permille / 1000);
    return true;
}

void Constructive::reverseSearch(int type, const std::vector<char>& art, std::vector<Candidate>& found, bool guarded,
                                 int onlyCell)
{
    // Dijkstra from every empty target cell of `type` at once, over the cells a travelling cube
    // could occupy with all cubes in place; a surplus cube whose cell is reached gets a candidate.
    ++epoch_;
    MonotoneQueue& queue = reverseQueue_;
    queue.clear();
    const Grid& g = p_.grid;
    for (int c = 0; c < g.size(); ++c) {
        if (p_.want[c] != type || g.occupied(c) || (onlyCell >= 0 && c != onlyCell)) continue;
        // Never seal target cells off, even when the guard is off: nothing would reach them again.
        if (tabuUntil_[c] > round_ || seal_[c] || (guarded && !keepsNeighboursEnterable(c))) continue;
        const int cost = onlyCell >= 0 ? 0 : s_.depth_weight * kMoveCost * (maxRank_ - rank_[c]);
        stamp_[c] = epoch_;
        dist_[c] = cost;
        parent_[c] = -1;
        queue.push(cost, c);
    }
    while (!queue.empty()) {
        const auto [cost, cell] = queue.take();
        if (cost != dist_[cell]) continue;
        for (int m = 0; m < 6; ++m) {
            g.movesInto(cell, m, [&](int dest, bool trav) {
                const int next = cost + kMoveCost + (trav ? kTraversalCost : 0) + jitter();
                const int slot = g.at(dest);
                if (slot >= 0) {
                    if (art[slot] || p_.matched(slot) || p_.type_of[slot] != type) return;
                    // Cube `slot` could come from `dest` to `cell` by the reverse move.
                    found.push_back({next - (onlyCell >= 0 ? slotPot_[slot] : 0), slot, cell, m ^ 1});
                    return;
                }
                if (stamp_[dest] == epoch_ && dist_[dest] <= next) return;
                stamp_[dest] = epoch_;
                dist_[dest] = next;
                parent_[dest] = cell;
                via_[dest] = static_cast<std::uint8_t>(m ^ 1); // forward: dest -> cell
                queue.push(next, dest);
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
        capped_ = capHit_ = true;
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

void Constructive::steer(const std::vector<char>& art, bool guarded, std::vector<Step>& best)
{
    // The cell stays the one the build order and the nearest cube chose (the order is what lets
    // the build complete); the cube may change to the one whose way there, less its row's
    // potential, is cheapest: the cell's own cube in the assignment unless its way is longer than
    // the assignment's cost says by more than another cube's reduced cost.
    const int slot = best.front().slot;
    const int type = p_.type_of[slot];
    std::fill(reachable_.begin(), reachable_.end(), 0);
    for (const Candidate& c : bestFound_) reachable_[c.slot] = 1;
    if (!syncAssignment(type)) return;
    std::vector<Candidate> found;
    reverseSearch(type, art, found, guarded, best.back().to);
    // Of equal costs the cell's own cube in the assignment first (potentials leave many pairs at
    // a reduced cost of zero).
    const TypeAssignment& t = assign_[static_cast<std::size_t>(type)];
    const int column = columnOf_[best.back().to];
    auto own = [&](int s) { return t.a->hasRow(rowOf_[s]) && t.a->columnOf(rowOf_[s]) == column; };
    std::sort(found.begin(), found.end(), [&](const Candidate& a, const Candidate& b) {
        return a.cost != b.cost ? a.cost < b.cost : own(a.slot) > own(b.slot);
    });
    std::vector<Step> path;
    int tries = 0;
    for (const Candidate& c : found) {
        if (!t.a->hasRow(rowOf_[c.slot])) continue;
        if (c.slot == slot || ++tries > 40) return;
        if (pathFromSearch(c, path)) {
            best = std::move(path);
            return;
        }
    }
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
                if (!assign_.empty()) bestFound_ = found;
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
                if (!assign_.empty()) bestFound_ = found;
            }
        }
    }
    if (best.empty()) return false;
    steer(art, guarded, best);
    return commit(best);
}

// Above this many cubes cavities are not dug open at once (see run()).
constexpr int kDigAtOnceMaxCubes = 5'000;

bool Constructive::run()
{
    const int n = static_cast<int>(p_.cell_of.size());
    std::vector<Step> best;
    int perturbations = 0, searches = 0, loosenings = 0, trenches = 0, pockets = 0, pocketDigs = 0;
    // Excavating, parking and shaking do not fill cells, and may undo each other: give up after
    // this many rounds without progress. Progress is a new best since the last destroy and repair,
    // not since the start: a loosening takes out tens or hundreds of cubes, and the rebuild after
    // it must not count as stalling while it is still below the attempt's best (it did: a
    // 1,000-cube pair's rebuild got 110 rounds, and the next, wider loosening then took out the
    // holes that left as well, 893 to 212 placed). Session 7 took this out again because SpOC-3
    // JWST got longer with it; the longer JWST plans came from the clearing's first phase, whose
    // loosenings ran or not by where its processor time ran out, with this and without it
    // (docs/planner-history.md, session 8; that phase no longer destroys and repairs).
    const int patience = std::min(n / 2 + 20, 60 + n / 20);
    int bestMatched = -1, stalled = 0, progress = -1;
    std::size_t bestLength = 0;
    auto repaired = [&] {
        progress = p_.countMatched();
        stalled = 0;
    };
    // Destroy and repair, cheapest first, when the attempt stalls or is stuck: dig one pocket (or
    // one cube still to place that cannot move) open the way taking the target apart reaches it,
    // dig out the cubes still to place that cannot move, a trench, a wider loosening.
    auto destroyAndRepair = [&] {
        if (!s_.destroy_and_repair) return false;
        if ((s_.dig_pockets && pocketDigs < kPocketDigs && digPocket(pocketDigs++)) || loosen(1, Holes::AnyTrapped) ||
            (trenches < kTrenches && trench(trenches++)) || (loosenings < kLoosenings && loosen(++loosenings))) {
            repaired();
            return true;
        }
        return false;
    };
    for (;;) {
        const int matched = p_.countMatched();
        if (!watch_.poll(matched, static_cast<int>(out_.size()))) return false;
        if (matched == n) return true;
        if (capped_) break;
        if (s_.measure_replay && out_.size() >= nextSample_) {
            // Each sample stands for the maneuvers since the one before (core's cost per maneuver
            // changes along a plan: a 10,000-cube pair's first 1,000 took 38-42 us each, the whole
            // plan 44-59 us).
            const double cost = s_.measure_replay(out_);
            const double since = static_cast<double>(out_.size() - sampledUpTo_);
            sampledCost_ =
                (sampledCost_ * static_cast<double>(sampledUpTo_) + cost * since) / static_cast<double>(out_.size());
            sampledUpTo_ = out_.size();
            nextSample_ = 2 * out_.size();
            replayCost_ = std::max(s_.replay_s_per_step, sampledCost_);
        }
        if (timeUp()) break;
        if (matched > bestMatched) {
            // A new best gets pocket searches again: they were spent on pockets of earlier states
            // that the repairs since took apart.
            if (bestMatched >= 0) pockets = std::min(pockets, kPockets - 4);
            bestMatched = matched;
            bestLength = out_.size();
        }
        if (matched > progress) {
            progress = matched;
            stalled = 0;
        } else if (++stalled > patience) {
            if (pockets < kPockets && pocket(pockets++)) {
                repaired();
                continue;
            }
            if (destroyAndRepair()) continue;
            break;
        }
        // A cavity no empty cell joins to the outside (often there from the start) is dug open
        // before the build walls it in deeper. Not in very large cases: a random 10,000-cube pair
        // spent its whole budget digging and kept nothing (20 s: 7,872 of 10,000 placed, the
        // start's overlap, with 0 maneuvers; 9,768 placed without digging).
        if (n <= kDigAtOnceMaxCubes && loosen(1, Holes::Cavities)) {
            repaired();
            continue;
        }
        // The same for cubes off the target that cannot move, once no cube still to place can:
        // start cubes walled in by the part built round them (loosen()).
        if (loosen(1, Holes::Trapped)) {
            repaired();
            continue;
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
        if (capped_) break;
        if (searches++ < (n > 200 ? 2 : 8) && searchOneMore(p_, out_, std::min(budget() + 1, 24), 5'000, watch_))
            continue;
        // A small pocket nothing reaches: the cubes round it step aside and come back (pocket()).
        if (pockets < kPockets && pocket(pockets++)) continue;
        if (perturbations++ < s_.perturbations && perturb(art)) continue;
        if (destroyAndRepair()) continue;
        break;
    }
    // Stuck: keep the plan up to where it first placed the most cubes. What came after it (destroy
    // and repair, rebuilt to no more) is cut off too, so the plans on from here start from the
    // shorter plan (SpOC-3 JWST's first forward attempt: 639 of 643 placed at 5,887 maneuvers,
    // stuck at 7,639; its continuation then completed it, the first complete plan 8,215 against
    // 6,927 from the shorter one, `--time 30`).
    // The same where the move cap stopped it with fewer in place than before: the plan cut back
    // ends below the cap and is not capped (capHit() still says the cap was reached), so the
    // plans on from here get what it leaves of the cap (a hull problem's build after
    // clearing, 1,656 cubes: 1,638 placed at 23,757 maneuvers, then its trenches and loosenings
    // took cubes out and put them back until the cap stopped it 17,030 maneuvers later at 1,181,
    // and that plan stood, capped, with nothing planned on from it).
    if (p_.countMatched() <= bestMatched && out_.size() > bestLength) {
        while (out_.size() > bestLength) {
            p_.undo(out_.back());
            out_.pop_back();
        }
        capped_ = false;
    }
    return true;
}

bool constructive(Problem& p, const ConstructiveSettings& s, Watch& watch, std::vector<Step>& out, bool& capped,
                  bool* capHit)
{
    Constructive c(p, s, watch, out);
    const bool ok = c.run();
    capped = c.capped();
    if (capHit) *capHit = c.capHit();
    return ok;
}

} // namespace evmc::core::planner_detail
