// The parsers of outside input (measurement CSV, coil JSON, force tables) never crash, throw or
// hang, and always either succeed or say where they failed, whatever the bytes; what they accept is
// finite and within the documented input ranges, and so are the forces computed from it.
#include "evmc/physics/coil_file.h"
#include "evmc/physics/force_table.h"
#include "evmc/physics/input_ranges.h"
#include "evmc/physics/permeability.h"

#include "../fuzz/mutate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace evmc::physics;

using evmc::test::mutate;

TEST(ParserFuzz, MeasurementsCsv)
{
    const std::string seed = "# x\ncurrent_A,gap_mm,force_N,trial\n1.2,0.5,0.31,1\n0.6,1.0,0.05,2\n";
    std::mt19937 rng(11);
    for (int i = 0; i < 3000; ++i) {
        const auto f = parseMeasurementsCsv(mutate(seed, rng), "fuzz.csv");
        for (const auto& d : f.errors) EXPECT_EQ(d.where.file, "fuzz.csv");
        for (const auto& r : f.rows) {
            EXPECT_GT(r.gap_m, 0);
            EXPECT_LE(r.gap_m, kMaxGap_m);
            EXPECT_GE(r.current_A, 0);
            EXPECT_LE(r.current_A, kMaxCurrent_A);
            EXPECT_TRUE(std::isfinite(r.force_N) && std::fabs(r.force_N) <= kMaxMeasuredForce_N) << r.force_N;
        }
    }
}

TEST(ParserFuzz, CoilJson)
{
    const std::string seed =
        R"({"turns": 800, "layers": 1, "core_radius_mm": 1.625, "close_wound": false, "pitch_mm": 0.05})";
    std::mt19937 rng(12);
    for (int i = 0; i < 3000; ++i) {
        const CoilFile f = parseCoilJson(mutate(seed, rng), "fuzz.json");
        EXPECT_NE(f.coil.has_value(), !f.errors.empty());
        if (f.coil) {
            EXPECT_TRUE(validate(*f.coil).empty());
            EXPECT_TRUE(std::isfinite(f.coil->current_A) && std::isfinite(f.coil->mu_effective));
        }
    }
}

TEST(ParserFuzz, ForceTableFiles)
{
    const std::string seed =
        "# evmc force table 1\n# key: k\n# arrangement: edge\n# axis_offset_m: 0.0036\n# direction: 1 0 0\n"
        "gap_m,current_A,fx_N,fy_N,fz_N\n0.001,1.2,0.2,0,0\n0.002,1.2,0.1,0,0\n";
    const std::string path = (std::filesystem::temp_directory_path() / "evmc-fuzz-table.csv").string();
    std::mt19937 rng(13);
    for (int i = 0; i < 2000; ++i) {
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << mutate(seed, rng);
        }
        evmc::core::Diagnostic d;
        if (const auto t = ForceTable::load(path, &d)) {
            EXPECT_GE(t->gaps_m().size(), 2u);
            // Anywhere inside the table and a little outside it, the interpolated force is finite.
            for (double g : {t->gaps_m().front(), 1.5e-3, t->gaps_m().back(), 2 * t->gaps_m().back()})
                for (double c : {0.0, 0.6, 1.2}) {
                    const Vec3 f = t->forceVector_N(g, c);
                    EXPECT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) &&
                                std::isfinite(t->force_N(g, c)))
                        << "iteration " << i << " gap " << g;
                }
        } else {
            EXPECT_EQ(d.where.file, path);
        }
    }
    std::remove(path.c_str());
}
