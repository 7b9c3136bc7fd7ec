// Scripts: an initial configuration and a sequence of maneuver requests, in a versioned JSON format
// (docs/script-format.md), plus the CSV shape layouts of other tools.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/magnet_assignment.h"
#include "evmc/core/maneuver.h"
#include "evmc/core/message.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace evmc::core {

constexpr int kScriptFormatVersion = 1;

// A step's own phase durations and PWM duty, replacing the script's `timing` for this maneuver
// (whichever kind it resolves to); unset fields keep the script's.
struct StepOptions {
    std::optional<double> launch_s, travel_s, catch_s;
    std::optional<int> duty;
    bool empty() const { return !launch_s && !travel_s && !catch_s && !duty; }
    bool operator==(const StepOptions&) const = default;
};

struct ScriptStep {
    ManeuverRequest request;
    double pause_s = 0;  // wait before this maneuver starts
    std::string comment; // the file's free text, kept so that writing the script back loses nothing
    StepOptions options;
    // Where the step stood in its file, for messages (Script::stepLocation): a Location with the
    // file's name in each step cost about 150 bytes a step.
    struct Place {
        int line = 0, column = 0; // 0 when not read from a file
    } where;
    bool operator==(const ScriptStep& o) const
    {
        return request == o.request && pause_s == o.pause_s && options == o.options && comment == o.comment;
    }
};

// The script's timing with a step's options applied.
ManeuverTiming effectiveTiming(const ManeuverTiming& base, const StepOptions& o);

struct Script {
    std::string name;
    std::string description;
    std::vector<Cube> cubes; // the initial configuration
    ManeuverTiming timing;
    std::vector<ScriptStep> steps;
    std::string file; // the file it was read from, for messages; not part of the script's value

    Lattice initialLattice() const; // cubes are valid once parsed
    // Step `k`'s place: the file, its line and column, the field "maneuvers[k]".
    Location stepLocation(std::size_t k) const;
    bool operator==(const Script& o) const
    {
        return name == o.name && description == o.description && cubes == o.cubes && timing == o.timing &&
               steps == o.steps;
    }
};

struct LoadResult {
    std::optional<Script> script; // set when there are no errors
    std::vector<Diagnostic> errors;
    bool ok() const { return script.has_value() && errors.empty(); }
};

// JSON script or shape ("format": "evmc-script" or "evmc-shape").
LoadResult parseScriptJson(std::string_view text, const std::string& fileName);
std::string writeScriptJson(const Script& script, bool asShape = false);

// CSV shapes. Sung & Feshbach's planner: x,y,z[,r,g,b,alpha] (no header, or a header line of
// names); cubes get IDs 1..N in file order. SpOC-3: header index,x,y,z,type; ID = index + 1.
LoadResult parseShapeCsv(std::string_view text, const std::string& fileName);

// The largest script, shape or project file evmc reads: loading takes memory of a few times the
// file's size (about 230 bytes a cube, docs/script-format.md, "Limits"); larger files are refused
// before reading.
constexpr std::size_t kMaxInputFileBytes = 16u << 20;

// Reads a file and picks the parser by content (JSON object or CSV; a byte-order mark is skipped).
// Errors name the file; files over kMaxInputFileBytes are refused unread.
LoadResult loadFile(const std::string& path);
// The error for a file of `bytes` over kMaxInputFileBytes, else nullopt.
std::optional<Diagnostic> checkInputFileSize(const std::string& path, std::uintmax_t bytes);

// Where each cube of a configuration stood in its file, a few bytes per cube: a full Location (with
// the file name and field) is made only for an error.
class CubePlaces {
public:
    // `json`: the field of cube k is "cubes[index]"; otherwise (CSV) there is none.
    CubePlaces(std::string file, bool json) : file_(std::move(file)), json_(json) {}
    void add(int line, int column, std::size_t index)
    {
        places_.push_back({line, column, static_cast<std::uint32_t>(index)});
    }
    void shrinkToFit() { places_.shrink_to_fit(); }
    Location operator[](std::size_t k) const; // the file alone past the end
    const std::string& file() const { return file_; }

private:
    struct Place {
        int line, column;
        std::uint32_t index;
    };
    std::string file_;
    bool json_;
    std::vector<Place> places_;
};

// Checks a configuration (IDs, cells, connectivity) and appends errors. Used by the parsers; the
// locations of cubes come from `where` (one per cube).
void validateConfiguration(const std::vector<Cube>& cubes, const CubePlaces& where, std::vector<Diagnostic>& errors);

std::optional<Axis> parseAxis(std::string_view s);
std::optional<Direction> parseDirection(std::string_view s);

} // namespace evmc::core
