// The paper's effective permeability mu(I) and its least-squares fit to measured forces.
// Model (the paper's): F(gap, I) = mu(I) * F_air(gap, I), F_air the air-core force of the two
// coils (each driven at I), which is I^2 times the force at 1 A. mu(I) is a polynomial in I,
// mu(I) = c0 + c1 I + ... + cd I^d; its coefficients enter F linearly, so the fit is an ordinary
// linear least-squares problem (Eigen's column-pivoting QR).
#pragma once

#include "evmc/core/message.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace evmc::physics {

struct MuModel {
    std::vector<double> coefficients{874}; // c0, c1, ... ; the default is the paper's mu(1.2 A)
    double at(double current_A) const;     // of |current|
};

// One measured row: CSV columns current_A, gap_mm, force_N, trial (any order, named in a header),
// and optionally sigma_N, the force's standard uncertainty (N, positive: the fit then weights the
// row by 1 / sigma_N^2).
struct Measurement {
    double current_A = 0;
    double gap_m = 0;
    double force_N = 0; // magnitude along the line between the coils
    int trial = 0;
    int line = 0; // in the file, for messages
    // Stated standard uncertainty of force_N (N); 0: not stated. When every row states one, the
    // fit weights each row by 1 / sigma (weighted least squares); otherwise all rows weigh alike.
    double sigma_N = 0;
};

struct MeasurementFile {
    std::vector<Measurement> rows;
    std::vector<core::Diagnostic> errors; // every bad line, with line, column and field
    bool ok() const { return errors.empty() && !rows.empty(); }
};

// '#' starts a comment line; blank lines are skipped.
MeasurementFile parseMeasurementsCsv(const std::string& text, const std::string& file_name);
MeasurementFile loadMeasurementsCsv(const std::string& path);

struct CurrentEstimate {
    double current_A = 0;
    double mu = 0; // one-parameter least squares over the rows at this current
    int rows = 0;
};

struct Calibration {
    MuModel mu;
    std::vector<CurrentEstimate> per_current;    // sorted by current; currents of 0 A are skipped
    std::vector<double> predicted_N, residual_N; // per input row (measured - predicted)
    double rms_residual_N = 0;
    double r_squared = 0;
    bool weighted = false; // every row stated sigma_N: weighted least squares
    std::optional<core::Message> error;
};

// Least-squares fit of mu(I) of the given degree: each squared residual weighted by 1 / sigma_N^2 when
// every row states its uncertainty, all alike otherwise. `air_force_at_1A` gives the air-core force
// magnitude (N) of the pair at a gap with 1 A in each coil.
Calibration calibrate(const std::vector<Measurement>& rows, const std::function<double(double gap_m)>& air_force_at_1A,
                      int degree = 2);

} // namespace evmc::physics
