// An electromagnet coil: a ferrite rod with a winding, described by what one would order or measure
// (core size, turns, layers, wire gauge), with the quantities derived from them. SI inside.
#pragma once

#include "evmc/core/message.h"

#include <optional>
#include <string>
#include <vector>

namespace evmc::physics {

// The paper's electromagnet (facts.md section 3) is the default of every field.
struct CoilSpec {
    double core_radius_m = 1.625e-3; // Fair-Rite 77 rod, 3.25 mm diameter
    double core_length_m = 55.5e-3;
    double winding_length_m = 0; // 0: the winding covers the whole core
    int turns = 800;
    int layers = 1; // the paper's force model is one helix over the core
    int wire_awg = 34;
    double wire_diameter_m = 0;       // bare copper; 0: from the gauge
    double wire_outer_diameter_m = 0; // with enamel; 0: estimated from the gauge (heavy build)
    double pitch_m = 0;               // axial advance per turn; 0: winding length / turns per layer
    double current_A = 1.2;           // drive current (the paper's driver limit)

    // Core material, for the physical core model (core_model.h).
    double core_mu_initial = 2000;   // Fair-Rite 77 initial permeability
    double core_saturation_T = 0.49; // Fair-Rite 77 at 25 C

    // The paper's effective permeability mu(I) multiplying the air-core force; 874 is its fit at 1.2 A.
    double mu_effective = 874;

    // Measured values, when known (the paper's coil: 10.65 ohm, 21.44 mH); 0 when unknown.
    double measured_resistance_ohm = 10.65;
    double measured_inductance_H = 21.44e-3;

    bool operator==(const CoilSpec&) const = default;
};

// Everything that follows from a valid CoilSpec.
struct CoilDerived {
    double wire_diameter_m = 0;       // bare
    double wire_outer_diameter_m = 0; // insulated
    double winding_length_m = 0;
    double pitch_m = 0;
    int turns_per_layer = 0;   // the last layer may hold fewer
    double inner_radius_m = 0; // filament radius of the first layer (wire centre)
    double outer_radius_m = 0; // outside of the winding
    double mean_radius_m = 0;  // turn-weighted mean filament radius
    double wire_length_m = 0;
    double resistance_ohm = 0; // copper at 20 C
    double copper_mass_kg = 0;
    double inductance_air_H = 0;  // Wheeler's multilayer formula
    double inductance_core_H = 0; // with the rod's apparent permeability over its cross-section
    double time_constant_s = 0;   // L/R, from the measured values when given, else the estimates

    int turnsInLayer(int layer) const; // 0-based layer
    double layerRadius_m(int layer) const;
    int layers = 0;
    int turns = 0;
};

// Problems that make a spec unusable (empty when valid). Messages name the field and the value.
std::vector<core::Message> validate(const CoilSpec& spec);
// Advisory notes on a valid spec (a helix pitch tighter than the wire, ...).
std::vector<core::Message> warnings(const CoilSpec& spec);

// Derived quantities; call only on a valid spec (validate() empty).
CoilDerived derive(const CoilSpec& spec);

// The spec close-wound: pitch from the wire gauge (the insulated diameter) and as many layers as
// the winding length needs (the paper's coil: 3 layers of up to 267 turns). Valid specs only.
CoilSpec closeWound(const CoilSpec& spec);

// American Wire Gauge bare copper diameter, metres (ASTM B258: 0.127 mm * 92^((36 - n) / 39)).
double awgDiameter_m(int awg);
// Heavy-build (grade 2) enamelled outer diameter, an approximation of NEMA MW 1000 tables.
double awgOuterDiameter_m(int awg);

inline constexpr double kCopperResistivity_ohm_m = 1.724e-8; // annealed copper, 20 C
inline constexpr double kCopperDensity_kg_m3 = 8960;

} // namespace evmc::physics
