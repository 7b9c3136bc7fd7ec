#include "evmc/physics/force_table.h"

#include "evmc/core/atomic_file.h"
#include "evmc/core/json.h"
#include "evmc/physics/input_ranges.h"
#include "evmc/physics/core_model.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <system_error>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace evmc::physics {

namespace {

// Monotone cubic Hermite interpolation of (x[i], y[i]) at t inside [x.front(), x.back()].
double pchip(const double* x, const double* y, std::size_t n, double t)
{
    std::size_t i = std::size_t(std::upper_bound(x, x + n, t) - x);
    i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
    if (n == 2) return y[0] + (y[1] - y[0]) * (t - x[0]) / (x[1] - x[0]);
    auto secant = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
    auto slope = [&](std::size_t k) {
        if (k == 0) return secant(0);
        if (k == n - 1) return secant(n - 2);
        const double a = secant(k - 1), b = secant(k);
        if (a * b <= 0) return 0.0;
        const double wa = 2 * (x[k + 1] - x[k]) + (x[k] - x[k - 1]), wb = (x[k + 1] - x[k]) + 2 * (x[k] - x[k - 1]);
        return (wa + wb) / (wa / a + wb / b);
    };
    const double h = x[i + 1] - x[i], s = (t - x[i]) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
                 h11 = s * s * (s - 1);
    return h00 * y[i] + h10 * h * slope(i) + h01 * y[i + 1] + h11 * h * slope(i + 1);
}

std::string shortNumber(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

} // namespace

const double& ForceTable::cell(int axis, std::size_t g, std::size_t c) const
{
    return f_[axis][g * currents_.size() + c];
}

ForceTable ForceTable::build(const ForceModel& model, std::vector<double> gaps, std::vector<double> currents)
{
    ForceTable t;
    std::sort(gaps.begin(), gaps.end());
    std::sort(currents.begin(), currents.end());
    t.gaps_ = gaps;
    t.currents_ = currents;
    t.key_ = model.describe();
    t.arrangement_ = model.arrangement();
    const PairGeometry probe =
        makePair(model.arrangement(),
                 model.options().core == CoreKind::Physical ? realWinding(model.coil()) : model.coil(), 1.0, 1.0);
    t.direction_ = probe.separationDirection();
    t.axis_offset_m_ = norm(probe.pose2.center - probe.pose1.center) - 1.0;
    for (auto& f : t.f_) f.assign(gaps.size() * currents.size(), 0.0);
    // With the gaps on several threads, each gap's loop forces run on one (not on every hardware
    // thread again inside each worker).
    const std::size_t workers =
        model.options().core == CoreKind::Physical
            ? std::min<std::size_t>(gaps.size(), std::max(1u, std::thread::hardware_concurrency()))
            : 1;
    std::optional<ForceModel> serial;
    if (workers > 1) {
        ForceModelOptions o = model.options();
        o.loops.threads = 1;
        serial.emplace(model.coil(), model.arrangement(), o);
    }
    const ForceModel& m = serial ? *serial : model;
    auto fill = [&](std::size_t g) {
        const std::vector<Vec3> forces = m.forcesAt(gaps[g], currents);
        for (std::size_t c = 0; c < currents.size(); ++c) {
            const Vec3& f = forces[c];
            t.f_[0][g * currents.size() + c] = f.x;
            t.f_[1][g * currents.size() + c] = f.y;
            t.f_[2][g * currents.size() + c] = f.z;
        }
    };
    // The physical core's per-gap setup and Newton solves run on one thread (only its loop forces
    // use more), so its gaps go to the hardware threads; the other cores' gaps are loop or Ampere
    // sums that already use them. Each gap writes its own cells: the table is the same either way.
    // An exception in a worker (bad_alloc, ...) is kept and rethrown here, after every thread has
    // joined; a worker that cannot be started leaves its gaps to the others.
    std::atomic<std::size_t> next{0};
    std::mutex failure_mutex;
    std::exception_ptr failure;
    auto work = [&] {
        try {
            for (std::size_t g; (g = next.fetch_add(1)) < gaps.size();) fill(g);
        } catch (...) {
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
            next = gaps.size();
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < workers; ++i) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break;
        }
    }
    work();
    for (auto& th : pool) th.join();
    if (failure) std::rethrow_exception(failure);
    t.prepare();
    return t;
}

bool ForceTable::save(const std::string& path, std::optional<core::Diagnostic>* error) const
{
    std::ostringstream out;
    out.precision(17);
    out << "# evmc force table 1\n# key: " << key_ << "\n# arrangement: " << arrangementName(arrangement_)
        << "\n# axis_offset_m: " << axis_offset_m_ << "\n# direction: " << direction_.x << ' ' << direction_.y << ' '
        << direction_.z << "\ngap_m,current_A,fx_N,fy_N,fz_N\n";
    for (std::size_t g = 0; g < gaps_.size(); ++g)
        for (std::size_t c = 0; c < currents_.size(); ++c)
            out << gaps_[g] << ',' << currents_[c] << ',' << cell(0, g, c) << ',' << cell(1, g, c) << ','
                << cell(2, g, c) << '\n';
    // The old table is replaced only once the new one is complete on disk; nothing is left behind.
    const auto failure = core::writeFileAtomically(path, out.str());
    if (error) *error = failure;
    return !failure;
}

std::optional<ForceTable> ForceTable::load(const std::string& path, core::Diagnostic* error)
{
    auto fail = [&](int line, core::Message m) -> std::optional<ForceTable> {
        if (error) *error = {{path, line, 0, ""}, std::move(m)};
        return std::nullopt;
    };
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(0, {EVMC_MSG("cannot open the file"), {}});
    ForceTable t;
    std::string line;
    int number = 0;
    bool magic = false, columns = false;
    struct Row {
        double g, c, f[3];
    };
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        ++number;
        if (number == 1) line = std::string(core::json::withoutByteOrderMark(line));
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        if (line[0] == '#') {
            if (line == "# evmc force table 1")
                magic = true;
            else if (line.rfind("# key: ", 0) == 0)
                t.key_ = line.substr(7);
            else if (line.rfind("# arrangement: ", 0) == 0) {
                auto a = arrangementFromName(line.substr(15));
                if (!a) return fail(number, {EVMC_MSG("unknown arrangement '%1'"), {line.substr(15)}});
                t.arrangement_ = *a;
            } else if (line.rfind("# axis_offset_m: ", 0) == 0)
                t.axis_offset_m_ = std::atof(line.c_str() + 17);
            else if (line.rfind("# direction: ", 0) == 0) {
                std::istringstream d(line.substr(13));
                d >> t.direction_.x >> t.direction_.y >> t.direction_.z;
            }
            continue;
        }
        if (!magic) return fail(number, {EVMC_MSG("not an evmc force table (no '# evmc force table 1' line)"), {}});
        if (!columns) {
            if (line != "gap_m,current_A,fx_N,fy_N,fz_N")
                return fail(number, {EVMC_MSG("expected the column line gap_m,current_A,fx_N,fy_N,fz_N"), {}});
            columns = true;
            continue;
        }
        Row r;
        char extra;
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf%c", &r.g, &r.c, &r.f[0], &r.f[1], &r.f[2], &extra) != 5 ||
            !std::isfinite(r.g + r.c + r.f[0] + r.f[1] + r.f[2]))
            return fail(number, {EVMC_MSG("expected five numbers"), {}});
        // The documented input ranges (input_ranges.h); forces beyond the measured-force bound
        // cannot come from evmc's own model of these coils.
        if (!(r.g > 0 && r.g <= kMaxGap_m) || !(std::fabs(r.c) <= kMaxCurrent_A) ||
            std::fabs(r.f[0]) > kMaxMeasuredForce_N || std::fabs(r.f[1]) > kMaxMeasuredForce_N ||
            std::fabs(r.f[2]) > kMaxMeasuredForce_N)
            return fail(number,
                        {EVMC_MSG("a gap, current or force is out of range (gap above 0 up to %1 m, |current| up to %2 "
                                  "A, |force| up to %3 N)"),
                         {shortNumber(kMaxGap_m), shortNumber(kMaxCurrent_A), shortNumber(kMaxMeasuredForce_N)}});
        rows.push_back(r);
    }
    if (!magic || !columns)
        return fail(number, {EVMC_MSG("not an evmc force table (no '# evmc force table 1' line)"), {}});
    const double length =
        std::sqrt(t.direction_.x * t.direction_.x + t.direction_.y * t.direction_.y + t.direction_.z * t.direction_.z);
    if (!(std::fabs(t.axis_offset_m_) < 1) || !(std::fabs(length - 1) < 1e-6))
        return fail(
            0, {EVMC_MSG("the axis_offset_m or direction line is out of range (an offset under 1 m, a unit direction)"),
                {}});
    for (const Row& r : rows) {
        if (t.gaps_.empty() || r.g > t.gaps_.back()) t.gaps_.push_back(r.g);
        if (t.gaps_.size() == 1 && (t.currents_.empty() || r.c > t.currents_.back())) t.currents_.push_back(r.c);
    }
    if (t.gaps_.size() < 2 || t.currents_.empty() || rows.size() != t.gaps_.size() * t.currents_.size())
        return fail(
            number,
            {EVMC_MSG("the rows do not form a grid of at least 2 gaps, gap-major with ascending currents"), {}});
    for (auto& f : t.f_) f.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].g != t.gaps_[i / t.currents_.size()] || rows[i].c != t.currents_[i % t.currents_.size()])
            return fail(
                0, {EVMC_MSG("the rows do not form a grid of at least 2 gaps, gap-major with ascending currents"), {}});
        for (int a = 0; a < 3; ++a) t.f_[a][i] = rows[i].f[a];
    }
    t.prepare();
    return t;
}

ForceTable ForceTable::loadOrBuild(const std::string& path, const ForceModel& model, const std::vector<double>& gaps,
                                   const std::vector<double>& currents, bool* rebuilt,
                                   std::optional<core::Diagnostic>* error)
{
    if (auto t = load(path)) {
        auto g = gaps, c = currents;
        std::sort(g.begin(), g.end());
        std::sort(c.begin(), c.end());
        if (t->key_ == model.describe() && t->gaps_ == g && t->currents_ == c) {
            if (rebuilt) *rebuilt = false;
            return *t;
        }
    }
    ForceTable t = build(model, gaps, currents);
    if (rebuilt) *rebuilt = true;
    t.save(path, error);
    return t;
}

void ForceTable::prepare()
{
    // Per axis and current, F / I^2 along the gaps, as log|.| when the column keeps one sign.
    const std::size_t ng = gaps_.size(), nc = currents_.size();
    for (int a = 0; a < 3; ++a) {
        column_[a].assign(nc * ng, 0.0);
        column_sign_[a].assign(nc, 0);
        for (std::size_t c = 0; c < nc; ++c) {
            const double i2 = currents_[c] * currents_[c];
            if (i2 <= 0) continue;
            const double s0 = cell(a, 0, c);
            bool one_sign = true;
            for (std::size_t g = 0; g < ng; ++g) one_sign = one_sign && cell(a, g, c) * s0 > 0;
            column_sign_[a][c] = one_sign ? (s0 > 0 ? 1 : -1) : 0;
            for (std::size_t g = 0; g < ng; ++g) {
                const double v = cell(a, g, c) / i2;
                column_[a][c * ng + g] = one_sign ? std::log(std::fabs(v)) : v;
            }
        }
    }
}

double ForceTable::columnAt(int axis, std::size_t c, double gap) const
{
    const double v = pchip(gaps_.data(), column_[axis].data() + c * gaps_.size(), gaps_.size(), gap);
    const int sign = column_sign_[axis][c];
    return sign == 0 ? v : sign * std::exp(v);
}

double ForceTable::component(int axis, double gap, double current) const
{
    if (gaps_.empty()) return 0;
    const double i = std::fabs(current);
    double scale = 1;
    if (gap < gaps_.front()) gap = gaps_.front();
    if (gap > gaps_.back()) {
        const double d_max = axis_offset_m_ + gaps_.back(), d = axis_offset_m_ + gap;
        scale = std::pow(d_max / d, 4);
        gap = gaps_.back();
    }
    // Currents of 0 A carry no F / I^2: use the positive ones only.
    std::size_t first = 0;
    while (first < currents_.size() && currents_[first] <= 0) ++first;
    if (first == currents_.size()) return 0;
    // F / I^2 by monotone cubic in current over the (up to) four surrounding positive currents.
    double per_a2;
    const std::size_t n = currents_.size();
    if (i <= currents_[first] || first + 1 == n) {
        per_a2 = columnAt(axis, i <= currents_[first] ? first : n - 1, gap);
    } else if (i >= currents_.back()) {
        per_a2 = columnAt(axis, n - 1, gap);
    } else {
        const std::size_t c =
            std::size_t(std::upper_bound(currents_.begin(), currents_.end(), i) - currents_.begin()) - 1;
        const std::size_t lo = std::max(first, c > 0 ? c - 1 : 0), hi = std::min(n - 1, c + 2);
        double ys[4];
        for (std::size_t k = lo; k <= hi; ++k) ys[k - lo] = columnAt(axis, k, gap);
        per_a2 = pchip(currents_.data() + lo, ys, hi - lo + 1, i);
    }
    return scale * per_a2 * i * i;
}

Vec3 ForceTable::forceVector_N(double gap_m, double current_A) const
{
    return {component(0, gap_m, current_A), component(1, gap_m, current_A), component(2, gap_m, current_A)};
}

double ForceTable::force_N(double gap_m, double current_A) const
{
    // Only the axes the separation direction has (one, for the presets).
    const double d[3] = {direction_.x, direction_.y, direction_.z};
    double f = 0;
    for (int a = 0; a < 3; ++a)
        if (d[a] != 0) f += d[a] * component(a, gap_m, current_A);
    return f;
}

} // namespace evmc::physics
