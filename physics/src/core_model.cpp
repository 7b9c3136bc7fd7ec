#include "evmc/physics/core_model.h"

#include "evmc/physics/vec3.h"

#include <cmath>

namespace evmc::physics {

double demagnetizingFactor(double m)
{
    if (!(m > 1.0000001)) return 1.0 / 3.0;
    const double s = std::sqrt(m * m - 1);
    return (m * std::log(m + s) / s - 1) / (m * m - 1);
}

double apparentPermeability(double mu_i, double n) { return mu_i / (1 + n * (mu_i - 1)); }

PhysicalCore::PhysicalCore(const CoilSpec& spec)
{
    demagnetizing_factor = demagnetizingFactor(spec.core_length_m / (2 * spec.core_radius_m));
    apparent_mu = apparentPermeability(spec.core_mu_initial, demagnetizing_factor);
    saturation_A_m = spec.core_saturation_T / kMu0;
    turns = spec.turns;
    length_m = spec.winding_length_m > 0 ? spec.winding_length_m : spec.core_length_m;
}

double PhysicalCore::magnetization_A_m(double current_A) const
{
    const double h = turns * current_A / length_m;
    return saturation_A_m * std::tanh((apparent_mu - 1) * h / saturation_A_m);
}

double PhysicalCore::forceScale(double current_A) const
{
    const double i = std::fabs(current_A);
    if (i < 1e-12) return apparent_mu * apparent_mu; // the linear limit
    const double ratio = 1 + magnetization_A_m(i) * length_m / (turns * i);
    return ratio * ratio;
}

} // namespace evmc::physics
