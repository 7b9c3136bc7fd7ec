// The parsers of outside input (measurement CSV, coil JSON, force tables) never crash and always
// either succeed or say where they failed, whatever the bytes.
#include "evmc/physics/coil_file.h"
#include "evmc/physics/force_table.h"
#include "evmc/physics/permeability.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace evmc::physics;

namespace {

std::string mutate(std::string s, std::mt19937& rng)
{
    static const char alphabet[] = "0123456789.,-+eE#\n\r\t :\"{}[]truefalsnNaI_";
    std::uniform_int_distribution<int> op(0, 3), ch(0, int(sizeof(alphabet)) - 2);
    const int edits = 1 + int(rng() % 6);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = s.empty() ? 0 : rng() % s.size();
        switch (op(rng)) {
        case 0: if (!s.empty()) s.erase(at, 1 + rng() % 4); break;
        case 1: s.insert(at, 1, alphabet[ch(rng)]); break;
        case 2: if (!s.empty()) s[at] = char(rng() % 256); break;
        default: s.insert(at, s.substr(at, rng() % 12)); break;
        }
    }
    return s;
}

} // namespace

TEST(ParserFuzz, MeasurementsCsv)
{
    const std::string seed = "# x\ncurrent_A,gap_mm,force_N,trial\n1.2,0.5,0.31,1\n0.6,1.0,0.05,2\n";
    std::mt19937 rng(11);
    for (int i = 0; i < 3000; ++i) {
        const auto f = parseMeasurementsCsv(mutate(seed, rng), "fuzz.csv");
        for (const auto& d : f.errors) EXPECT_EQ(d.where.file, "fuzz.csv");
        for (const auto& r : f.rows) {
            EXPECT_GT(r.gap_m, 0);
            EXPECT_GE(r.current_A, 0);
        }
    }
}

TEST(ParserFuzz, CoilJson)
{
    const std::string seed = R"({"turns": 800, "layers": 1, "core_radius_mm": 1.625, "close_wound": false, "pitch_mm": 0.05})";
    std::mt19937 rng(12);
    for (int i = 0; i < 3000; ++i) {
        const CoilFile f = parseCoilJson(mutate(seed, rng), "fuzz.json");
        EXPECT_NE(f.coil.has_value(), !f.errors.empty());
        if (f.coil) {
            EXPECT_TRUE(validate(*f.coil).empty());
        }
    }
}

TEST(ParserFuzz, ForceTableFiles)
{
    const std::string seed = "# evmc force table 1\n# key: k\n# arrangement: edge\n# axis_offset_m: 0.0036\n# direction: 1 0 0\n"
                             "gap_m,current_A,fx_N,fy_N,fz_N\n0.001,1.2,0.2,0,0\n0.002,1.2,0.1,0,0\n";
    const std::string path = (std::filesystem::temp_directory_path() / "evmc-fuzz-table.csv").string();
    std::mt19937 rng(13);
    for (int i = 0; i < 200; ++i) {
        {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << mutate(seed, rng);
        }
        evmc::core::Diagnostic d;
        if (const auto t = ForceTable::load(path, &d)) {
            EXPECT_GE(t->gaps_m().size(), 2u);
            (void)t->force_N(1.5e-3, 1.0);
        }
    }
    std::remove(path.c_str());
}
