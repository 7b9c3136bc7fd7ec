#include "evmc/physics/force_model.h"

#include "evmc/physics/core_model.h"

#include <cmath>
#include <sstream>

namespace evmc::physics {

const char* methodName(Method m) { return m == Method::Ampere ? "ampere" : "loops"; }
std::optional<Method> methodFromName(const std::string& s)
{
    if (s == "ampere") return Method::Ampere;
    if (s == "loops") return Method::Loops;
    return std::nullopt;
}

const char* coreName(CoreKind c) { return c == CoreKind::Air ? "air" : c == CoreKind::Mu ? "mu" : "physical"; }
std::optional<CoreKind> coreFromName(const std::string& s)
{
    if (s == "air") return CoreKind::Air;
    if (s == "mu") return CoreKind::Mu;
    if (s == "physical") return CoreKind::Physical;
    return std::nullopt;
}

ForceModel::ForceModel(const CoilSpec& coil, Arrangement arrangement, ForceModelOptions options)
    : coil_(coil), arrangement_(arrangement), options_(std::move(options))
{
    if (!options_.mu_given) options_.mu.coefficients = {coil_.mu_effective};
    if (options_.method == Method::Ampere && validate(coil_).empty()) {
        const PairGeometry pair = makePair(arrangement_, coil_, 1e-3, 1.0);
        const AmpereOptions& a = options_.ampere;
        ampereCoil_ =
            std::make_shared<const Discretization>(discretize(coil_, pair.pose1, a.elements_per_coil, a.shape));
        discretizeCoil2();
    }
}

void ForceModel::discretizeCoil2()
{
    // A turned helix start: coil 2 is no copy of coil 1, but its orientation does not change with
    // the gap, so it too is discretized once (at coil 1's centre) and moved.
    const PairGeometry pair = makePair(arrangement_, coil_, 1e-3, 1.0);
    const AmpereOptions& a = options_.ampere;
    CoilPose pose2 = turnedPose2(pair, a);
    if (pose2.axis == pair.pose1.axis && pose2.reference == pair.pose1.reference) {
        ampereCoil2_.reset();
        return;
    }
    pose2.center = pair.pose1.center;
    if (!ampereCoil2_ || ampereCoil2_.use_count() > 1) ampereCoil2_ = std::make_shared<Discretization>();
    discretizeInto(*ampereCoil2_, coil_, pose2, a.elements_per_coil, a.shape);
}

void ForceModel::setHelixPhase(double phase_rad)
{
    options_.ampere.helix_phase_rad = phase_rad;
    if (options_.method == Method::Ampere && validate(coil_).empty()) discretizeCoil2();
}

std::vector<core::Message> ForceModel::check(double gap_m) const
{
    auto errors =
        validate(makePair(arrangement_, options_.core == CoreKind::Physical ? realWinding(coil_) : coil_, gap_m, 1.0));
    if (errors.empty() && options_.method == Method::Ampere) {
        const Discretization d = discretize(coil_, {}, options_.ampere.elements_per_coil, options_.ampere.shape);
        if (d.error) errors.push_back(*d.error);
    }
    return errors;
}

Vec3 ForceModel::airForceAt1A(double gap_m) const
{
    if (options_.core == CoreKind::Physical) {
        LoopOptions lo = options_.loops;
        lo.include_axial_current = true;
        return loopMethodForce(makePair(arrangement_, realWinding(coil_), gap_m, 1.0), lo).force_on_2_N;
    }
    const PairGeometry pair = makePair(arrangement_, coil_, gap_m, 1.0);
    if (options_.method == Method::Ampere)
        return ampereForce(pair, options_.ampere, ampereCoil_.get(), ampereCoil2_.get()).force_on_2_N;
    LoopOptions lo = options_.loops;
    // Pure loops against the Ampere method's loop shape; the helix otherwise.
    if (options_.ampere.shape == FilamentShape::Loops) lo.include_axial_current = false;
    return loopMethodForce(pair, lo).force_on_2_N;
}

double ForceModel::coreScale(double current_A) const
{
    switch (options_.core) {
    case CoreKind::Air: return 1;
    case CoreKind::Mu: return options_.mu.at(current_A);
    case CoreKind::Physical: {
        const MagnetizedCorePair pair(coil_, arrangement_, kPhysicalScaleGap_m, options_.loops, options_.core_slices);
        const double i = std::max(std::fabs(current_A), 1e-9);
        return dot(pair.force_N(i), pair.f_ww_N) / (i * i * dot(pair.f_ww_N, pair.f_ww_N));
    }
    }
    return 1;
}

std::vector<Vec3> ForceModel::forcesAt(double gap_m, const std::vector<double>& currents_A) const
{
    std::vector<Vec3> out;
    if (options_.core == CoreKind::Physical) {
        const MagnetizedCorePair pair(coil_, arrangement_, gap_m, options_.loops, options_.core_slices);
        return pair.forces_N(currents_A);
    }
    const Vec3 air = airForceAt1A(gap_m);
    for (double i : currents_A) out.push_back(air * (coreScale(i) * i * i));
    return out;
}

ForcePoint ForceModel::at(double gap_m, double current_A) const
{
    ForcePoint p;
    p.gap_m = gap_m;
    p.current_A = current_A;
    const PairGeometry geometry =
        makePair(arrangement_, options_.core == CoreKind::Physical ? realWinding(coil_) : coil_, gap_m, 1.0);
    if (options_.core == CoreKind::Physical) {
        const MagnetizedCorePair pair(coil_, arrangement_, gap_m, options_.loops, options_.core_slices);
        p.force_N = pair.force_N(current_A);
        const double air = dot(pair.f_ww_N, geometry.separationDirection()) * current_A * current_A;
        p.core_scale = air != 0 ? dot(p.force_N, geometry.separationDirection()) / air : 0;
    } else {
        p.core_scale = coreScale(current_A);
        p.force_N = airForceAt1A(gap_m) * (p.core_scale * current_A * current_A);
    }
    p.separation_N = dot(p.force_N, geometry.separationDirection());
    return p;
}

std::vector<ForcePoint> ForceModel::sweep(const std::vector<double>& gaps_m, double current_A) const
{
    std::vector<ForcePoint> out;
    out.reserve(gaps_m.size());
    for (double g : gaps_m) out.push_back(at(g, current_A));
    return out;
}

std::string ForceModel::describe() const
{
    std::ostringstream s;
    s.precision(17);
    const CoilSpec& c = coil_;
    s << "coil(r=" << c.core_radius_m << ",l=" << c.core_length_m << ",wl=" << c.winding_length_m << ",n=" << c.turns
      << ",layers=" << c.layers << ",awg=" << c.wire_awg << ",d=" << c.wire_diameter_m
      << ",od=" << c.wire_outer_diameter_m << ",p=" << c.pitch_m << ",mui=" << c.core_mu_initial
      << ",bs=" << c.core_saturation_T << ")";
    s << " arrangement=" << arrangementName(arrangement_) << " method=" << methodName(options_.method);
    if (options_.method == Method::Ampere) {
        s << "(D=" << options_.ampere.elements_per_coil
          << (options_.ampere.shape == FilamentShape::Loops ? ",loops" : ",helix");
        if (options_.ampere.helix_phase_rad != 0) s << ",phase=" << options_.ampere.helix_phase_rad;
        s << ")";
    }
    s << " core=" << coreName(options_.core);
    // The physical core's model version: tables of the earlier model (magnetization on the
    // winding's filaments) must not be reused.
    if (options_.core == CoreKind::Physical)
        s << "(sheet-on-rod,real-winding,tanh-curve,v3,slices=" << options_.core_slices << ")";
    if (options_.core == CoreKind::Mu) {
        s << "(";
        for (std::size_t i = 0; i < options_.mu.coefficients.size(); ++i)
            s << (i ? "," : "") << options_.mu.coefficients[i];
        s << ")";
    }
    return s.str();
}

} // namespace evmc::physics
