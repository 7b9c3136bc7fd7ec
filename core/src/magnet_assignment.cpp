#include "evmc/core/magnet_assignment.h"

#include "evmc/core/cube_geometry.h"
#include "evmc/core/message.h"

#include <stdexcept>

namespace evmc::core {

const char* phaseName(PhaseKind p)
{
    switch (p) {
    case PhaseKind::Launch: return EVMC_MSG("Launch");
    case PhaseKind::Travel: return EVMC_MSG("Travel");
    case PhaseKind::Catch: return EVMC_MSG("Catch");
    }
    return "";
}

const char* roleName(MagnetRole r)
{
    switch (r) {
    case MagnetRole::Launch: return EVMC_MSG("launch");
    case MagnetRole::Hinge: return EVMC_MSG("hinge");
    case MagnetRole::Hold: return EVMC_MSG("hold");
    case MagnetRole::Catch: return EVMC_MSG("catch");
    }
    return "";
}

namespace {

struct Builder {
    int duty;
    int nextPair = 0;

    // One magnet of `cube` (at `cell` with orientation `o`) on the world edge `centre2`.
    MagnetAssignment magnet(int cubeId, const Vec3i& cell, const Orientation& o, const Vec3i& centre2,
                            int worldPolarity, MagnetRole role, int pair) const
    {
        const int id = magnetAtWorldEdge(cell, o, centre2);
        if (id == 0) throw std::logic_error("magnet assignment: edge not on cube");
        MagnetAssignment a;
        a.cube_id = cubeId;
        a.magnet_id = id;
        a.polarity = bodyPolarity(o, id, worldPolarity);
        a.duty = duty;
        a.role = role;
        a.pair = pair;
        a.world_polarity = worldPolarity;
        return a;
    }

    // The pair on world edge centre2 between two cubes; the first gets world +1.
    void pair(std::vector<MagnetAssignment>& out, const Cube& first, const Vec3i& firstCell, const Orientation& firstO,
              const Cube& second, const Vec3i& centre2, bool attract, MagnetRole role)
    {
        const int p = nextPair++;
        out.push_back(magnet(first.id, firstCell, firstO, centre2, +1, role, p));
        out.push_back(magnet(second.id, second.cell, second.orientation, centre2, attract ? -1 : +1, role, p));
    }
};

MagnetAssignment off(MagnetAssignment a)
{
    a.polarity = 0;
    a.world_polarity = 0;
    return a;
}

} // namespace

MagnetPlan assignMagnets(const Lattice& lat, const ResolvedManeuver& m, const ManeuverTiming& t)
{
    const Cube* mover = lat.find(m.cube_id);
    const Cube* origin = lat.find(m.pivot_id);
    const Cube* dest = lat.find(m.destination_id);
    if (!mover || !origin || !dest) throw std::invalid_argument("assignMagnets: maneuver does not fit the lattice");

    Builder b{t.duty};
    const Vec3i c2 = m.from * 2;
    const Vec3i& i = m.i;
    const Vec3i& j = m.j;
    const Vec3i a = unit(m.request.axis);
    const bool traversal = m.kind == ManeuverKind::Traversal;

    MagnetPlan plan;
    plan.phases[0].kind = PhaseKind::Launch;
    plan.phases[1].kind = PhaseKind::Travel;
    plan.phases[2].kind = PhaseKind::Catch;
    plan.phases[0].duration_s = traversal ? t.traversal_launch_s : t.pivot_launch_s;
    plan.phases[1].duration_s = traversal ? t.traversal_travel_s : t.pivot_travel_s;
    plan.phases[2].duration_s = traversal ? t.traversal_catch_s : t.pivot_catch_s;

    // Launch: repelling pair opposite the hinge on the shared face, attracting hinge pair.
    std::vector<MagnetAssignment>& launch = plan.phases[0].assignments;
    b.pair(launch, *mover, mover->cell, mover->orientation, *origin, c2 + i - j, false, MagnetRole::Launch);
    b.pair(launch, *mover, mover->cell, mover->orientation, *origin, m.hinge_centre2, true, MagnetRole::Hinge);
    if (traversal) {
        // Origin P and destination Q = P + j share the face at P + j/2; its edges along i are
        // orthogonal to the launching magnets (which run along the rotation axis).
        const Vec3i faceCentre2 = (m.pivot_cell * 2) + j;
        b.pair(launch, *origin, origin->cell, origin->orientation, *dest, faceCentre2 + a, true, MagnetRole::Hold);
        b.pair(launch, *origin, origin->cell, origin->orientation, *dest, faceCentre2 - a, true, MagnetRole::Hold);
    }

    // Travel: the launching pair off.
    plan.phases[1].assignments = {off(launch[0]), off(launch[1])};

    // Catch: the new shared face's edge opposite the hinge, with the mover in its final pose.
    const Vec3i catchCentre2 = traversal ? c2 + i + j * 3 : c2 + i * 3 + j;
    b.pair(plan.phases[2].assignments, *mover, m.to, m.final_orientation, *dest, catchCentre2, true, MagnetRole::Catch);

    for (std::size_t k = 2; k < launch.size(); ++k) plan.release.push_back(off(launch[k]));
    for (const MagnetAssignment& c : plan.phases[2].assignments) plan.release.push_back(off(c));
    return plan;
}

} // namespace evmc::core
