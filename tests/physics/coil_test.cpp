#include "evmc/physics/coil.h"
#include "evmc/physics/coil_file.h"
#include "evmc/physics/pair_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc::physics;

namespace {
bool mentions(const std::vector<evmc::core::Message>& list, const std::string& word)
{
    for (const auto& m : list)
        if (m.format().find(word) != std::string::npos) return true;
    return false;
}
} // namespace

TEST(Coil, PaperCoilDerivedQuantities)
{
    const CoilSpec c;
    ASSERT_TRUE(validate(c).empty());
    const CoilDerived d = derive(c);
    EXPECT_NEAR(awgDiameter_m(34), 0.160e-3, 0.001e-3);
    EXPECT_NEAR(d.pitch_m, 55.5e-3 / 800, 1e-12);
    EXPECT_NEAR(d.wire_length_m, 800 * std::hypot(2 * kPi * d.inner_radius_m, d.pitch_m), 1e-9);
    const double area = kPi * 0.25 * d.wire_diameter_m * d.wire_diameter_m;
    EXPECT_NEAR(d.resistance_ohm, kCopperResistivity_ohm_m * d.wire_length_m / area, 1e-9);
    EXPECT_NEAR(d.copper_mass_kg, kCopperDensity_kg_m3 * area * d.wire_length_m, 1e-12);
    // One helix at the core is shorter wire than the paper's real winding (10.65 ohm).
    EXPECT_GT(d.resistance_ohm, 5);
    EXPECT_LT(d.resistance_ohm, 10.65);
    EXPECT_GT(d.inductance_core_H, d.inductance_air_H * 10);
    EXPECT_NEAR(d.time_constant_s, 21.44e-3 / 10.65, 1e-12); // measured values win
    // One helix of 800 turns cannot be close-wound over 55.5 mm: the spec says so.
    EXPECT_FALSE(warnings(c).empty());
}

TEST(Coil, MoreLayersMeanMoreWireAndALargerOutside)
{
    CoilSpec c;
    c.layers = 3;
    const CoilDerived d3 = derive(c), d1 = derive(CoilSpec{});
    EXPECT_EQ(d3.turns_per_layer, 267);
    EXPECT_EQ(d3.turnsInLayer(2), 800 - 2 * 267);
    EXPECT_GT(d3.wire_length_m, d1.wire_length_m);
    EXPECT_NEAR(d3.outer_radius_m - d1.outer_radius_m, 2 * d1.wire_outer_diameter_m, 1e-12);
}

TEST(Coil, CloseWoundTakesThePitchFromTheGauge)
{
    const CoilSpec c = closeWound(CoilSpec{});
    ASSERT_TRUE(validate(c).empty());
    const CoilDerived d = derive(c);
    EXPECT_DOUBLE_EQ(d.pitch_m, awgOuterDiameter_m(34));
    EXPECT_EQ(c.layers, 3); // 55.5 mm holds 315 turns of 0.176 mm wire per layer
    EXPECT_LE(d.winding_length_m, 55.5e-3);
    EXPECT_TRUE(warnings(c).empty());
    const CoilFile f = parseCoilJson(R"({"close_wound": true})", "c.json");
    ASSERT_TRUE(f.coil);
    EXPECT_EQ(f.coil->layers, 3);
    EXPECT_FALSE(parseCoilJson(R"({"close_wound": 1})", "c.json").coil);
}

TEST(Coil, BadParametersGiveClearErrors)
{
    CoilSpec c;
    c.turns = 0;
    EXPECT_TRUE(mentions(validate(c), "turns must be a positive whole number (got 0)"));
    c = {};
    c.core_radius_m = -1e-3;
    EXPECT_TRUE(mentions(validate(c), "core_radius must be positive (got -1 mm)"));
    c = {};
    c.layers = 0;
    EXPECT_TRUE(mentions(validate(c), "layers"));
    c = {};
    c.pitch_m = 0.1e-3; // 800 turns * 0.1 mm = 80 mm > 55.5 mm
    EXPECT_TRUE(mentions(validate(c), "more than the winding length"));
}

TEST(Coil, OverlappingCoilsAreRejected)
{
    const CoilSpec c;
    EXPECT_TRUE(validate(cubeEdgePair(c, 1e-3, 1.2)).empty());
    EXPECT_TRUE(mentions(validate(cubeEdgePair(c, -1e-3, 1.2)), "overlap"));
    EXPECT_TRUE(mentions(validate(coaxialPair(c, -2e-3, 1.2)), "overlap"));
    EXPECT_TRUE(mentions(validate(cubeEdgePair(c, 0, 1.2)), "gap"));
    PairGeometry crossed = cubeEdgePair(c, 1e-3, 1.2);
    crossed.arrangement = Arrangement::Custom;
    crossed.pose2 = {{1e-3, 0, 0}, {1, 0, 0}, {0, 1, 0}}; // crosses coil 1 at right angles
    EXPECT_TRUE(mentions(validate(crossed), "overlap"));
    crossed.pose2.center = {0, 10e-3, 0}; // right angles, clear of coil 1
    EXPECT_TRUE(validate(crossed).empty());
    PairGeometry bad = crossed;
    bad.pose2.reference = {1, 0, 0}; // parallel to its axis
    EXPECT_TRUE(mentions(validate(bad), "perpendicular"));
    PairGeometry badcoil = cubeEdgePair(c, 1e-3, 1.2);
    badcoil.coil2.turns = -5;
    EXPECT_TRUE(mentions(validate(badcoil), "coil 2: coil turns"));
}

TEST(CoilFile, ReadsKeysInDatasheetUnits)
{
    const CoilFile f =
        parseCoilJson(R"({"turns": 400, "core_radius_mm": 2, "layers": 2, "measured_inductance_mH": 5})", "c.json");
    ASSERT_TRUE(f.coil) << (f.errors.empty() ? "" : f.errors[0].format());
    EXPECT_EQ(f.coil->turns, 400);
    EXPECT_DOUBLE_EQ(f.coil->core_radius_m, 2e-3);
    EXPECT_DOUBLE_EQ(f.coil->measured_inductance_H, 5e-3);
    EXPECT_EQ(f.coil->wire_awg, 34); // the rest from the paper's coil
    const CoilFile back = parseCoilJson(coilToJson(*f.coil), "back.json");
    ASSERT_TRUE(back.coil);
    EXPECT_EQ(back.coil->layers, 2);
}

TEST(CoilFile, ErrorsNameLineAndField)
{
    const CoilFile f = parseCoilJson("{\n  \"turns\": 2.5,\n  \"radius\": 1\n}", "c.json");
    ASSERT_EQ(f.errors.size(), 2u);
    EXPECT_EQ(f.errors[0].format(), "c.json:2:12: turns: expected a whole number");
    EXPECT_EQ(f.errors[1].where.line, 3);
    EXPECT_EQ(f.errors[1].where.field, "radius");
    const CoilFile z = parseCoilJson(R"({"turns": 0})", "z.json");
    EXPECT_FALSE(z.coil);
    ASSERT_FALSE(z.errors.empty());
    EXPECT_NE(z.errors[0].format().find("turns"), std::string::npos);
    EXPECT_FALSE(parseCoilJson("{", "broken.json").errors.empty());
    EXPECT_FALSE(loadCoilFile("/nonexistent/coil.json").errors.empty());
}
