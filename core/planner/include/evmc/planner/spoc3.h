// The SpOC-3 "Programmable Cubes" problems (GECCO 2024): loading a problem directory, the score,
// and the decision vector (chromosome) its evaluator replays.
//
// SpOC-3's commands are the same maneuvers as core's: the six rotations of a cube, each resolved
// by occupancy into the one legal 90- or 180-degree move (at most one pivot side can be legal, see
// maneuver.h, so SpOC-3's fixed order of move patterns picks the same move core resolves). Only the
// naming differs: SpOC-3 counts rotations counter-clockwise in each plane's own 2D frame, which is a
// positive turn about +Z and +X but a negative one about +Y (its x-z plane has x right, z up).
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/maneuver.h"
#include "evmc/core/message.h"
#include "evmc/planner/planner.h"

#include <optional>
#include <string>
#include <vector>

namespace evmc::core {

struct Spoc3Problem {
    std::string name;               // the directory's name, e.g. "ISS"
    Lattice initial;                // cube ID = SpOC-3 index + 1, with types
    std::vector<TargetCell> target; // cells with the type each needs
    // From DIR/problem.json, the challenge's own numbers (0 and -1 when the file is absent).
    int command_cap = 0;        // max_cmds
    int cube_types = 0;         // num_cube_types
    double fitness_offset = -1; // the score of doing nothing, which normalises the fitness
    bool has_problem_file = false;
};

struct Spoc3Load {
    std::optional<Spoc3Problem> problem;
    std::vector<Diagnostic> errors;
};

// Reads DIR/initial.csv and DIR/target.csv (columns index,x,y,z,type) and, when present,
// DIR/problem.json (max_cmds, num_cubes, num_cube_types, fitness_offset), checking its counts
// against the CSVs. Without problem.json the cap must be given (--cap) and the offset is
// reconstructed from the rules (spoc3Offset).
Spoc3Load loadSpoc3(const std::string& dir);

// The score of doing nothing by the README's rules: 0.9 placed_at_start / cubes + 0.1.
double spoc3Offset(int placedAtStart, int cubes);

// SpOC-3's command 0..5 for a rotation, and back.
int spoc3Command(Axis axis, Direction direction);
ManeuverRequest spoc3Request(int cubeIndex, int command);

// The decision vector: cube index, command, ..., -1. With fullLength > 0 it is padded with -1 to
// that many entries (the evaluator's vector has 2 x cap + 1).
std::vector<int> spoc3Chromosome(const std::vector<ManeuverRequest>& steps, int fullLength = 0);

// SpOC-3's score: 0.9 * placed / cubes + 0.1 * (1 - commands / cap), normalised by the score of
// doing nothing (`offset`) so that doing nothing scores 0 and every cube placed with no commands 1
// (its official fitness is the negative).
double spoc3Score(int placed, int cubes, int commands, int cap, double offset);

} // namespace evmc::core
