// Coil files: a JSON object of the CoilSpec fields in the units a datasheet uses, every field
// optional (the paper's coil fills the rest). Example (resources/coils/ has none yet):
//   {"turns": 800, "layers": 1, "wire_awg": 34, "core_radius_mm": 1.625, "core_length_mm": 55.5}
// Keys: core_radius_mm, core_length_mm, winding_length_mm, turns, layers, wire_awg,
// wire_diameter_mm, wire_outer_diameter_mm, pitch_mm, current_A, core_mu_initial,
// core_saturation_T, mu_effective, measured_resistance_ohm, measured_inductance_mH, and
// close_wound (true: pitch from the wire gauge, layers as needed; see closeWound()).
#pragma once

#include "evmc/physics/coil.h"

#include <optional>
#include <string>
#include <vector>

namespace evmc::physics {

struct CoilFile {
    std::optional<CoilSpec> coil;         // set when the file is valid
    std::vector<core::Diagnostic> errors; // with line, column and field
};

CoilFile parseCoilJson(const std::string& text, const std::string& file_name);
CoilFile loadCoilFile(const std::string& path);
std::string coilToJson(const CoilSpec& coil);

} // namespace evmc::physics
