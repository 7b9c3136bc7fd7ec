#include "evmc/physics/force_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace evmc::physics;

namespace {

std::vector<double> range(double a, double b, double step)
{
    std::vector<double> v;
    for (double x = a; x <= b + 1e-12; x += step) v.push_back(x);
    return v;
}

ForceModel model(CoreKind core = CoreKind::Mu)
{
    ForceModelOptions o;
    o.core = core;
    return ForceModel(CoilSpec{}, Arrangement::CubeEdge, o);
}

std::string tempPath(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

} // namespace

TEST(ForceTable, InterpolatesBetweenGridPoints)
{
    const ForceModel m = model(CoreKind::Physical);
    const ForceTable t = ForceTable::build(m, range(0.5e-3, 20e-3, 0.5e-3), range(0, 1.2, 0.05));
    // On the grid: exact.
    EXPECT_NEAR(t.force_N(2.5e-3, 1.2), m.at(2.5e-3, 1.2).separation_N,
                1e-12 * std::fabs(m.at(2.5e-3, 1.2).separation_N));
    // Between gaps and currents: within 0.5 %, and 2 % at 0.33 A, next to the knee where the graded
    // rods' middles saturate (0.30-0.35 A at 0.5 mm; measured 1.7 % at 0.7 mm, 1.1 % at 3.2 mm).
    for (double g : {0.7e-3, 3.2e-3, 11.7e-3, 19.9e-3}) {
        for (double i : {0.12, 0.33, 1.01, 1.2}) {
            const double direct = m.at(g, i).separation_N;
            EXPECT_NEAR(t.force_N(g, i) / direct, 1, i == 0.33 ? 2e-2 : 5e-3) << g << " m, " << i << " A";
        }
    }
    // Like polarities side by side repel; zero current, zero force.
    EXPECT_GT(t.force_N(5e-3, 1.2), 0);
    EXPECT_EQ(t.force_N(5e-3, 0), 0);
    // Outside the grid: held below, falling off beyond.
    EXPECT_DOUBLE_EQ(t.force_N(0.1e-3, 1.2), t.force_N(0.5e-3, 1.2));
    EXPECT_LT(t.force_N(40e-3, 1.2), t.force_N(20e-3, 1.2));
    EXPECT_GT(t.force_N(40e-3, 1.2), 0);
}

TEST(ForceTable, SavesLoadsAndCaches)
{
    const std::string path = tempPath("evmc-force-table-test.csv");
    std::remove(path.c_str());
    const auto gaps = range(0.5e-3, 5e-3, 0.5e-3);
    const std::vector<double> currents{0.6, 1.2};
    bool rebuilt = false;
    const ForceTable a = ForceTable::loadOrBuild(path, model(), gaps, currents, &rebuilt);
    EXPECT_TRUE(rebuilt);
    const ForceTable b = ForceTable::loadOrBuild(path, model(), gaps, currents, &rebuilt);
    EXPECT_FALSE(rebuilt) << "same model and grid: read from the cache";
    EXPECT_EQ(a.force_N(1.3e-3, 0.9), b.force_N(1.3e-3, 0.9));
    // Another model invalidates the cache.
    ForceTable::loadOrBuild(path, model(CoreKind::Air), gaps, currents, &rebuilt);
    EXPECT_TRUE(rebuilt);
    std::remove(path.c_str());
}

TEST(ForceTable, RejectsFilesThatAreNotTables)
{
    const std::string path = tempPath("evmc-not-a-table.csv");
    {
        std::FILE* f = std::fopen(path.c_str(), "w");
        std::fputs("# evmc force table 1\ngap_m,current_A,fx_N,fy_N,fz_N\n0.001,1.2,1,0,0\n0.002,1.2,oops,0,0\n", f);
        std::fclose(f);
    }
    evmc::core::Diagnostic d;
    EXPECT_FALSE(ForceTable::load(path, &d));
    EXPECT_EQ(d.where.line, 4);
    EXPECT_FALSE(ForceTable::load("/nonexistent/table.csv", &d));
    std::remove(path.c_str());
}
