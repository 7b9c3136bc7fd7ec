#include "evmc/physics/filament.h"

#include <cmath>
#include <numeric>
#include <string>

namespace evmc::physics {

void Elements::reserve(std::size_t n)
{
    for (auto* v : {&x, &y, &z, &dx, &dy, &dz}) v->reserve(n);
}

void Elements::push(const Vec3& m, const Vec3& d)
{
    x.push_back(m.x);
    y.push_back(m.y);
    z.push_back(m.z);
    dx.push_back(d.x);
    dy.push_back(d.y);
    dz.push_back(d.z);
}

Discretization discretize(const CoilSpec& coil, const CoilPose& pose, long elements, FilamentShape shape)
{
    Discretization out;
    discretizeInto(out, coil, pose, elements, shape);
    return out;
}

void discretizeInto(Discretization& out, const CoilSpec& coil, const CoilPose& pose, long elements, FilamentShape shape)
{
    for (auto* v :
         {&out.elements.x, &out.elements.y, &out.elements.z, &out.elements.dx, &out.elements.dy, &out.elements.dz})
        v->clear();
    out.runs.clear();
    out.error.reset();
    const CoilDerived d = derive(coil);
    if (elements < 3L * d.layers) {
        out.error = core::Message{EVMC_MSG("%1 elements are too few for a coil of %2 layer(s)"),
                                  {std::to_string(elements), std::to_string(d.layers)}};
        return;
    }
    if (shape == FilamentShape::Loops && (elements % d.turns != 0 || elements / d.turns < 3)) {
        out.error = core::Message{
            EVMC_MSG(
                "the loop filament needs a whole number (3 or more) of elements per turn: %1 elements for %2 turns"),
            {std::to_string(elements), std::to_string(d.turns)}};
        return;
    }
    const Vec3 w = pose.axis, u = pose.reference, v = cross(pose.axis, pose.reference);
    auto at = [&](double radius, double angle, double axial) {
        return pose.center + u * (radius * std::cos(angle)) + v * (radius * std::sin(angle)) + w * axial;
    };
    out.elements.reserve(static_cast<std::size_t>(elements));
    const double p = d.pitch_m;
    long assigned = 0;
    int turns_before = 0;
    for (int k = 0; k < d.layers; ++k) {
        const int n = d.turnsInLayer(k);
        const double r = d.layerRadius_m(k);
        // Elements are shared out in proportion to the turns, the remainder on the last layer.
        const long dk = (k == d.layers - 1) ? elements - assigned
                                            : std::lround(double(elements) * (turns_before + n) / d.turns) - assigned;
        assigned += dk;
        turns_before += n;
        const double half = 0.5 * n * p;
        ElementRun run;
        run.begin = out.elements.size();
        if (shape == FilamentShape::Helix) {
            const double dir = (k % 2 == 0) ? 1.0 : -1.0;
            // s = n i / dk turns: after dk / gcd(dk, n) elements the helix has made n / gcd whole turns.
            const long g = std::gcd(dk, long(n));
            run.period = std::size_t(dk / g);
            run.shift_m = w * (dir * double(n / g) * p);
            Vec3 prev = at(r, 0, -dir * half);
            for (long i = 1; i <= dk; ++i) {
                const double s = double(n) * double(i) / double(dk); // turns travelled
                const Vec3 next = at(r, 2 * kPi * s, -dir * half + dir * s * p);
                out.elements.push((prev + next) * 0.5, next - prev);
                prev = next;
            }
        } else {
            const long m = elements / d.turns;
            run.period = std::size_t(m);
            run.shift_m = w * p;
            for (int j = 0; j < n; ++j) {
                const double axial = -half + (j + 0.5) * p;
                Vec3 prev = at(r, 0, axial);
                for (long i = 1; i <= m; ++i) {
                    const Vec3 next = at(r, 2 * kPi * double(i) / double(m), axial);
                    out.elements.push((prev + next) * 0.5, next - prev);
                    prev = next;
                }
            }
        }
        run.count = out.elements.size() - run.begin;
        out.runs.push_back(run);
    }
}

} // namespace evmc::physics
