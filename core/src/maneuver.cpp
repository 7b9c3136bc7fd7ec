#include "evmc/core/maneuver.h"

#include "evmc/core/message.h"

#include <algorithm>

namespace evmc::core {

const char* directionName(Direction d) { return d == Direction::CCW ? "CCW" : "CW"; }
// Also a file and option value: the marker only lets the front ends show it translated.
const char* kindName(ManeuverKind k) { return k == ManeuverKind::Pivot ? EVMC_MSG("pivot") : EVMC_MSG("traversal"); }
int kindDegrees(ManeuverKind k) { return k == ManeuverKind::Pivot ? 180 : 90; }

std::array<Vec3i, 4> inPlaneDirections(Axis axis)
{
    const int a = axisIndex(axis);
    const Axis b = axisFromIndex((a + 1) % 3), c = axisFromIndex((a + 2) % 3);
    return {unit(b), unit(c), unit(b, -1), unit(c, -1)};
}

Vec3i motionDirection(Axis axis, Direction d, const Vec3i& i)
{
    const Vec3i a = unit(axis);
    return d == Direction::CCW ? cross(i, a) : cross(a, i);
}

namespace {

// Checked on every request: no heap allocation until a refusal or a result is built.
struct Candidate {
    Vec3i i, j;
    int pivotId = 0;
    ManeuverKind kind = ManeuverKind::Pivot;
    std::array<Vec3i, 6> blocking{};
    int blockingCount = 0;
};

// Checks one pivot neighbour; fills the kind and the blocking cells.
void check(const Lattice& lat, const Vec3i& c, Candidate& k)
{
    const Vec3i& i = k.i;
    const Vec3i& j = k.j;
    k.kind = lat.occupied(c + i + j) ? ManeuverKind::Traversal : ManeuverKind::Pivot;
    auto need = [&](const Vec3i& cell) {
        if (lat.occupied(cell)) k.blocking[k.blockingCount++] = cell;
    };
    if (k.kind == ManeuverKind::Traversal) {
        need(c + j);
        need(c - i);
        need(c - i + j);
    } else {
        need(c + i + j);
        need(c + j);
        need(c + j * 2);
        need(c + i + j * 2);
        need(c - i);
        need(c - i + j);
    }
}

ResolvedManeuver build(const Lattice& lat, const Cube& cube, const ManeuverRequest& req, const Candidate& k)
{
    ResolvedManeuver m;
    m.request = req;
    m.kind = k.kind;
    m.cube_id = cube.id;
    m.pivot_id = k.pivotId;
    m.from = cube.cell;
    m.pivot_cell = cube.cell + k.i;
    m.i = k.i;
    m.j = k.j;
    m.hinge_centre2 = cube.cell * 2 + k.i + k.j;
    const Orientation quarter = Orientation::quarterTurn(req.axis, directionSign(req.direction));
    const Vec3i& c = cube.cell;
    const Vec3i& i = k.i;
    const Vec3i& j = k.j;
    if (k.kind == ManeuverKind::Traversal) {
        m.to = c + j;
        m.rotation = quarter;
        m.destination_id = lat.idAt(c + i + j);
        m.required_occupied = {c + i, c + i + j};
        m.required_empty = {c + j, c - i, c - i + j};
    } else {
        m.to = c + i + j;
        m.rotation = quarter * quarter;
        m.destination_id = k.pivotId;
        m.required_occupied = {c + i};
        m.required_empty = {c + i + j, c + j, c + j * 2, c + i + j * 2, c - i, c - i + j};
    }
    m.final_orientation = m.rotation * cube.orientation;
    return m;
}

Refusal refuse(RefusalKind kind, const ManeuverRequest& req)
{
    Refusal r;
    r.kind = kind;
    r.request = req;
    return r;
}

} // namespace

Resolution resolve(const Lattice& lat, const ManeuverRequest& req)
{
    Resolution out;
    const Cube* cube = lat.find(req.cube_id);
    if (!cube) {
        out.refusal = refuse(RefusalKind::UnknownCube, req);
        return out;
    }
    const Vec3i c = cube->cell;

    Candidate candidates[4];
    int count = 0;
    if (req.pivot_id != 0) {
        const Cube* p = lat.find(req.pivot_id);
        if (!p) {
            out.refusal = refuse(RefusalKind::UnknownPivot, req);
            return out;
        }
        const Vec3i d = p->cell - c;
        bool neighbour = false;
        for (const Vec3i& i : inPlaneDirections(req.axis)) neighbour |= (i == d);
        if (!neighbour) {
            out.refusal = refuse(RefusalKind::PivotNotNeighbour, req);
            out.refusal->pivot_id = req.pivot_id;
            return out;
        }
        candidates[count++] = {d, motionDirection(req.axis, req.direction, d), p->id, {}, {}, 0};
    } else {
        for (const Vec3i& i : inPlaneDirections(req.axis)) {
            const int pid = lat.idAt(c + i);
            if (pid) candidates[count++] = {i, motionDirection(req.axis, req.direction, i), pid, {}, {}, 0};
        }
    }
    if (count == 0) {
        out.refusal = refuse(RefusalKind::NoNeighbour, req);
        return out;
    }

    int best = -1;
    for (int n = 0; n < count; ++n) {
        check(lat, c, candidates[n]);
        if (candidates[n].blockingCount == 0) {
            best = n;
            break;
        }
    }
    if (best < 0) {
        int fewest = 0;
        for (int n = 1; n < count; ++n)
            if (candidates[n].blockingCount < candidates[fewest].blockingCount) fewest = n;
        Refusal r = refuse(RefusalKind::Obstructed, req);
        r.pivot_id = candidates[fewest].pivotId;
        r.blocking_cells.assign(candidates[fewest].blocking.begin(),
                                candidates[fewest].blocking.begin() + candidates[fewest].blockingCount);
        for (const Vec3i& b : r.blocking_cells) r.blocking_ids.push_back(lat.idAt(b));
        out.refusal = std::move(r);
        return out;
    }
    if (!lat.staysConnectedWithout(cube->id)) {
        Refusal r = refuse(RefusalKind::WouldSplit, req);
        r.pivot_id = candidates[best].pivotId;
        out.refusal = std::move(r);
        return out;
    }
    out.maneuver = build(lat, *cube, req, candidates[best]);
    return out;
}

void apply(Lattice& lattice, const ResolvedManeuver& m) { lattice.place(m.cube_id, m.to, m.final_orientation); }

Message Refusal::message() const
{
    const std::string cube = std::to_string(request.cube_id);
    const std::string plane = std::string(1, axisName(request.axis));
    switch (kind) {
    case RefusalKind::UnknownCube: return {EVMC_MSG("there is no cube %1"), {cube}};
    case RefusalKind::UnknownPivot:
        return {EVMC_MSG("the named pivot cube %1 does not exist"), {std::to_string(request.pivot_id)}};
    case RefusalKind::PivotNotNeighbour:
        return {EVMC_MSG("cube %1 is not a face neighbour of cube %2 in the plane perpendicular to %3"),
                {std::to_string(request.pivot_id), cube, plane}};
    case RefusalKind::NoNeighbour:
        return {EVMC_MSG("cube %1 has no face neighbour in the plane perpendicular to %2 to pivot on"), {cube, plane}};
    case RefusalKind::Obstructed: {
        std::string cells;
        for (std::size_t n = 0; n < blocking_cells.size(); ++n) {
            if (n) cells += ", ";
            cells += toString(blocking_cells[n]) + " (cube " + std::to_string(blocking_ids[n]) + ")";
        }
        return {EVMC_MSG("the path of cube %1 about cube %2 is obstructed by %3"),
                {cube, std::to_string(pivot_id), cells}};
    }
    case RefusalKind::WouldSplit:
        return {EVMC_MSG("moving cube %1 would split the structure: the other cubes would lose face contact"), {cube}};
    }
    return {"", {}};
}

} // namespace evmc::core
