#include "evmc/physics/coil_file.h"

#include "evmc/core/json.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace evmc::physics {

namespace {

struct Field {
    const char* key;
    double scale; // file unit -> SI
    bool integer;
    double CoilSpec::*real;
    int CoilSpec::*whole;
};

const Field kFields[] = {
    {"core_radius_mm", 1e-3, false, &CoilSpec::core_radius_m, nullptr},
    {"core_length_mm", 1e-3, false, &CoilSpec::core_length_m, nullptr},
    {"winding_length_mm", 1e-3, false, &CoilSpec::winding_length_m, nullptr},
    {"turns", 1, true, nullptr, &CoilSpec::turns},
    {"layers", 1, true, nullptr, &CoilSpec::layers},
    {"wire_awg", 1, true, nullptr, &CoilSpec::wire_awg},
    {"wire_diameter_mm", 1e-3, false, &CoilSpec::wire_diameter_m, nullptr},
    {"wire_outer_diameter_mm", 1e-3, false, &CoilSpec::wire_outer_diameter_m, nullptr},
    {"pitch_mm", 1e-3, false, &CoilSpec::pitch_m, nullptr},
    {"current_A", 1, false, &CoilSpec::current_A, nullptr},
    {"core_mu_initial", 1, false, &CoilSpec::core_mu_initial, nullptr},
    {"core_saturation_T", 1, false, &CoilSpec::core_saturation_T, nullptr},
    {"mu_effective", 1, false, &CoilSpec::mu_effective, nullptr},
    {"measured_resistance_ohm", 1, false, &CoilSpec::measured_resistance_ohm, nullptr},
    {"measured_inductance_mH", 1e-3, false, &CoilSpec::measured_inductance_H, nullptr},
};

} // namespace

CoilFile parseCoilJson(const std::string& text, const std::string& file)
{
    CoilFile out;
    core::json::ParseError pe;
    const auto root = core::json::parse(text, pe);
    if (!root) {
        out.errors.push_back({{file, pe.line, pe.column, ""}, {EVMC_MSG("not valid JSON: %1"), {pe.what}}});
        return out;
    }
    if (root->type != core::json::Type::Object) {
        out.errors.push_back(
            {{file, root->line, root->column, ""}, {EVMC_MSG("a coil file holds one JSON object"), {}}});
        return out;
    }
    CoilSpec spec;
    bool close_wound = false;
    for (const auto& [key, value] : root->object) {
        const Field* f = nullptr;
        for (const Field& k : kFields)
            if (key == k.key) f = &k;
        const core::Location where{file, value.line, value.column, key};
        if (key == "close_wound") {
            if (value.type != core::json::Type::Bool)
                out.errors.push_back({where, {EVMC_MSG("expected true or false"), {}}});
            else
                close_wound = value.boolean;
            continue;
        }
        if (!f) {
            out.errors.push_back({where, {EVMC_MSG("unknown key (see docs/forces.md for the coil file keys)"), {}}});
            continue;
        }
        if (value.type != core::json::Type::Number || (f->integer && !value.isInteger())) {
            out.errors.push_back(
                {where, {f->integer ? EVMC_MSG("expected a whole number") : EVMC_MSG("expected a number"), {}}});
            continue;
        }
        if (f->integer)
            spec.*(f->whole) = int(value.number);
        else
            spec.*(f->real) = value.number * f->scale;
    }
    if (!out.errors.empty()) return out;
    for (const auto& m : validate(spec)) out.errors.push_back({{file, root->line, root->column, ""}, m});
    if (out.errors.empty()) out.coil = close_wound ? closeWound(spec) : spec;
    return out;
}

CoilFile loadCoilFile(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        CoilFile out;
        out.errors.push_back({{path, 0, 0, ""}, {EVMC_MSG("cannot open the file"), {}}});
        return out;
    }
    std::ostringstream s;
    s << f.rdbuf();
    return parseCoilJson(s.str(), path);
}

std::string coilToJson(const CoilSpec& c)
{
    core::json::Writer w;
    w.beginObject();
    for (const Field& f : kFields) {
        w.key(f.key);
        if (f.integer)
            w.value(c.*(f.whole));
        else
            w.value(c.*(f.real) / f.scale);
    }
    w.endObject();
    return w.str();
}

} // namespace evmc::physics
