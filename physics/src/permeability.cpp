#include "evmc/physics/permeability.h"
#include "evmc/physics/input_ranges.h"

#include "evmc/core/json.h"

#include <Eigen/Dense>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace evmc::physics {

double MuModel::at(double current_A) const
{
    const double i = std::fabs(current_A);
    double v = 0;
    for (auto c = coefficients.rbegin(); c != coefficients.rend(); ++c) v = v * i + *c; // Horner
    return v;
}

namespace {

std::string trim(std::string s)
{
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

std::string number6(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

bool toDouble(const std::string& s, double& v)
{
    if (s.empty()) return false;
    const char* end = s.data() + s.size();
    auto r = std::from_chars(s.data(), end, v);
    return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

} // namespace

MeasurementFile parseMeasurementsCsv(const std::string& text, const std::string& file)
{
    MeasurementFile out;
    std::istringstream in(std::string(core::json::withoutByteOrderMark(text)));
    std::string line;
    int number = 0;
    int col[4] = {-1, -1, -1, -1}; // current_A, gap_mm, force_N, trial
    static const char* names[4] = {"current_A", "gap_mm", "force_N", "trial"};
    int sigma_col = -1; // optional: the force's stated standard uncertainty (N)
    static const char* sigma_name = "sigma_N";
    bool header = false;
    std::size_t width = 0;
    auto error = [&](int ln, int column, const std::string& field, core::Message m) {
        out.errors.push_back({{file, ln, column, field}, std::move(m)});
    };
    while (std::getline(in, line)) {
        ++number;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const auto cells = splitCsv(t);
        if (!header) {
            header = true;
            width = cells.size();
            for (std::size_t i = 0; i < cells.size(); ++i) {
                for (int k = 0; k < 4; ++k)
                    if (cells[i] == names[k]) col[k] = int(i);
                if (cells[i] == sigma_name) sigma_col = int(i);
            }
            for (int k = 0; k < 4; ++k)
                if (col[k] < 0)
                    error(number, 0, names[k],
                          {EVMC_MSG("the header has no column '%1' (need current_A, gap_mm, force_N, trial)"),
                           {names[k]}});
            if (!out.errors.empty()) return out;
            continue;
        }
        if (cells.size() != width) {
            error(
                number, 0, "",
                {EVMC_MSG("%1 fields where the header has %2"), {std::to_string(cells.size()), std::to_string(width)}});
            continue;
        }
        Measurement m;
        m.line = number;
        double v[4];
        bool good = true;
        for (int k = 0; k < 4; ++k) {
            if (!toDouble(cells[std::size_t(col[k])], v[k])) {
                error(number, col[k] + 1, names[k], {EVMC_MSG("'%1' is not a number"), {cells[std::size_t(col[k])]}});
                good = false;
            }
        }
        if (!good) continue;
        auto cell = [&](int k) { return cells[std::size_t(col[k])]; };
        if (v[0] < 0) {
            error(number, col[0] + 1, names[0], {EVMC_MSG("a current cannot be negative here (got %1 A)"), {cell(0)}});
            good = false;
        } else if (v[0] > kMaxCurrent_A) {
            error(number, col[0] + 1, names[0],
                  {EVMC_MSG("the current %1 A is out of range (0 to %2 A)"), {cell(0), number6(kMaxCurrent_A)}});
            good = false;
        }
        if (!(v[1] > 0)) {
            error(number, col[1] + 1, names[1], {EVMC_MSG("the gap must be positive (got %1 mm)"), {cell(1)}});
            good = false;
        } else if (v[1] * 1e-3 > kMaxGap_m) {
            error(number, col[1] + 1, names[1],
                  {EVMC_MSG("the gap %1 mm is out of range (above 0, up to %2 mm)"),
                   {cell(1), number6(kMaxGap_m * 1e3)}});
            good = false;
        }
        if (std::fabs(v[2]) > kMaxMeasuredForce_N) {
            error(number, col[2] + 1, names[2],
                  {EVMC_MSG("the force %1 N is out of range (at most %2 N either way)"),
                   {cell(2), number6(kMaxMeasuredForce_N)}});
            good = false;
        }
        if (v[3] != std::floor(v[3]) || std::fabs(v[3]) > kMaxTrial) {
            error(number, col[3] + 1, names[3], {EVMC_MSG("the trial must be a whole number (got %1)"), {cell(3)}});
            good = false;
        }
        if (sigma_col >= 0) {
            const std::string& cell_sigma = cells[std::size_t(sigma_col)];
            double sigma = 0;
            if (!toDouble(cell_sigma, sigma) || !(sigma > 0) || sigma > kMaxMeasuredForce_N) {
                error(number, sigma_col + 1, sigma_name,
                      {EVMC_MSG("the uncertainty must be a positive number of newtons, at most %2 (got '%1')"),
                       {cell_sigma, number6(kMaxMeasuredForce_N)}});
                good = false;
            }
            m.sigma_N = sigma;
        }
        if (!good) continue;
        m.current_A = v[0];
        m.gap_m = v[1] * 1e-3;
        m.force_N = v[2];
        m.trial = int(v[3]);
        out.rows.push_back(m);
    }
    if (!header)
        error(0, 0, "", {EVMC_MSG("no header line (current_A, gap_mm, force_N, trial)"), {}});
    else if (out.rows.empty() && out.errors.empty())
        error(number, 0, "", {EVMC_MSG("no measurement rows"), {}});
    return out;
}

MeasurementFile loadMeasurementsCsv(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        MeasurementFile out;
        out.errors.push_back({{path, 0, 0, ""}, {EVMC_MSG("cannot open the file"), {}}});
        return out;
    }
    std::ostringstream s;
    s << f.rdbuf();
    return parseMeasurementsCsv(s.str(), path);
}

Calibration calibrate(const std::vector<Measurement>& rows, const std::function<double(double)>& air, int degree)
{
    Calibration c;
    if (degree < 0 || degree > 6) {
        c.error = core::Message{EVMC_MSG("the degree of mu(I) must be 0..6 (got %1)"), {std::to_string(degree)}};
        return c;
    }
    // Air force per gap, computed once per distinct gap.
    std::map<double, double> air_at;
    for (const auto& r : rows) air_at.try_emplace(r.gap_m, 0.0);
    for (auto& [gap, f] : air_at) f = std::fabs(air(gap));

    // Weights 1 / sigma when every row states its uncertainty; rows then count by their precision.
    const bool weighted =
        !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const Measurement& r) { return r.sigma_N > 0; });
    c.weighted = weighted;
    auto weight = [&](const Measurement& r) { return weighted ? 1 / r.sigma_N : 1.0; };
    std::map<double, std::pair<double, double>> per; // current -> (sum w^2 F g, sum w^2 g^2)
    std::map<double, int> count;
    for (const auto& r : rows) {
        if (r.current_A <= 0) continue;
        const double g = r.current_A * r.current_A * air_at[r.gap_m];
        const double w2 = weight(r) * weight(r);
        per[r.current_A].first += w2 * r.force_N * g;
        per[r.current_A].second += w2 * g * g;
        ++count[r.current_A];
    }
    for (const auto& [i, s] : per) c.per_current.push_back({i, s.second > 0 ? s.first / s.second : 0, count[i]});
    if (int(per.size()) < degree + 1) {
        c.error =
            core::Message{EVMC_MSG("a degree-%1 mu(I) needs at least %2 different non-zero currents; the data has %3"),
                          {std::to_string(degree), std::to_string(degree + 1), std::to_string(per.size())}};
        return c;
    }
    // F_row = sum_k c_k I^k * I^2 F_air(gap): design matrix columns I^(k+2) F_air.
    Eigen::MatrixXd a(rows.size(), degree + 1);
    Eigen::VectorXd b(rows.size());
    for (std::size_t n = 0; n < rows.size(); ++n) {
        const double w = weight(rows[n]);
        const double base = w * rows[n].current_A * rows[n].current_A * air_at[rows[n].gap_m];
        for (int k = 0; k <= degree; ++k) a(Eigen::Index(n), k) = base * std::pow(rows[n].current_A, k);
        b(Eigen::Index(n)) = w * rows[n].force_N;
    }
    // Columns differ by orders of magnitude: scale them for a well-conditioned QR.
    Eigen::VectorXd scale(degree + 1);
    for (int k = 0; k <= degree; ++k) {
        scale(k) = a.col(k).norm();
        if (scale(k) > 0) a.col(k) /= scale(k);
    }
    const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
    c.mu.coefficients.assign(std::size_t(degree + 1), 0.0);
    for (int k = 0; k <= degree; ++k) c.mu.coefficients[std::size_t(k)] = scale(k) > 0 ? x(k) / scale(k) : 0;

    double ss_res = 0, ss_tot = 0, mean = 0;
    for (const auto& r : rows) mean += r.force_N;
    mean /= double(rows.size());
    for (const auto& r : rows) {
        const double p = c.mu.at(r.current_A) * r.current_A * r.current_A * air_at[r.gap_m];
        c.predicted_N.push_back(p);
        c.residual_N.push_back(r.force_N - p);
        ss_res += (r.force_N - p) * (r.force_N - p);
        ss_tot += (r.force_N - mean) * (r.force_N - mean);
    }
    c.rms_residual_N = std::sqrt(ss_res / double(rows.size()));
    c.r_squared = ss_tot > 0 ? 1 - ss_res / ss_tot : 1;
    return c;
}

} // namespace evmc::physics
