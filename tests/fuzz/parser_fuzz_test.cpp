// Scripts, shapes (JSON and CSV), project files and bare JSON under mutation: no parser throws,
// crashes or hangs; every error names the file; whatever is accepted is within the documented
// ranges (cube IDs, cells, durations, duty, next step), so no NaN or infinity gets any further.
#include "evmc/model/project.h"

#include "evmc/core/json.h"
#include "evmc/core/script.h"

#include "mutate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

using namespace evmc;
using evmc::test::mutate;

namespace {

constexpr int kIterations = 10000;

std::string readSource(const std::string& relative)
{
    std::ifstream in(std::string(EVMC_SOURCE_DIR) + "/" + relative, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> seeds(std::initializer_list<const char*> files)
{
    std::vector<std::string> out;
    for (const char* f : files) {
        out.push_back(readSource(f));
        EXPECT_FALSE(out.back().empty()) << f;
    }
    return out;
}

void expectWithinRanges(const core::Script& s, const std::string& what)
{
    for (const core::Cube& c : s.cubes) {
        EXPECT_TRUE(c.id >= 1 && c.id <= core::kMaxCubeIdInLattice) << what;
        for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(c.cell[a]), core::kMaxCoordinate) << what;
    }
    const core::ManeuverTiming& t = s.timing;
    for (double d : {t.pivot_launch_s, t.pivot_travel_s, t.pivot_catch_s, t.traversal_launch_s, t.traversal_travel_s,
                     t.traversal_catch_s})
        EXPECT_TRUE(std::isfinite(d) && d >= 0 && d <= 60) << what << ": duration " << d;
    EXPECT_TRUE(t.duty >= 0 && t.duty <= 255) << what;
    for (const core::ScriptStep& st : s.steps)
        EXPECT_TRUE(std::isfinite(st.pause_s) && st.pause_s >= 0 && st.pause_s <= 3600) << what;
}

// Runs `parse` (true when it accepted the text) on kIterations mutations; a share of them must be
// accepted, or the range checks on accepted input would check nothing.
template <typename Parse>
void fuzz(const std::vector<std::string>& corpus, unsigned seed, const std::string& file, Parse parse)
{
    std::mt19937 rng(seed);
    int accepted = 0;
    for (int i = 0; i < kIterations; ++i) {
        const std::string& base = corpus[std::size_t(i) % corpus.size()];
        const std::string text = mutate(base, rng);
        const std::string what = file + " iteration " + std::to_string(i);
        try {
            accepted += parse(text, what);
        } catch (const std::exception& e) {
            ADD_FAILURE() << what << ": exception " << e.what();
        } catch (...) {
            ADD_FAILURE() << what << ": unknown exception";
        }
        if (::testing::Test::HasFailure()) return; // one reproducer is enough
    }
    EXPECT_GT(accepted, kIterations / 200) << file << ": too few mutations parse to exercise the range checks";
    std::printf("%s: %d of %d mutations accepted\n", file.c_str(), accepted, kIterations);
}

} // namespace

TEST(FuzzParsers, ScriptAndShapeJson)
{
    const auto corpus =
        seeds({"resources/scripts/pivot.json", "resources/scripts/four-cube-demo.json", "resources/shapes/chair.json",
               "tests/cli/data/reproducers/bom-pivot.json", "tests/cli/data/reproducers/script-named-evmc-project.json",
               "tests/cli/data/broken.json"});
    fuzz(corpus, 21, "fuzz.json", [](const std::string& text, const std::string& what) {
        const core::LoadResult r = core::parseScriptJson(text, "fuzz.json");
        EXPECT_NE(r.script.has_value(), !r.errors.empty()) << what;
        for (const auto& d : r.errors) EXPECT_EQ(d.where.file, "fuzz.json") << what;
        if (r.script) expectWithinRanges(*r.script, what);
        return r.ok();
    });
}

TEST(FuzzParsers, ShapeCsv)
{
    auto corpus = seeds({"tests/cli/data/reproducers/bom-chair.csv", "tests/cli/data/broken.csv"});
    corpus.push_back("index,x,y,z,type\n0,0,0,0,1\n1,1,0,0,2\n2,1,1,0,1\n");
    corpus.push_back("x,y,z\n0,0,0\n0,0,1\n0,1,1\n");
    fuzz(corpus, 22, "fuzz.csv", [](const std::string& text, const std::string& what) {
        const core::LoadResult r = core::parseShapeCsv(text, "fuzz.csv");
        EXPECT_NE(r.script.has_value(), !r.errors.empty()) << what;
        for (const auto& d : r.errors) {
            EXPECT_EQ(d.where.file, "fuzz.csv") << what;
            EXPECT_GE(d.where.line, 0) << what;
        }
        if (r.script) expectWithinRanges(*r.script, what);
        return r.ok();
    });
}

TEST(FuzzParsers, ProjectFiles)
{
    std::vector<std::string> corpus = seeds({"tests/cli/data/reproducers/crash-project-bracket-key.evmc",
                                             "tests/cli/data/reproducers/crash-project-bracket-key3.evmc"});
    const app::ProjectLoad demo =
        app::parseProject("{\"format\": \"evmc-project\", \"version\": 1, \"configuration\": " +
                              readSource("resources/shapes/chair.json") + ", \"script\": " +
                              readSource("resources/scripts/chair-to-table.json") + ", \"next_step\": 1}",
                          "seed.evmc");
    ASSERT_TRUE(demo.ok()) << (demo.errors.empty() ? "" : demo.errors[0].format());
    corpus.push_back(app::writeProject(*demo.project));
    corpus.push_back(app::writeProject(*demo.project)); // twice: most seeds are valid
    fuzz(corpus, 23, "fuzz.evmc", [](const std::string& text, const std::string& what) {
        const app::ProjectLoad r = app::parseProject(text, "fuzz.evmc");
        EXPECT_NE(r.project.has_value(), !r.errors.empty()) << what;
        for (const auto& d : r.errors) EXPECT_EQ(d.where.file, "fuzz.evmc") << what;
        if (r.project) {
            expectWithinRanges(r.project->script, what);
            EXPECT_TRUE(r.project->next_step >= 0 && r.project->next_step <= int(r.project->script.steps.size()))
                << what;
        }
        return r.ok();
    });
}

TEST(FuzzParsers, BareJson)
{
    const auto corpus =
        seeds({"resources/scripts/traversal.json", "tests/cli/data/reproducers/crash-project-bracket-key3.evmc"});
    fuzz(corpus, 24, "fuzz.json", [](const std::string& text, const std::string& what) {
        core::json::ParseError e;
        const auto v = core::json::parse(text, e);
        if (!v) {
            EXPECT_FALSE(e.what.empty()) << what;
            EXPECT_GE(e.line, 1) << what;
            EXPECT_GE(e.column, 1) << what;
        }
        // Whatever was read is written back as valid JSON (no NaN or infinity on the way out).
        if (v && v->type == core::json::Type::Number) {
            core::json::Writer w;
            w.value(v->number);
            core::json::ParseError again;
            EXPECT_TRUE(core::json::parse(w.str(), again)) << what << ": " << w.str();
        }
        return v.has_value();
    });
}
