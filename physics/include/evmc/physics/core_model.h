// How the ferrite core adds to the force. Two models:
//  - the paper's: one effective permeability mu(I) multiplies the air-core Ampere force
//    (permeability.h holds mu(I) and its least-squares fit);
//  - a physical one (beyond the paper, nothing fitted to forces): each electromagnet is its real
//    multi-layer winding plus its rod, and the rod is a uniformly magnetized cylinder, that is a
//    surface current sheet of density M on the rod's own surface and over its own length. M follows
//    from the ferrite's saturating M(H) curve at the rod's internal field: the windings' and the
//    other electromagnet's field averaged over the rod, less the rod's own demagnetizing field. The
//    force between two electromagnets is then the loop-method force between all their currents:
//    winding-winding, winding-sheet and sheet-sheet.
//    By default the rod is cut into axial slices, each uniformly magnetized with its own M (a
//    graded magnetization: a real rod's middle saturates before its ends); the slices' own fields
//    on each other follow from the cylinder's demagnetizing factor by inclusion-exclusion of
//    lengths. One slice is the uniformly magnetized rod.
#pragma once

#include "evmc/physics/coaxial_annuli.h"
#include "evmc/physics/coil.h"
#include "evmc/physics/loop_method.h"
#include "evmc/physics/pair_geometry.h"

#include <vector>

namespace evmc::physics {

// Magnetometric demagnetizing factor of a prolate spheroid of length/diameter ratio m (> 1):
// N = (m ln(m + sqrt(m^2 - 1)) / sqrt(m^2 - 1) - 1) / (m^2 - 1); m <= 1 returns 1/3. Kept for the
// inductance estimate (coil.h); the force model uses the cylinder's own factor below.
double demagnetizingFactor(double length_over_diameter);

// mu_app = mu_i / (1 + N (mu_i - 1)): what a rod of initial permeability mu_i shows in a uniform field.
double apparentPermeability(double mu_initial, double demagnetizing_factor);

// Magnetometric (volume-averaged) demagnetizing factor of a uniformly magnetized cylinder,
// N = 1 - <B_z> / (mu0 M) over its volume, from the field of its surface current sheet
// (solenoid_field.h), by Gauss quadrature.
double cylinderDemagnetizingFactor(double radius_m, double length_m);

// The same in closed form: 1 - Nagaoka's coefficient by Lorenz's formula (Rosa & Grover, Bull.
// Bureau of Standards 8, 1912), k_N = 4 / (3 pi k') [(k'^2 / k^2)(K - E) + E - k], k = d / sqrt(d^2 + l^2):
// the mean axial field of a finite solenoid over its cross-section and length is k_N times the
// infinite one's. 1 for l = 0.
double cylinderDemagnetizingFactorClosedForm(double radius_m, double length_m);

// Mutual magnetometric demagnetizing factors of coaxial cylinders of one radius: the axial H averaged
// over segment A = [a0, a1] from segment B = [b0, b1] magnetized uniformly with M along the axis is
// -N_AB M, N_AB = [F(|a1 - b0|) + F(|a0 - b1|) - F(|a1 - b1|) - F(|a0 - b0|)] / (2 (a1 - a0)) with
// F(x) = x N_m(x) (the cylinder's own factor at length x). Segments may touch or overlap; A = B gives N_m.
double coaxialDemagnetizingFactor(double radius_m, double a0_m, double a1_m, double b0_m, double b1_m);

// Cuts of a rod of `loops` sheet loops into `slices` axial slices of whole loops, finer towards the
// ends (cosine spacing: the magnetization changes fastest within a radius of the ends): loop indices
// 0 = c_0 < c_1 < ... < c_S = loops. One slice: {0, loops}.
std::vector<int> gradedSliceCuts(int loops, int slices);

// The ferrite's anhysteretic magnetization curve M(H) = Ms tanh(chi_i H / Ms), chi_i = mu_i - 1:
// linear with the initial permeability at small fields and saturating at Ms. Ms follows from one
// point of the datasheet's B-H curve, B(H_ref) = B_ref: Ms tanh(chi_i H_ref / Ms) = B_ref / mu0 - H_ref.
// Source of the defaults: the Fair-Rite material 77 datasheet (Fair-Rite Products Corp.): initial
// permeability 2000, flux density 4900 G (0.49 T) at 10 Oe (795.8 A/m), 25 C. Hysteresis (its
// coercive force is 0.3 Oe, 24 A/m) and temperature are ignored.
struct FerriteCurve {
    double mu_initial = 2000;
    double b_ref_T = 0.49;
    double h_ref_A_m = 795.775; // 10 oersted

    double saturation_A_m() const;
    double magnetization_A_m(double h_A_m) const;
};
FerriteCurve ferriteOf(const CoilSpec& spec); // the spec's core_mu_initial and core_saturation_T

// The winding as it is wound: layers of insulated wire side by side over the whole rod, as many
// layers as the turns need (the paper's coil: 34 AWG, 0.176 mm insulated, 315 turns fit on 55.5 mm,
// so 3 layers of 267 turns at a pitch of 0.208 mm). Explicit pitch or layers above 1 are kept.
CoilSpec realWinding(const CoilSpec& spec);

// Axial field H of a winding (its layers as current sheets) averaged over its rod, per ampere.
double windingFieldOnRod_A_m_per_A(const CoilSpec& winding);

// The core's demagnetization and magnetization in one electromagnet on its own.
struct PhysicalCore {
    double demagnetizing_factor = 0; // cylinderDemagnetizingFactor of the rod
    double apparent_mu = 0;          // mu_i / (1 + N (mu_i - 1))
    double saturation_A_m = 0;       // Ms of the ferrite curve
    explicit PhysicalCore(const CoilSpec& spec);
};

// The slices the physical core uses unless told otherwise (1 is the uniformly magnetized rod): 133
// of the paper's rod's 267 sheet loops, odd so that the cuts are symmetric (docs/forces.md: its
// convergence against one slice per loop, and its cost).
inline constexpr int kGradedCoreSlices = 133;

// Two identical electromagnets (realWinding of the spec, magnetized rods) at one gap of a preset
// arrangement (edge or coaxial), both at the same current, like polarities. Built once per gap (the
// geometry: field averages and loop-method force coefficients), then any current is cheap. Each rod
// is `slices` axial slices (gradedSliceCuts), each uniformly magnetized.
class MagnetizedCorePair {
public:
    // `annuli` > 1 cuts each slice into coaxial annuli (radii R sin(pi k / 2 annuli), finer at the
    // surface), each with its own M (coaxial_annuli.h; docs/forces.md): a radial refinement, not the
    // default (its cost: docs/forces.md).
    MagnetizedCorePair(const CoilSpec& spec, Arrangement arrangement, double gap_m, const LoopOptions& loops = {},
                       int slices = kGradedCoreSlices, int annuli = 1);

    // Rod 1's slices' magnetization, A/m (rod 2's follows by the pair's symmetry: the same slices
    // side by side, mirrored end to end): the root of M_i = M_ferrite(H_i) with
    // H_i = I h_i + sum_j C_ij M_j, by damped Newton to 1e-12 Ms, from `start` (a neighbouring
    // current's solution) when it is closer than the unsaturated rod's.
    std::vector<double> sliceMagnetizations_A_m(double current_A, const std::vector<double>* start = nullptr) const;
    // Their mean over the rod (volume-weighted), A/m.
    double magnetization_A_m(double current_A) const;
    // Force on electromagnet 2 (pair frame): I^2 F_ww + I sum_i M_i F_ws,i + sum_ij M_i M_j F_ss,ij.
    Vec3 force_N(double current_A) const;
    // The same at several currents, each solve starting from the previous current's (cheaper in order).
    std::vector<Vec3> forces_N(const std::vector<double>& currents_A) const;
    double separation_N(double current_A) const; // along coil 1 -> coil 2, > 0 repels
    int slices() const { return int(slice_cuts_m.size()) - 1; }
    int annuli() const { return int(annulus_radii_m.size()) - 1; }
    int segments() const { return int(slice_h_per_A.size()); } // slices x annuli, the unknowns

    CoilSpec winding;  // the real winding
    PairGeometry pair; // its preset pair at the gap
    FerriteCurve ferrite;
    // The whole rod as one uniformly magnetized cylinder (one slice: exactly the model's numbers).
    double demagnetizing_factor = 0;
    // Axial field averaged over rod 1, per unit drive: own winding (A/m per A), the other
    // electromagnet's winding (A/m per A) and its rod's sheet at uniform M (per A/m of M).
    double h_own_per_A = 0, h_other_winding_per_A = 0, h_other_rod_per_M = 0;
    // Force on coil 2 per unit: windings at 1 A (with the helix's axial current); winding of one at
    // 1 A against the sheet of the other at M = 1 A/m, both ways summed; both sheets at 1 A/m.
    // (Uniform M: the sums of the per-slice coefficients below.)
    Vec3 f_ww_N, f_ws_N, f_ss_N;

    // Per segment (slice-major: segment = slice * annuli + annulus, annuli from the axis out; with
    // one annulus, per slice): cut positions along rod 1's axis from its centre (S + 1), the annuli's
    // radii (0 first, the rod's last), the volume fractions,
    // the field of both windings per A (h_own + h_other), the field per unit M of slice j on slice i
    // of both rods (own rod: -N_ij; the other rod's slice by the symmetry) row-major, and the force
    // coefficients (F_ws,i per A and A/m; F_ss,ij per (A/m)^2, row-major).
    std::vector<double> slice_cuts_m, annulus_radii_m, slice_weight, slice_h_per_A, slice_coupling;
    std::vector<Vec3> slice_f_ws_N, slice_f_ss_N;

private:
    Vec3 forceWith(double current_A, const std::vector<double>& slice_m) const;
    double saturation_A_m_ = 0;
};

} // namespace evmc::physics
