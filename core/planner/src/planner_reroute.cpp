// Re-timing and re-assigning whole journeys of a complete plan (anytime shortening,
// docs/planner.md). The constructive method sends each cube on its way when it is the nearest to
// a cell; parked cubes and cubes moved out of the way travel twice, and which cube of a type
// fills which cell is decided one cell at a time. Here every move of one cube is taken out of the
// plan and the cube makes its whole journey, from where it starts to where it ends, in one
// shortest trip, put in between two other trips where the whole plan gets cheapest. Two cubes of
// a type can swap their end cells the same way, each in one trip, in either order, and three or
// four can rotate them along a cycle (planner_rotate.cpp).
//
// A plan is a sequence of trips (runs of one cube's moves) between rest cells. Taking a cube's
// moves out changes where that cube stands, nothing else: the configuration between two trips is
// the other cubes' rest cells plus that cube, at its start before its new trip and at its end
// after it. So each other trip has one cost with the cube at its start and one with it at its end
// (its own moves when they still hold there, else the shortest trip between its ends, which a
// trip whose way the cube now blocks needs; none when the cube stands in its way for good), and
// the cost of putting the new trip in at point t is a prefix of the first costs, the trip at t and
// a suffix of the second: every point is scored exactly with two passes over the plan.
#include "planner_reroute.h"

#include <cassert>
#include <climits>
#include <set>
#include <string>
#include <unordered_map>

namespace evmc::core::planner_detail {

namespace reroute {

std::vector<Step> Rerouter::steps() const
{
    std::vector<Step> out;
    for (const Trip& t : plan_) out.insert(out.end(), t.steps.begin(), t.steps.end());
    return out;
}

std::size_t Rerouter::maneuvers() const
{
    std::size_t n = 0;
    for (const Trip& t : plan_) n += t.steps.size();
    return n;
}

std::size_t Rerouter::tripsOf(int a) const
{
    return static_cast<std::size_t>(
        std::count_if(plan_.begin(), plan_.end(), [&](const Trip& t) { return t.slot == a; }));
}

std::vector<Cost> Rerouter::journeyCosts() const
{
    std::vector<Cost> out(base_.cell_of.size(), 0);
    for (const Trip& t : plan_) out[static_cast<std::size_t>(t.slot)] += t.cost();
    return out;
}

std::uint64_t Rerouter::journeyKey(int a) const
{
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    auto mix = [&h](std::uint64_t x) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    for (const Trip& t : plan_) {
        if (t.slot != a) continue;
        mix(static_cast<std::uint64_t>(t.from()));
        mix(static_cast<std::uint64_t>(t.to()));
        mix(t.steps.size());
    }
    return h;
}

int Rerouter::endOf(int a) const
{
    for (auto it = plan_.rbegin(); it != plan_.rend(); ++it)
        if (it->slot == a) return it->to();
    return base_.cell_of[a];
}

void Rerouter::split(int a, std::size_t i, std::size_t j, const std::vector<int>& whole, int& restBefore,
                     int& restAfter)
{
    others_.clear();
    othersCost_.clear();
    // The outcomes kept are one cube's (its spans see the same cells): they go with another cube.
    if (a != memoCube_) {
        memos_.clear();
        memoCube_ = a;
    }
    restBefore = restAfter = base_.cell_of[a];
    lo_ = 0;
    hi_ = std::string::npos;
    std::size_t k = 0; // a's trips seen
    // Where the cubes taken out stand in the plan as it is, at each of the other trips.
    std::array<int, kMaxTaken> at{}, never{};
    at.fill(-1);
    never.fill(-1);
    wasSlot_.fill(-1);
    wasSlot_[0] = a;
    at[0] = base_.cell_of[a];
    for (std::size_t m = 0; m < whole.size() && m + 1 < kMaxTaken; ++m) {
        wasSlot_[m + 1] = whole[m];
        at[m + 1] = base_.cell_of[whole[m]];
    }
    was_.clear();
    taken_ = 0;
    planIndex_.clear();
    for (std::size_t pi = 0; pi < plan_.size(); ++pi) {
        const Trip& t = plan_[pi];
        const auto w = std::find(wasSlot_.begin() + 1, wasSlot_.end(), t.slot) - wasSlot_.begin();
        if (w < static_cast<std::ptrdiff_t>(kMaxTaken)) {
            at[static_cast<std::size_t>(w)] = t.to();
            taken_ += t.cost();
            continue;
        }
        if (t.slot == a) {
            at[0] = t.to();
            if (k < i) restBefore = t.to();
            if (k < j) restAfter = t.to();
            if (k == j) hi_ = others_.size();
            if (k >= i && k < j) {
                ++k;
                taken_ += t.cost();
                continue;
            }
            others_.push_back(&t);
            othersCost_.push_back(t.cost());
            planIndex_.push_back(pi);
            was_.push_back(never); // a's own trip: never as it was (a stands elsewhere or moves)
            if (++k == i) lo_ = others_.size();
            continue;
        }
        was_.push_back(at);
        others_.push_back(&t);
        othersCost_.push_back(t.cost());
        planIndex_.push_back(pi);
    }
    if (hi_ == std::string::npos) hi_ = others_.size();
}

void Rerouter::boxes()
{
    aroundOk_.assign(plan_.size(), -1);
    for (Trip& t : plan_) {
        t.lo = t.hi = base_.grid.cell(t.from());
        for (const Step& s : t.steps) {
            const Vec3i c = base_.grid.cell(s.from);
            t.lo = {std::min(t.lo.x, c.x), std::min(t.lo.y, c.y), std::min(t.lo.z, c.z)};
            t.hi = {std::max(t.hi.x, c.x), std::max(t.hi.y, c.y), std::max(t.hi.z, c.z)};
        }
    }
}

void Rerouter::reset()
{
    scratch_.grid = base_.grid;
    scratch_.cell_of = base_.cell_of;
}

void Rerouter::unplace(const std::vector<Stand>& stands)
{
    for (const Stand& s : stands) scratch_.grid.clear(scratch_.cell_of[s.slot]);
}

bool Rerouter::place(const std::vector<Stand>& stands)
{
    for (const Stand& s : stands)
        if (scratch_.grid.occupied(s.cell)) return false;
    for (const Stand& s : stands) {
        scratch_.grid.set(s.cell, s.slot);
        scratch_.cell_of[s.slot] = s.cell;
    }
    return true;
}

void Rerouter::lift(const std::vector<Stand>& stands)
{
    for (const Stand& s : stands) scratch_.grid.clear(s.cell);
}

void Rerouter::jump(const Trip& t)
{
    scratch_.grid.clear(t.from());
    scratch_.grid.set(t.to(), t.slot);
    scratch_.cell_of[t.slot] = t.to();
}

bool Rerouter::shortest(int from, int to, Cost maxCost, std::vector<Step>& out, Cost& cost, bool connected)
{
    if (maxCost < 0 || scratch_.grid.occupied(to)) return false;
    if (!connected && !check_.leavesConnected(scratch_.grid, from, base_.cell_of.size())) return false;
    const int cap = static_cast<int>(std::min<Cost>(maxCost, INT_MAX / 2));
    if (!search_.toward(scratch_.grid, from, to, cap)) return false;
    cost = search_.cost(to);
    out = search_.path(scratch_.grid.at(from), to);
    return true;
}

Phase Rerouter::phase(const std::vector<Stand>& stands, bool leading)
{
    Phase ph;
    const std::size_t n = others_.size();
    ph.cost.assign(n, kNone);
    ph.repaired.assign(n, {});
    // Outside the window the configurations are the plan's.
    for (std::size_t j = 0; j < n; ++j)
        if (j < lo_ || j >= hi_) ph.cost[j] = othersCost_[j];
    reset();
    bool exact = true;
    for (std::size_t j = 0; j < hi_; ++j) {
        // Leading: no point after a trip with no way is open, so the trips after it go unasked.
        if (leading && cutLeading_ && j > lo_ && ph.cost[j - 1] >= kNone) break;
        const Trip& t = *others_[j];
        const Cost own = othersCost_[j];
        if (j < lo_) {
            jump(t);
            continue;
        }
        if (j == lo_) unplace(stands);
        bool same = true;
        for (const Stand& st : stands) {
            const auto w = std::find(wasSlot_.begin(), wasSlot_.end(), st.slot) - wasSlot_.begin();
            same =
                same && w < static_cast<std::ptrdiff_t>(kMaxTaken) && was_[j][static_cast<std::size_t>(w)] == st.cell;
        }
        if (same) {
            ph.cost[j] = own;
            jump(t);
            continue;
        }
        if (!place(stands)) {
            jump(t); // a cube stands where a taken-out one would: not at this point
            continue;
        }
        // The plan as it is holds this trip with the taken-out cubes where they stood then.
        static_assert(kMaxTaken <= StepCheck::kMaxMoved);
        assert(stands.size() <= kMaxTaken);
        std::array<StepCheck::Moved, kMaxTaken> moved{};
        std::size_t count = 0;
        for (const Stand& st : stands) {
            const auto w = std::find(wasSlot_.begin(), wasSlot_.end(), st.slot) - wasSlot_.begin();
            moved[count++] = {w < static_cast<std::ptrdiff_t>(kMaxTaken) ? was_[j][static_cast<std::size_t>(w)] : -1,
                              st.cell};
        }
        // Cubes that stand (and stood, in the plan as it is) farther from the trip's moves than the
        // move rules look leave every move as it was; then only whether the others stay connected
        // without the trip's cube can differ, and where a way round it shows in its 3x3x3 block
        // they do: the trip holds as it is, without replaying its moves.
        bool far = exact && skipFar_;
        for (std::size_t m = 0; m < count && far; ++m)
            far = moved[m].was >= 0 &&
                  (moved[m].was == moved[m].now || (farFrom(t, moved[m].was) && farFrom(t, moved[m].now)));
        signed char* around = far ? &aroundOk_[planIndex_[j]] : nullptr;
        if (around && *around < 0) *around = check_.reconnectsAround(scratch_.grid, t.from()) ? 1 : 0;
        if (around && *around == 1) {
            ph.cost[j] = own;
            jump(t);
            lift(stands);
            continue;
        }
        const Cost cap = own + slack_;
        // One cube taken out, the configurations the plan's: what this trip does with the cube on
        // this cell was found before when a memo of it is kept (since the last commit).
        Outcome* memo = nullptr;
        std::uint64_t key = 0;
        if (exact && stands.size() == 1 && memo_ && memoKey(planIndex_[j], stands.front(), key)) {
            Outcome& o = memos_[key];
            if (o.known && (o.held || o.cost < kNone || o.cap >= cap)) {
                if (o.held) {
                    ph.cost[j] = own;
                    jump(t);
                } else {
                    if (o.cost < kNone && o.cost <= cap) {
                        ph.cost[j] = o.cost;
                        ph.repaired[j] = o.repaired;
                    }
                    lift(stands);
                    if (!o.behind)
                        jump(t);
                    else
                        exact = false;
                    continue;
                }
                lift(stands);
                continue;
            }
            memo = &o;
            *memo = Outcome{};
            memo->known = true;
        }
        int connected = -1;
        std::size_t done = check_.applyTrip(scratch_, t.steps, exact ? moved.data() : nullptr, count, &connected);
        if (done == t.steps.size()) {
            ph.cost[j] = own;
            if (memo) memo->held = true;
        } else {
            while (done > 0) scratch_.undo(t.steps[--done]);
            Cost c = 0;
            // Back where the trip started: the connectivity found there holds for any other trip.
            if (connected != 0 && shortest(t.from(), t.to(), cap, ph.repaired[j], c, connected == 1)) ph.cost[j] = c;
            lift(stands);
            const bool behind = scratch_.grid.occupied(t.to());
            if (memo) {
                // Found: that way for any cap no lower; none: none for any cap no higher (a capped A*
                // finds the same way as an uncapped one when it costs no more than the cap).
                memo->cost = ph.cost[j];
                memo->cap = connected == 0 ? kHuge : cap;
                memo->behind = behind;
                if (ph.cost[j] < kNone) memo->repaired = ph.repaired[j];
            }
            if (!behind)
                jump(t);
            else
                exact = false; // this cube stays behind: the configurations are no longer the plan's
            continue;
        }
        lift(stands);
    }
    ph.prefix.assign(n + 1, 0);
    for (std::size_t j = 0; j < n; ++j) ph.prefix[j + 1] = ph.prefix[j] + ph.cost[j];
    return ph;
}

std::vector<Insertion> Rerouter::insertions(int from, int to, const std::vector<Stand>& stands,
                                            const std::vector<Cost>& limit)
{
    const std::size_t n = others_.size();
    std::vector<Insertion> out(n + 1);
    // At most kMaxPoints of the points worth a search, spread evenly.
    std::vector<std::size_t> worth;
    for (std::size_t t = 0; t <= n; ++t)
        if (limit[t] >= bound(from, to)) worth.push_back(t);
    std::vector<char> tryAt(n + 1, 0);
    for (std::size_t k = 0; k < worth.size(); ++k)
        if (worth.size() <= kMaxPoints || k * kMaxPoints / worth.size() != (k + 1) * kMaxPoints / worth.size() ||
            k + 1 == worth.size())
            tryAt[worth[k]] = 1;
    if (worth.empty()) return out;
    reset();
    for (std::size_t t = 0; t <= worth.back(); ++t) {
        if (t == lo_) unplace(stands);
        if (tryAt[t] && place(stands)) {
            if (from == to)
                out[t].cost = 0;
            else
                shortest(from, to, limit[t], out[t].trip, out[t].cost);
            lift(stands);
        }
        if (t < n) jump(*others_[t]);
    }
    return out;
}

void Rerouter::assemble(const Phase& before, std::size_t t1, const Insertion& first, const Phase* between,
                        std::size_t t2, const Insertion* second, const Phase& after)
{
    std::vector<Trip> next;
    auto add = [&](const Phase& ph, std::size_t from, std::size_t to) {
        for (std::size_t j = from; j < to; ++j) {
            next.push_back(*others_[j]);
            if (!ph.repaired[j].empty()) next.back().steps = ph.repaired[j];
        }
    };
    auto insert = [&](const Insertion& in) {
        if (!in.trip.empty()) next.push_back({in.trip.front().slot, in.trip});
    };
    add(before, 0, t1);
    insert(first);
    if (between) {
        add(*between, t1, t2);
        insert(*second);
    } else {
        t2 = t1;
    }
    add(after, t2, others_.size());
    commit(next);
}

namespace {
std::uint64_t tripKey(const Trip& t)
{
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(t.slot);
    for (const Step& s : t.steps) h = (h ^ static_cast<std::uint64_t>(s.to)) * 0x100000001b3ull;
    return h;
}
} // namespace

bool Rerouter::changedNear(int a, int since, int margin) const
{
    if (changedAt_.empty()) return false;
    Vec3i lo = base_.grid.cell(base_.cell_of[a]), hi = lo;
    auto grow = [&](int idx) {
        const Vec3i c = base_.grid.cell(idx);
        lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
        hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    };
    for (const Trip& t : plan_)
        if (t.slot == a)
            for (const Step& s : t.steps) grow(s.to);
    const Vec3i g0 = base_.grid.cell(0), g1 = base_.grid.cell(base_.grid.size() - 1);
    lo = {std::max(g0.x, lo.x - margin), std::max(g0.y, lo.y - margin), std::max(g0.z, lo.z - margin)};
    hi = {std::min(g1.x, hi.x + margin), std::min(g1.y, hi.y + margin), std::min(g1.z, hi.z + margin)};
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x)
                if (changedAt_[static_cast<std::size_t>(base_.grid.index({x, y, z}))] > since) return true;
    return false;
}

void Rerouter::commit(std::vector<Trip>& next)
{
    ++commits_;
    memos_.clear();
    // The cells of the trips that go and of those that come (trips as they were are matched by
    // their cube and cells) are what changed near them (changedNear()).
    if (changedAt_.empty()) changedAt_.assign(static_cast<std::size_t>(base_.grid.size()), 0);
    {
        std::unordered_map<std::uint64_t, int> oldKeys, newKeys;
        for (const Trip& t : plan_) ++oldKeys[tripKey(t)];
        for (const Trip& t : next) ++newKeys[tripKey(t)];
        auto mark = [&](const Trip& t) {
            for (const Step& s : t.steps) {
                changedAt_[static_cast<std::size_t>(s.from)] = commits_;
                changedAt_[static_cast<std::size_t>(s.to)] = commits_;
            }
        };
        // A trip on one side that the other side does not have (as often) changed.
        auto markUnmatched = [&](const std::vector<Trip>& trips, std::unordered_map<std::uint64_t, int>& other) {
            for (const Trip& t : trips) {
                int& c = other[tripKey(t)];
                if (c > 0)
                    --c;
                else
                    mark(t);
            }
        };
        markUnmatched(next, oldKeys);
        markUnmatched(plan_, newKeys);
    }
    // Trips of one cube that now follow each other are one trip.
    plan_.clear();
    cost_ = 0;
    for (Trip& t : next) {
        cost_ += t.cost();
        if (!plan_.empty() && plan_.back().slot == t.slot)
            plan_.back().steps.insert(plan_.back().steps.end(), t.steps.begin(), t.steps.end());
        else
            plan_.push_back(std::move(t));
    }
    boxes();
}

bool Rerouter::shortcut(int a, std::size_t i, std::size_t j)
{
    int from = -1, to = -1;
    split(a, i, j, {}, from, to);
    const std::size_t n = others_.size();
    limitRepairs(bound(from, to));
    const Phase before = phase({{a, from}}, true);
    const Phase after = phase({{a, to}});
    std::vector<Cost> limit(n + 1, -1);
    for (std::size_t t = lo_; t <= hi_; ++t) limit[t] = cost_ - 1 - before.prefix[t] - after.suffix(t);
    const std::vector<Insertion> in = insertions(from, to, {{a, from}}, limit);
    std::size_t best = n + 1;
    Cost bestCost = cost_;
    for (std::size_t t = lo_; t <= hi_; ++t) {
        if (in[t].cost >= kNone) continue;
        const Cost c = before.prefix[t] + in[t].cost + after.suffix(t);
        if (c < bestCost) {
            bestCost = c;
            best = t;
        }
    }
    if (best > n) return false;
    assemble(before, best, in[best], nullptr, 0, nullptr, after);
    return true;
}

bool Rerouter::twoTrips(const Phase& before, const Leg& first, const Phase& between, const Leg& second,
                        const Phase& after, Cost& bestCost, Choice& choice)
{
    const std::size_t n = others_.size();
    // What the plan costs at least around each point in the window, the other trip at its bound.
    std::vector<Cost> restAfter(n + 1, kHuge), restBefore(n + 1, kHuge);
    Cost low = kHuge;
    for (std::size_t t = hi_ + 1; t-- > lo_;) {
        low = std::min(low, between.prefix[t] + after.suffix(t));
        restAfter[t] = low - between.prefix[t]; // min over t2 >= t of the trips between and after
    }
    low = kHuge;
    for (std::size_t t = lo_; t <= hi_; ++t) {
        low = std::min(low, before.prefix[t] - between.prefix[t]);
        restBefore[t] = low + between.prefix[t]; // min over t1 <= t of the trips before and between
    }
    std::vector<Cost> limit(n + 1, -1);
    for (std::size_t t = lo_; t <= hi_; ++t)
        limit[t] = bestCost - 1 - bound(second.from, second.to) - before.prefix[t] - restAfter[t];
    std::vector<Insertion> one = insertions(first.from, first.to, first.stands, limit);
    for (std::size_t t = lo_; t <= hi_; ++t)
        limit[t] = bestCost - 1 - bound(first.from, first.to) - after.suffix(t) - restBefore[t];
    std::vector<Insertion> two = insertions(second.from, second.to, second.stands, limit);
    // The cheapest t1 <= t2: for each t2 the best t1 so far.
    Cost lead = kHuge;
    std::size_t leadAt = n + 1, best1 = 0, best2 = 0;
    bool found = false;
    for (std::size_t t = lo_; t <= hi_; ++t) {
        if (one[t].cost < kNone) {
            const Cost c = before.prefix[t] + one[t].cost - between.prefix[t];
            if (c < lead) {
                lead = c;
                leadAt = t;
            }
        }
        if (two[t].cost >= kNone || leadAt > n) continue;
        const Cost c = lead + between.prefix[t] + two[t].cost + after.suffix(t);
        if (c < bestCost) {
            bestCost = c;
            best1 = leadAt;
            best2 = t;
            found = true;
        }
    }
    if (!found) return false;
    choice.t1 = best1;
    choice.t2 = best2;
    choice.first = std::move(one[best1]);
    choice.second = std::move(two[best2]);
    return true;
}

bool Rerouter::swap(int a, int b)
{
    const int endA = endOf(b), endB = endOf(a);
    int startA = -1, unused = -1;
    split(a, 0, tripsOf(a), {b}, startA, unused);
    const int startB = base_.cell_of[b];
    limitRepairs(bound(startA, endA) + bound(startB, endB));
    const Phase none = phase({{a, startA}, {b, startB}}, true);
    const Phase both = phase({{a, endA}, {b, endB}});
    Cost bestCost = cost_;
    Choice choice;
    Phase bestMid;
    for (int order = 0; order < 2 && !timeUp(); ++order) {
        // f travels first, g after it.
        const int f = order == 0 ? a : b, g = order == 0 ? b : a;
        const int sf = order == 0 ? startA : startB, ef = order == 0 ? endA : endB;
        const int sg = order == 0 ? startB : startA, eg = order == 0 ? endB : endA;
        if (ef == sg) continue;
        Phase mid = phase({{f, ef}, {g, sg}});
        if (twoTrips(none, {sf, ef, {{f, sf}, {g, sg}}}, mid, {sg, eg, {{f, ef}, {g, sg}}}, both, bestCost, choice))
            bestMid = std::move(mid);
    }
    if (bestMid.prefix.empty()) return false;
    assemble(none, choice.t1, choice.first, &bestMid, choice.t2, &choice.second, both);
    return true;
}

bool Rerouter::repark(int a, std::size_t i, std::size_t j, std::size_t cells)
{
    int from = -1, to = -1;
    split(a, i, j, {}, from, to);
    if (from == to) return false;
    // Cells to wait on: the empty cells off the target nearest to where the cube goes, in the
    // configuration where its journey's last trip started.
    reset();
    for (std::size_t t = 0; t < hi_; ++t) jump(*others_[t]);
    scratch_.grid.set(to, a);
    std::vector<int> waits;
    if (!scratch_.grid.occupied(from) || scratch_.grid.at(from) == a) scratch_.grid.clear(from);
    search_.run(scratch_.grid, to, [&](int cell, int) {
        if (cell != from && base_.want[cell] < 0) waits.push_back(cell);
        return waits.size() >= cells;
    });
    scratch_.grid.clear(to);
    if (waits.empty()) return false;
    limitRepairs(bound(from, to));
    const Phase before = phase({{a, from}}, true);
    const Phase after = phase({{a, to}});
    Cost bestCost = cost_;
    Choice choice;
    Phase bestMid;
    for (int w : waits) {
        if (timeUp()) break;
        Phase mid = phase({{a, w}});
        if (twoTrips(before, {from, w, {{a, from}}}, mid, {w, to, {{a, w}}}, after, bestCost, choice))
            bestMid = std::move(mid);
    }
    if (bestMid.prefix.empty()) return false;
    assemble(before, choice.t1, choice.first, &bestMid, choice.t2, &choice.second, after);
    return true;
}

} // namespace reroute

int rerouteTrips(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch, unsigned seed,
                 RerouteStats* stats, RerouteStall stall)
{
    const std::size_t before = steps.size();
    const int n = static_cast<int>(p.cell_of.size());
    reroute::Rerouter r(p, watch, deadline_cpu_s, steps);
    std::mt19937 rng(seed);
    auto l1 = [&](int from, int to) { return cellsL1(p.grid.cell(from), p.grid.cell(to)); };
    auto improved = [&] { watch.offerPlan(static_cast<int>(r.steps().size())); };
    struct Pair {
        int gain, a, b;
        bool hopeless = false; // the new trips' move bounds no less than the journeys' cost
    };
    bool hopelessSeen = false; // stats: a hopeless pair of the current list was tried
    // The list of pairs lives across rounds: a round that yields to the single cubes (below)
    // goes on where it stopped, and the list is built again once it has been worked through.
    std::vector<Pair> pairs;
    std::size_t nextPair = 0;
    bool listGained = false; // a swap of the current list made the plan cheaper
    // Per cube, its journey (Rerouter::journeyKey()) when waiting on another cell last failed.
    std::vector<std::uint64_t> reparkFailed(static_cast<std::size_t>(n), 0);
    std::vector<char> reparkTried(static_cast<std::size_t>(n), 0);
    std::set<std::pair<int, std::uint64_t>> tried; // stats only
    // Per cube, the plan's commits when its journey last got no cheaper (-1: not since it last
    // did, or never tried). Its searches see the plan round its journey; while no commit since has
    // changed a cell within one of the box round it, it is not tried again (JWST, seed 1, 240 s:
    // such cubes found 1 shortening in 3,384 tries, for 16 s of the single cubes' 112 s), but a
    // round that finds nothing ends only after one that tried every cube.
    constexpr int kNearChange = 1;
    std::vector<int> failedAt(static_cast<std::size_t>(n), -1);
    bool full = false;
    // The list's head: its pairs whose L1 travel falls (before those whose travel stays or grows,
    // and the hopeless ones).
    std::size_t headEnd = 0;
    bool headGained = false; // stats: a swap of the current list's head made the plan cheaper

    // The plan's length after each round that found something, for the stall rule: (processor
    // time, maneuvers), kept where `record` (a round's end). The rule is asked before each swap
    // too, once the pass has found something (so never before its first gain) and the swap list
    // has run a window: a swap list that gained nothing ran 2-17 s past the window on JWST when
    // it was asked only at a round's end.
    std::vector<std::pair<double, std::size_t>> lengths{{watch.cpu(), before}};
    bool stalledMidRound = false;
    auto stalled = [&](bool record) {
        if (stall.window_s <= 0) return false;
        const double now = watch.cpu();
        const std::size_t length = r.maneuvers();
        if (record) lengths.emplace_back(now, length);
        // The latest length at least a window back.
        auto then = std::upper_bound(lengths.begin(), lengths.end(), now - stall.window_s,
                                     [](double t, const auto& e) { return t < e.first; });
        if (then == lengths.begin()) return false;
        --then;
        const double gained = static_cast<double>(then->second) - static_cast<double>(length);
        return gained < stall.min_per_s * (now - then->first);
    };
    for (bool any = true; any && !r.timeUp();) {
        any = false;
        if (stats) ++stats->rounds;
        const double t0 = watch.cpu();
        long skipped = 0;
        // Each cube's journey: the longest part of it that gets cheaper in one trip (the whole
        // of it, all but one trip, ...), else in two by way of a better cell to wait on.
        std::vector<int> order;
        for (int s = 0; s < n; ++s)
            if (r.tripsOf(s) > 0) order.push_back(s);
        std::shuffle(order.begin(), order.end(), rng);
        bool complete = true; // every cube tried
        for (int s : order) {
            if (r.timeUp() || !watch.poll(n, static_cast<int>(before))) {
                complete = false;
                break;
            }
            const std::size_t us = static_cast<std::size_t>(s);
            if (!full && failedAt[us] >= 0 && !r.changedNear(s, failedAt[us], kNearChange)) {
                ++skipped;
                continue;
            }
            const std::size_t k = r.tripsOf(s);
            bool done = false;
            for (std::size_t span = k; span >= 1 && !done && !r.timeUp(); --span)
                for (std::size_t i = 0; i + span <= k && !done; ++i) done = r.shortcut(s, i, i + span);
            // Waiting on another cell seldom pays once it has failed (JWST, seed 1, 240 s: 18
            // successes in the pass's first 24 rounds, 15 of them in the first eight, for 26.9 s
            // of its 152 s), so it is tried again only once the cube's own journey has changed.
            const std::uint64_t key = done || k < 2 ? 0 : r.journeyKey(s);
            if (!done && k >= 2 && !(reparkTried[us] && reparkFailed[us] == key)) {
                if (stats) {
                    ++stats->reparks;
                    stats->distinct_reparks += tried.insert({s, key}).second;
                }
                for (std::size_t span = k; span >= 2 && !done && !r.timeUp(); --span)
                    for (std::size_t i = 0; i + span <= k && !done; ++i)
                        done = r.repark(s, i, i + span, reroute::kWaitCells);
                if (!done && !r.timeUp()) {
                    reparkTried[us] = 1;
                    reparkFailed[us] = key;
                }
            }
            if (done) improved();
            failedAt[us] = done || r.timeUp() ? -1 : r.commits();
            any = any || done;
        }
        if (stats) {
            stats->skipped += skipped;
            stats->last_round_full = complete && skipped == 0;
        }
        full = false;
        const double singles_s = watch.cpu() - t0;
        const double pairsFrom = watch.cpu();
        // Two cubes of a type swapping their end cells, the pairs whose L1 travel falls most first;
        // pairs whose L1 travel grows by up to two cells too (their trips can still get cheaper:
        // ISS at 20 s, seeds 1-4, 481 commands on average with falling L1 only, 447 with these).
        if (nextPair >= pairs.size()) {
            std::vector<int> end(static_cast<std::size_t>(n));
            for (int s = 0; s < n; ++s) end[static_cast<std::size_t>(s)] = r.endOf(s);
            // The candidates grow as n^2 (one type: every pair): the list keeps the best kMaxPairs,
            // and building it stops with the budget.
            constexpr std::size_t kMaxPairs = 1u << 20;
            auto byGain = [](const Pair& x, const Pair& y) { return x.gain > y.gain; };
            pairs.clear();
            nextPair = 0;
            listGained = headGained = false;
            for (int a = 0; a < n && !r.timeUp(); ++a) {
                for (int b = a + 1; b < n; ++b) {
                    const std::size_t ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
                    if (p.type_of[a] != p.type_of[b]) continue;
                    const int was = l1(p.cell_of[a], end[ua]) + l1(p.cell_of[b], end[ub]);
                    const int now = l1(p.cell_of[a], end[ub]) + l1(p.cell_of[b], end[ua]);
                    if (now <= was + reroute::kSwapSlack) pairs.push_back({was - now, a, b});
                }
                if (pairs.size() > 2 * kMaxPairs) {
                    std::nth_element(pairs.begin(), pairs.begin() + kMaxPairs, pairs.end(), byGain);
                    pairs.resize(kMaxPairs);
                }
            }
            std::stable_sort(pairs.begin(), pairs.end(), byGain);
            // Pairs whose two new trips cost at least as much at their move bound as the two
            // journeys do now can make the plan cheaper only by what re-pathing the others gains
            // (JWST, seed 1, 240 s: 0 of 753 such swaps did, about 8 % of the swaps' time), so
            // they come last.
            const std::vector<reroute::Cost> journey = r.journeyCosts();
            auto least = [&](int from, int to) {
                return reroute::Cost{fewestManeuvers(p.grid.cell(from), p.grid.cell(to))} * kMoveCost;
            };
            for (Pair& q : pairs) {
                const std::size_t ua = static_cast<std::size_t>(q.a), ub = static_cast<std::size_t>(q.b);
                q.hopeless = least(p.cell_of[ua], end[ub]) + least(p.cell_of[ub], end[ua]) >= journey[ua] + journey[ub];
            }
            std::stable_partition(pairs.begin(), pairs.end(), [](const Pair& q) { return !q.hopeless; });
            hopelessSeen = false;
            headEnd = static_cast<std::size_t>(
                std::find_if(pairs.begin(), pairs.end(), [](const Pair& q) { return q.hopeless || q.gain <= 0; }) -
                pairs.begin());
        }
        // A swap re-paths the trips its cubes now block or free, which gives single cubes' journeys
        // new room: once the swaps have found something and taken as long as the last pass over
        // the single cubes, that pass comes first again (JWST, on a finished 5,187-command plan,
        // 60 s: the single cubes gained 216 in their first 10 s, the swaps after them 174 in 50 s).
        bool gained = false;
        for (; nextPair < pairs.size(); ++nextPair) {
            // A head that made the plan cheaper is followed by a new list (the ends have changed)
            // before the rest of this one: on JWST the pairs whose L1 travel falls found three
            // times as many shortenings per pair tried as the rest of the list.
            if (nextPair == headEnd && listGained) {
                if (stats) ++stats->head_cuts;
                nextPair = pairs.size();
                break;
            }
            if (r.timeUp() || !watch.poll(n, static_cast<int>(before))) break;
            if (gained && watch.cpu() - pairsFrom > singles_s) break;
            // Asked once the swap list itself has run a window (from the last round's end, the
            // single cubes' time would count against the swaps before they had tried one).
            const bool ask = stall.window_s > 0 && (any || gained || lengths.size() > 1) &&
                             watch.cpu() - pairsFrom >= stall.window_s;
            if (ask && stalled(false)) {
                stalledMidRound = true;
                break;
            }
            const Pair& q = pairs[nextPair];
            if (stats) {
                stats->tail_after_gain += nextPair >= headEnd && headGained;
                stats->hopeless_swaps += q.hopeless;
                stats->hopeless_swaps_first += !q.hopeless && hopelessSeen;
                hopelessSeen = hopelessSeen || q.hopeless;
                stats->swaps_rule_passed += ask;
            }
            if (r.swap(q.a, q.b)) {
                improved();
                gained = listGained = true;
                headGained = headGained || nextPair < headEnd;
            }
        }
        // A list worked through with a swap found builds the next one (the ends have changed).
        any = any || gained || (nextPair >= pairs.size() && listGained);
        if (stalledMidRound) {
            if (stats) stats->stalled = true;
            break;
        }
        // Where no one cube and no pair gets cheaper: three cubes of a type rotating their end
        // cells (a to b's, b to c's, c to a's), which no swap of two reaches when each swap alone
        // makes the plan dearer.
        // Nothing found with cubes skipped: first once more with every cube.
        if (!any && skipped > 0 && !r.timeUp())
            any = full = true;
        else if (!any && !r.timeUp())
            any = reroute::rotateEnds(r, p, watch, static_cast<int>(before), improved);
        if (any && stalled(true)) {
            if (stats) stats->stalled = true;
            break;
        }
    }
    // The passes accept a lower cost (maneuvers, then traversals), which may in rare cases mean
    // more maneuvers: the plan is kept only if it is not longer.
    std::vector<Step> after = r.steps();
    if (after.size() <= before) steps = std::move(after);
    return static_cast<int>(before) - static_cast<int>(steps.size());
}

} // namespace evmc::core::planner_detail
