#include "evmc/physics/coil.h"

#include "evmc/physics/core_model.h"
#include "evmc/physics/vec3.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace evmc::physics {

namespace {

std::string mm(double m)
{
    std::ostringstream s;
    s << m * 1e3;
    return s.str();
}
std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

double awgDiameter_m(int awg) { return 0.127e-3 * std::pow(92.0, (36.0 - awg) / 39.0); }

double awgOuterDiameter_m(int awg)
{
    // Heavy build adds roughly 10 % of the bare diameter, never less than about 15 um in all
    // (NEMA MW 1000: 34 AWG 0.160 mm bare, about 0.18 mm overall).
    const double d = awgDiameter_m(awg);
    return d + std::max(0.015e-3, 0.1 * d);
}

std::vector<core::Message> validate(const CoilSpec& s)
{
    std::vector<core::Message> out;
    auto positive = [&](double v, const char* field) {
        if (!(v > 0) || !std::isfinite(v))
            out.push_back({EVMC_MSG("coil %1 must be positive (got %2 mm)"), {field, mm(v)}});
    };
    positive(s.core_radius_m, "core_radius");
    positive(s.core_length_m, "core_length");
    if (s.winding_length_m < 0 || !std::isfinite(s.winding_length_m))
        out.push_back({EVMC_MSG("coil %1 must be positive (got %2 mm)"), {"winding_length", mm(s.winding_length_m)}});
    if (s.turns <= 0) out.push_back({EVMC_MSG("coil turns must be a positive whole number (got %1)"), {num(s.turns)}});
    if (s.layers <= 0)
        out.push_back({EVMC_MSG("coil layers must be a positive whole number (got %1)"), {num(s.layers)}});
    else if (s.turns > 0 && s.layers > s.turns)
        out.push_back({EVMC_MSG("coil has more layers (%1) than turns (%2)"), {num(s.layers), num(s.turns)}});
    if (s.wire_diameter_m == 0 && s.wire_outer_diameter_m == 0 && (s.wire_awg < 0 || s.wire_awg > 56))
        out.push_back({EVMC_MSG("wire gauge %1 AWG is outside 0..56"), {num(s.wire_awg)}});
    if (s.wire_diameter_m < 0 || !std::isfinite(s.wire_diameter_m))
        out.push_back({EVMC_MSG("coil %1 must be positive (got %2 mm)"), {"wire_diameter", mm(s.wire_diameter_m)}});
    if (s.wire_outer_diameter_m < 0 || !std::isfinite(s.wire_outer_diameter_m))
        out.push_back(
            {EVMC_MSG("coil %1 must be positive (got %2 mm)"), {"wire_outer_diameter", mm(s.wire_outer_diameter_m)}});
    if (s.wire_diameter_m > 0 && s.wire_outer_diameter_m > 0 && s.wire_outer_diameter_m < s.wire_diameter_m)
        out.push_back({EVMC_MSG("wire outer diameter %1 mm is smaller than its copper diameter %2 mm"),
                       {mm(s.wire_outer_diameter_m), mm(s.wire_diameter_m)}});
    if (s.pitch_m < 0 || !std::isfinite(s.pitch_m))
        out.push_back({EVMC_MSG("coil %1 must be positive (got %2 mm)"), {"pitch", mm(s.pitch_m)}});
    if (!std::isfinite(s.current_A)) out.push_back({EVMC_MSG("coil current is not a number"), {}});
    if (!(s.core_mu_initial >= 1))
        out.push_back({EVMC_MSG("core initial permeability must be at least 1 (got %1)"), {num(s.core_mu_initial)}});
    if (!(s.core_saturation_T > 0))
        out.push_back(
            {EVMC_MSG("core saturation flux density must be positive (got %1 T)"), {num(s.core_saturation_T)}});
    if (!(s.mu_effective > 0))
        out.push_back({EVMC_MSG("effective permeability must be positive (got %1)"), {num(s.mu_effective)}});
    if (s.measured_resistance_ohm < 0 || s.measured_inductance_H < 0)
        out.push_back({EVMC_MSG("measured resistance and inductance cannot be negative"), {}});
    if (out.empty()) {
        const double wl = s.winding_length_m > 0 ? s.winding_length_m : s.core_length_m;
        const int tpl = (s.turns + s.layers - 1) / s.layers;
        if (s.pitch_m > 0 && s.pitch_m * tpl > wl * (1 + 1e-9))
            out.push_back(
                {EVMC_MSG("%1 turns per layer at a pitch of %2 mm need %3 mm, more than the winding length %4 mm"),
                 {num(tpl), mm(s.pitch_m), mm(s.pitch_m * tpl), mm(wl)}});
    }
    return out;
}

std::vector<core::Message> warnings(const CoilSpec& s)
{
    std::vector<core::Message> out;
    const CoilDerived d = derive(s);
    if (d.pitch_m < d.wire_outer_diameter_m * (1 - 1e-9))
        out.push_back(
            {EVMC_MSG(
                 "the pitch %1 mm is finer than the wire (%2 mm): %3 layer(s) model a winding that needs about %4"),
             {mm(d.pitch_m), mm(d.wire_outer_diameter_m), num(d.layers),
              num(std::ceil(d.turns * d.wire_outer_diameter_m / d.winding_length_m))}});
    return out;
}

int CoilDerived::turnsInLayer(int layer) const
{
    const int before = layer * turns_per_layer;
    return std::clamp(turns - before, 0, turns_per_layer);
}

double CoilDerived::layerRadius_m(int layer) const { return inner_radius_m + layer * wire_outer_diameter_m; }

CoilDerived derive(const CoilSpec& s)
{
    CoilDerived d;
    d.turns = s.turns;
    d.layers = s.layers;
    d.wire_diameter_m = s.wire_diameter_m > 0 ? s.wire_diameter_m : awgDiameter_m(s.wire_awg);
    d.wire_outer_diameter_m = s.wire_outer_diameter_m > 0 ? s.wire_outer_diameter_m
                              : s.wire_diameter_m > 0     ? s.wire_diameter_m * 1.1
                                                          : awgOuterDiameter_m(s.wire_awg);
    d.winding_length_m = s.winding_length_m > 0 ? s.winding_length_m : s.core_length_m;
    d.turns_per_layer = (s.turns + s.layers - 1) / s.layers;
    d.pitch_m = s.pitch_m > 0 ? s.pitch_m : d.winding_length_m / d.turns_per_layer;
    d.inner_radius_m = s.core_radius_m + 0.5 * d.wire_outer_diameter_m;
    d.outer_radius_m = s.core_radius_m + s.layers * d.wire_outer_diameter_m;

    double radius_sum = 0;
    for (int k = 0; k < s.layers; ++k) {
        const int n = d.turnsInLayer(k);
        const double r = d.layerRadius_m(k);
        radius_sum += n * r;
        // Each turn is one helix revolution: its length includes the axial advance.
        d.wire_length_m += n * std::hypot(2 * kPi * r, d.pitch_m);
    }
    d.mean_radius_m = radius_sum / s.turns;
    const double area = kPi * 0.25 * d.wire_diameter_m * d.wire_diameter_m;
    d.resistance_ohm = kCopperResistivity_ohm_m * d.wire_length_m / area;
    d.copper_mass_kg = kCopperDensity_kg_m3 * area * d.wire_length_m;

    // Wheeler (1928), multilayer air-core coil, SI form: L[uH] = 31.6 N^2 r^2 / (6 r + 9 l + 10 c),
    // r the mean radius, l the length, c the winding depth (all in metres).
    const double depth = s.layers * d.wire_outer_diameter_m;
    const double r = d.mean_radius_m;
    d.inductance_air_H = 31.6e-6 * double(s.turns) * s.turns * r * r / (6 * r + 9 * d.winding_length_m + 10 * depth);
    // The rod raises the flux through its own cross-section by its apparent (demagnetized)
    // permeability; the rest of each turn's area stays air. A rough estimate, good to a factor ~2.
    const double mu_app =
        apparentPermeability(s.core_mu_initial, demagnetizingFactor(s.core_length_m / (2 * s.core_radius_m)));
    const double core_fraction = (s.core_radius_m * s.core_radius_m) / (r * r);
    d.inductance_core_H = d.inductance_air_H * (1 + (mu_app - 1) * core_fraction);

    const double R = s.measured_resistance_ohm > 0 ? s.measured_resistance_ohm : d.resistance_ohm;
    const double L = s.measured_inductance_H > 0 ? s.measured_inductance_H : d.inductance_core_H;
    d.time_constant_s = L / R;
    return d;
}

CoilSpec closeWound(const CoilSpec& spec)
{
    CoilSpec s = spec;
    const CoilDerived d = derive(spec);
    const int per_layer = std::max(1, int(std::floor(d.winding_length_m / d.wire_outer_diameter_m * (1 + 1e-12))));
    s.layers = std::min(s.turns, (s.turns + per_layer - 1) / per_layer);
    s.pitch_m = d.wire_outer_diameter_m;
    // The winding now spans only the turns of its fullest layer.
    const int tpl = (s.turns + s.layers - 1) / s.layers;
    s.winding_length_m = tpl * s.pitch_m;
    return s;
}

} // namespace evmc::physics
