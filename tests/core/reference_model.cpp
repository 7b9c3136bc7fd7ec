#include "reference_model.h"

#include <cstdlib>
#include <sstream>

namespace evmc::test {

namespace {
std::string str(const P2& p)
{
    std::ostringstream s;
    s << "(" << p.v[0] / 2.0 << ", " << p.v[1] / 2.0 << ", " << p.v[2] / 2.0 << ")";
    return s.str();
}
} // namespace

std::string checkPlan(const core::Lattice& before, const core::ResolvedManeuver& m, const core::MagnetPlan& plan)
{
    using core::MagnetRole;
    const std::set<int> involved{m.cube_id, m.pivot_id, m.destination_id};
    std::set<std::pair<int, int>> on; // (cube, magnet) switched on and not yet off
    std::map<std::pair<int, int>, int> onPolarity;

    for (const core::Phase& ph : plan.phases) {
        std::map<int, std::vector<const core::MagnetAssignment*>> pairs;
        for (const auto& a : ph.assignments) {
            if (!involved.count(a.cube_id))
                return "magnet of uninvolved cube " + std::to_string(a.cube_id) + " switched";
            if (a.magnet_id < 1 || a.magnet_id > 12) return "bad magnet id";
            if (a.duty < 0 || a.duty > 255) return "bad duty";
            if (a.polarity == 0) {
                if (!on.erase({a.cube_id, a.magnet_id})) return "a magnet that was not on is switched off";
                continue;
            }
            pairs[a.pair].push_back(&a);
            on.insert({a.cube_id, a.magnet_id});
            onPolarity[{a.cube_id, a.magnet_id}] = a.polarity;
        }
        for (const auto& [id, list] : pairs) {
            if (list.size() != 2)
                return "pair " + std::to_string(id) + " has " + std::to_string(list.size()) + " magnets";
            WorldMagnet w[2];
            for (int k = 0; k < 2; ++k) {
                const auto* a = list[k];
                const core::Cube* cube = before.find(a->cube_id);
                const bool moved = a->cube_id == m.cube_id && ph.kind == core::PhaseKind::Catch;
                w[k] = worldMagnet(moved ? m.to : cube->cell, moved ? m.final_orientation : cube->orientation,
                                   a->magnet_id);
            }
            if (list[0]->cube_id == list[1]->cube_id) return "pair on one cube";
            if (!(w[0].centre == w[1].centre))
                return "pair not adjacent: " + str(w[0].centre) + " vs " + str(w[1].centre);
            if (w[0].axis != w[1].axis) return "pair not parallel";
            const int p0 = list[0]->polarity * w[0].sign, p1 = list[1]->polarity * w[1].sign;
            const bool repel = list[0]->role == MagnetRole::Launch;
            if (repel && p0 != p1) return "repelling pair with opposite world polarity";
            if (!repel && p0 != -p1) return "attracting pair with equal world polarity";
            if (list[0]->world_polarity != p0 || list[1]->world_polarity != p1) return "world_polarity field disagrees";
            // Where each role must sit.
            const P2 c = doubled(m.from);
            P2 expect = c;
            switch (list[0]->role) {
            case MagnetRole::Hinge:
                for (int k = 0; k < 3; ++k) expect.v[k] += m.i[k] + m.j[k];
                if (w[0].axis != static_cast<int>(m.request.axis)) return "hinge not along the rotation axis";
                break;
            case MagnetRole::Launch:
                for (int k = 0; k < 3; ++k) expect.v[k] += m.i[k] - m.j[k];
                break;
            case MagnetRole::Catch: {
                // On the face shared by the final cell and the catching cube, opposite the hinge.
                const core::Cube* d = before.find(m.destination_id);
                P2 face;
                for (int k = 0; k < 3; ++k) face.v[k] = m.to[k] + d->cell[k];
                P2 hinge = c;
                for (int k = 0; k < 3; ++k) hinge.v[k] += m.i[k] + m.j[k];
                for (int k = 0; k < 3; ++k) expect.v[k] = 2 * face.v[k] - hinge.v[k];
                break;
            }
            case MagnetRole::Hold: {
                const core::Cube* o = before.find(m.pivot_id);
                const core::Cube* d = before.find(m.destination_id);
                int touching = 0;
                for (int k = 0; k < 3; ++k) touching += std::abs(o->cell[k] - d->cell[k]);
                if (touching != 1) return "holding pair between cubes that do not touch";
                // On their shared face, on one of its two edges that run orthogonal to the
                // launching magnets: the face centre moved half a cube along the rotation axis.
                const int ax = static_cast<int>(m.request.axis);
                P2 face;
                for (int k = 0; k < 3; ++k) face.v[k] = o->cell[k] + d->cell[k];
                int normal = 0;
                for (int k = 0; k < 3; ++k)
                    if (o->cell[k] != d->cell[k]) normal = k;
                if (w[0].axis == ax || w[0].axis == normal) return "holding pair not orthogonal to the launching pair";
                for (int k = 0; k < 3; ++k) {
                    const int diff = w[0].centre.v[k] - face.v[k];
                    if (k == ax ? std::abs(diff) != 1 : diff != 0) return "holding magnet off the shared face";
                }
                expect = w[0].centre;
                break;
            }
            }
            if (!(w[0].centre == expect))
                return std::string("pair ") + core::roleName(list[0]->role) + " at " + str(w[0].centre) +
                       ", expected " + str(expect);
        }
        if (ph.kind == core::PhaseKind::Travel) {
            for (const auto& a : plan.phases[0].assignments)
                if (a.role == MagnetRole::Launch && on.count({a.cube_id, a.magnet_id}))
                    return "launch magnet still on in Travel";
        }
    }
    for (const auto& a : plan.release) {
        if (a.polarity != 0) return "release switches a magnet on";
        on.erase({a.cube_id, a.magnet_id});
    }
    if (!on.empty()) return "a magnet stays on after the maneuver";
    return {};
}

} // namespace evmc::test
