// The force between two identical coils in a preset arrangement, by either method, scaled by a
// core model. The air-core force is proportional to I1 I2, so it is computed once per gap at 1 A
// and scaled: F(gap, I) = core_scale(I) * I^2 * F_air,1A(gap). The physical core (core_model.h) is
// not a scale: each electromagnet is its real winding plus a magnetized rod whose magnetization
// depends on the gap too; it always uses the loop method.
#pragma once

#include "evmc/physics/ampere.h"
#include "evmc/physics/core_model.h"
#include "evmc/physics/loop_method.h"
#include "evmc/physics/pair_geometry.h"
#include "evmc/physics/permeability.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace evmc::physics {

enum class Method { Ampere, Loops };
const char* methodName(Method m); // "ampere", "loops"
std::optional<Method> methodFromName(const std::string& s);

// Air: no core. Mu: the paper's mu(I) multiplier. Physical: demagnetized, saturating rod (core_model.h).
enum class CoreKind { Air, Mu, Physical };
const char* coreName(CoreKind c); // "air", "mu", "physical"
std::optional<CoreKind> coreFromName(const std::string& s);

struct ForceModelOptions {
    Method method = Method::Loops;
    AmpereOptions ampere;
    LoopOptions loops;
    CoreKind core = CoreKind::Mu;
    // The physical core's axial slices per rod (core_model.h kGradedCoreSlices; 1: uniformly magnetized).
    int core_slices = kGradedCoreSlices;
    MuModel mu; // for CoreKind::Mu; default: the coil's mu_effective (set by ForceModel)
    bool mu_given = false;
};

struct ForcePoint {
    double gap_m = 0, current_A = 0;
    Vec3 force_N;            // on coil 2, pair frame, like polarities
    double separation_N = 0; // along the line from coil 1 to coil 2: > 0 repels, < 0 attracts
    double core_scale = 1;
};

class ForceModel {
public:
    ForceModel(const CoilSpec& coil, Arrangement arrangement, ForceModelOptions options);

    // Problems with the coil or with a pair at this gap (empty when the gap can be computed).
    std::vector<core::Message> check(double gap_m) const;
    // Air-core force on coil 2 at 1 A in both coils (like polarities). Needs check(gap) empty.
    // (The physical core: the real multi-layer winding's, core_model.h realWinding.)
    Vec3 airForceAt1A(double gap_m) const;
    // Air and mu: the multiplier of the air-core force. Physical: the equivalent multiplier of
    // the real winding's air-core force at kPhysicalScaleGap_m (the force is not separable).
    double coreScale(double current_A) const;
    // Forces on coil 2 at one gap for several currents (the physical core's geometry is set up once).
    std::vector<Vec3> forcesAt(double gap_m, const std::vector<double>& currents_A) const;
    static constexpr double kPhysicalScaleGap_m = 0.5e-3;
    ForcePoint at(double gap_m, double current_A) const;
    std::vector<ForcePoint> sweep(const std::vector<double>& gaps_m, double current_A) const;

    // Turns coil 2's helix start (AmpereOptions::helix_phase_rad) in place: coil 1's discretization
    // stays, coil 2's is rediscretized into its own arrays when no copy of the model shares them.
    void setHelixPhase(double phase_rad);

    const CoilSpec& coil() const { return coil_; }
    Arrangement arrangement() const { return arrangement_; }
    const ForceModelOptions& options() const { return options_; }
    // Everything the forces depend on, as text: the cache key of force tables.
    std::string describe() const;

private:
    CoilSpec coil_;
    Arrangement arrangement_;
    ForceModelOptions options_;
    // The Ampere method's coil 1, discretized once: coil 2 of the presets is the same elements moved.
    std::shared_ptr<const Discretization> ampereCoil_;
    // Coil 2 at a turned helix start (AmpereOptions::helix_phase_rad), centred at coil 1's centre.
    std::shared_ptr<Discretization> ampereCoil2_;
    void discretizeCoil2();
};

} // namespace evmc::physics
