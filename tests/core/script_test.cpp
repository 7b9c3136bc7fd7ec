#include "evmc/core/command_schedule.h"
#include "evmc/core/json.h"
#include "evmc/core/replay.h"
#include "evmc/core/script.h"

#include <gtest/gtest.h>

#include <random>

using namespace evmc::core;

namespace {

std::string firstError(const LoadResult& r) { return r.errors.empty() ? std::string() : r.errors.front().format(); }

bool anyErrorContains(const LoadResult& r, const std::string& s)
{
    for (const auto& e : r.errors)
        if (e.format().find(s) != std::string::npos) return true;
    return false;
}

const char* kGood = R"({
  "format": "evmc-script",
  "version": 1,
  "name": "two",
  "cubes": [
    {"id": 1, "cell": [0, 0, 0]},
    {"id": 2, "cell": [1, 0, 0], "orientation": "+Y-X+Z", "type": 3}
  ],
  "timing": {"pivot": {"launch_s": 0.1, "travel_s": 0.9, "catch_s": 0.2}, "duty": 200},
  "maneuvers": [
    {"cube": 2, "axis": "Z", "direction": "CCW", "pause_s": 0.5, "comment": "up"}
  ]
})";

} // namespace

TEST(Script, ParsesAllFields)
{
    const auto r = parseScriptJson(kGood, "good.json");
    ASSERT_TRUE(r.ok()) << firstError(r);
    const Script& s = *r.script;
    EXPECT_EQ(s.name, "two");
    ASSERT_EQ(s.cubes.size(), 2u);
    EXPECT_EQ(s.cubes[1].orientation.toString(), "+Y-X+Z");
    EXPECT_EQ(s.cubes[1].type, 3);
    EXPECT_DOUBLE_EQ(s.timing.pivot_travel_s, 0.9);
    EXPECT_EQ(s.timing.duty, 200);
    ASSERT_EQ(s.steps.size(), 1u);
    EXPECT_EQ(s.steps[0].request.cube_id, 2);
    EXPECT_EQ(s.steps[0].request.axis, Axis::Z);
    EXPECT_DOUBLE_EQ(s.steps[0].pause_s, 0.5);
    EXPECT_EQ(s.steps[0].comment, "up");
    EXPECT_EQ(s.steps[0].where.line, 11);
}

TEST(Script, WriteThenReadIsIdentical)
{
    const auto r = parseScriptJson(kGood, "good.json");
    ASSERT_TRUE(r.ok());
    const std::string text = writeScriptJson(*r.script);
    const auto again = parseScriptJson(text, "again.json");
    ASSERT_TRUE(again.ok()) << firstError(again) << "\n" << text;
    EXPECT_EQ(*again.script, *r.script);
    // Comments survive: the app saves projects through this writer.
    EXPECT_NE(text.find("\"comment\": \"up\""), std::string::npos) << text;
}

TEST(Script, MalformedJsonGivesLineAndColumn)
{
    const auto r = parseScriptJson("{\n  \"format\": \"evmc-script\",\n  \"version\": 1,,\n}", "bad.json");
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].where.line, 3);
    EXPECT_EQ(r.errors[0].where.column, 16);
    EXPECT_NE(firstError(r).find("bad.json:3:16"), std::string::npos) << firstError(r);
}

TEST(Script, ReportsEveryErrorWithItsField)
{
    const char* text = R"({
  "format": "evmc-script",
  "version": 1,
  "colour": "red",
  "cubes": [
    {"id": 1, "cell": [0, 0, 0]},
    {"id": 1, "cell": [1, 0, 0]},
    {"id": 3, "cell": [0, 0, 0]},
    {"id": 4, "cell": [0, 1.5, 0]},
    {"id": 5, "cell": [0, 0], "orientation": "+X+X+Z"},
    {"id": -2, "cell": [9, 9, 9]}
  ],
  "maneuvers": [
    {"cube": 1, "axis": "W", "direction": "CCW"},
    {"cube": 1, "axis": "X", "direction": "up", "speed": 3}
  ]
})";
    const auto r = parseScriptJson(text, "many.json");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(anyErrorContains(r, "many.json:4:13: colour: unknown field \"colour\""));
    EXPECT_TRUE(anyErrorContains(r, "cubes[3].cell[1]: expected a whole number, found 1.5"));
    EXPECT_TRUE(anyErrorContains(r, "cubes[4].cell: expected [x, y, z]"));
    EXPECT_TRUE(anyErrorContains(r, "cubes[4].orientation: \"+X+X+Z\" is not a rotation"));
    EXPECT_TRUE(anyErrorContains(r, "cubes[5].id: -2 is out of range"));
    EXPECT_TRUE(anyErrorContains(r, "maneuvers[0].axis: axis \"W\" is not X, Y or Z"));
    EXPECT_TRUE(anyErrorContains(r, "maneuvers[1].direction: direction \"up\" is not CW or CCW"));
    EXPECT_TRUE(anyErrorContains(r, "maneuvers[1].speed: unknown field"));
}

TEST(Script, DuplicatesAndDisconnectedShapes)
{
    const char* dup = R"({"format": "evmc-shape", "version": 1, "cubes": [
      {"id": 1, "cell": [0, 0, 0]},
      {"id": 1, "cell": [1, 0, 0]},
      {"id": 2, "cell": [0, 0, 0]}]})";
    auto r = parseScriptJson(dup, "dup.json");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(anyErrorContains(r, "dup.json:3:7: cubes[1]: duplicate cube ID 1 (first used at line 2)"));
    EXPECT_TRUE(
        anyErrorContains(r, "dup.json:4:7: cubes[2]: cube 2 is in cell (0, 0, 0), which cube 1 already occupies"));

    const char* split = R"({"format": "evmc-shape", "version": 1, "cubes": [
      {"id": 1, "cell": [0, 0, 0]},
      {"id": 2, "cell": [1, 0, 0]},
      {"id": 3, "cell": [3, 0, 0]}]})";
    r = parseScriptJson(split, "split.json");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(anyErrorContains(r, "split.json:4:7: cubes[2]: the shape is not face-connected: cubes 3"));
}

TEST(Script, VersionFormatAndMissingFields)
{
    auto r =
        parseScriptJson(R"({"format": "evmc-script", "version": 2, "cubes": [{"id": 1, "cell": [0,0,0]}]})", "v.json");
    EXPECT_TRUE(anyErrorContains(r, "format version 2 is newer"));
    r = parseScriptJson(R"({"format": "other", "version": 1, "cubes": []})", "f.json");
    EXPECT_TRUE(anyErrorContains(r, "unknown format \"other\""));
    r = parseScriptJson(R"({"version": 1})", "m.json");
    EXPECT_TRUE(anyErrorContains(r, "missing field \"format\""));
    EXPECT_TRUE(anyErrorContains(r, "missing field \"cubes\""));
    r = parseScriptJson(R"([1, 2])", "a.json");
    EXPECT_TRUE(anyErrorContains(r, "expected a object, found a array"));
    r = parseScriptJson(
        R"({"format": "evmc-script", "version": 1, "cubes": [{"id": 1, "cell": [0,0,0]}, {"id": 2, "cell": [1,0,0]}],
      "maneuvers": [{"cube": 7, "axis": "X", "direction": "CW"}]})",
        "u.json");
    EXPECT_TRUE(anyErrorContains(r, "maneuvers[0].cube: there is no cube 7"));
}

TEST(Script, SungCsvAndSpocCsv)
{
    auto r = parseShapeCsv("0,0,0\n1,0,0,255,0,0,1\n1,1,0,0,0,255\n", "sung.csv");
    ASSERT_TRUE(r.ok()) << firstError(r);
    ASSERT_EQ(r.script->cubes.size(), 3u);
    EXPECT_EQ(r.script->cubes[2].id, 3);
    EXPECT_EQ(r.script->cubes[2].cell, (Vec3i{1, 1, 0}));

    r = parseShapeCsv("index,x,y,z,type\n0,0,0,0,2\n1,0,1,0,1\n", "spoc.csv");
    ASSERT_TRUE(r.ok()) << firstError(r);
    EXPECT_EQ(r.script->cubes[1].id, 2);
    EXPECT_EQ(r.script->cubes[1].type, 1);

    r = parseShapeCsv("0,0,0\n1,0\n1,x,0\n", "bad.csv");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(anyErrorContains(r, "bad.csv:2:1: expected 3, 6 or 7 fields"));
    EXPECT_TRUE(anyErrorContains(r, "bad.csv:3:2: y: \"x\" is not a whole number"));

    r = parseShapeCsv("a,b,c\n0,0,0\n", "hdr.csv");
    EXPECT_TRUE(anyErrorContains(r, "unknown CSV header"));
    r = parseShapeCsv("index,x,y,z,type\n0,0,0,0,1\n0,1,0,0,1\n", "dupidx.csv");
    EXPECT_TRUE(anyErrorContains(r, "duplicate cube ID 1"));
}

TEST(Script, SpocBenchmarkFilesLoad)
{
    for (const char* name : {"ISS", "JWST"})
        for (const char* which : {"initial", "target"}) {
            const std::string path =
                std::string(EVMC_SOURCE_DIR) + "/../shared/benchmarks/spoc3/" + name + "/" + which + ".csv";
            const auto r = loadFile(path);
            if (!r.ok() && !r.errors.empty() && r.errors[0].format().find("cannot open") != std::string::npos)
                GTEST_SKIP() << "shared benchmarks not beside the checkout";
            ASSERT_TRUE(r.ok()) << firstError(r);
            EXPECT_EQ(r.script->cubes.size(), std::string(name) == "ISS" ? 148u : 643u);
        }
}

TEST(Script, BuiltInExamplesLoadAndReplay)
{
    const std::string dir = std::string(EVMC_SOURCE_DIR) + "/resources/";
    for (const char* f : {"scripts/pivot.json", "scripts/traversal.json", "scripts/four-cube-demo.json",
                          "shapes/chair.json", "shapes/table.json", "shapes/couch.json"}) {
        const auto r = loadFile(dir + f);
        ASSERT_TRUE(r.ok()) << f << ": " << firstError(r);
        const auto rep = replay(*r.script);
        EXPECT_TRUE(rep.ok()) << f;
        EXPECT_EQ(rep.steps.size(), r.script->steps.size());
    }
    const auto demo = replay(*loadFile(dir + "scripts/four-cube-demo.json").script);
    ASSERT_EQ(demo.steps.size(), 5u);
    EXPECT_EQ(demo.steps[0].maneuver.kind, ManeuverKind::Pivot);
    EXPECT_EQ(demo.steps[1].maneuver.kind, ManeuverKind::Traversal);
    EXPECT_EQ(demo.steps[2].maneuver.kind, ManeuverKind::Traversal);
    EXPECT_EQ(demo.steps[3].maneuver.kind, ManeuverKind::Pivot);
    EXPECT_EQ(demo.final.find(4)->cell, (Vec3i{-1, 0, 0}));
    EXPECT_EQ(demo.final.find(3)->cell, (Vec3i{1, 0, -1}));
    EXPECT_NEAR(demo.duration_s, 3 * 1.5 + 2 * 1.0, 1e-9);
}

TEST(Script, ReplayStopsAtTheIllegalStep)
{
    const char* text = R"({"format": "evmc-script", "version": 1,
      "cubes": [{"id": 1, "cell": [0, 0, 0]}, {"id": 2, "cell": [1, 0, 0]}],
      "maneuvers": [{"cube": 2, "axis": "Z", "direction": "CCW"},
                    {"cube": 2, "axis": "Y", "direction": "CW"}]})";
    const auto r = parseScriptJson(text, "s.json");
    ASSERT_TRUE(r.ok());
    const auto rep = replay(*r.script);
    EXPECT_FALSE(rep.ok());
    EXPECT_EQ(rep.failed_index, 1);
    EXPECT_EQ(rep.steps.size(), 1u);
    EXPECT_EQ(rep.failure->kind, RefusalKind::NoNeighbour);
    EXPECT_EQ(rep.final.find(2)->cell, (Vec3i{0, 1, 0}));
}

TEST(Script, MutatedInputNeverCrashes)
{
    // A cheap fuzz: random byte edits of a valid script must load or fail with messages.
    std::mt19937 rng(5);
    const std::string base = kGood;
    const char alphabet[] = "{}[]\",:0123456789.-eE tfnul\\XYZ\n";
    for (int n = 0; n < 20000; ++n) {
        std::string s = base;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t pos = rng() % s.size();
            switch (rng() % 3) {
            case 0: s[pos] = alphabet[rng() % (sizeof alphabet - 1)]; break;
            case 1: s.erase(pos, 1 + rng() % 8); break;
            default: s.insert(pos, 1, alphabet[rng() % (sizeof alphabet - 1)]); break;
            }
            if (s.empty()) s.assign(1, '{');
        }
        const auto r = parseScriptJson(s, "fuzz.json");
        if (!r.ok()) {
            ASSERT_FALSE(r.errors.empty());
            for (const auto& d : r.errors) ASSERT_FALSE(d.message.format().empty());
        } else {
            replay(*r.script);
        }
    }
}

TEST(Json, StringsEscapesAndDepth)
{
    json::ParseError e;
    auto v = json::parse(R"({"a": "x\u00e9\ud83d\ude00\n", "b": [true, false, null, -1.5e2]})", e);
    ASSERT_TRUE(v) << e.what;
    EXPECT_EQ(v->get("a")->string, "x\xC3\xA9\xF0\x9F\x98\x80\n");
    EXPECT_DOUBLE_EQ(v->get("b")->array[3].number, -150.0);
    EXPECT_FALSE(json::parse(std::string(1000, '['), e));
    EXPECT_EQ(e.what, "nesting too deep");
    EXPECT_FALSE(json::parse(R"("\ud800")", e));
    EXPECT_FALSE(json::parse("01", e));
    EXPECT_FALSE(json::parse("1e999", e));
}

TEST(Script, StepTimingAndDutyOverrideTheScriptsAndRoundTrip)
{
    const char* text = R"({"format": "evmc-script", "version": 1,
      "cubes": [{"id": 1, "cell": [0, 0, 0]}, {"id": 2, "cell": [1, 0, 0]}],
      "maneuvers": [{"cube": 2, "axis": "Z", "direction": "CCW", "timing": {"travel_s": 0.7, "duty": 90}}]})";
    const LoadResult r = parseScriptJson(text, "t.json");
    ASSERT_TRUE(r.ok()) << firstError(r);
    const StepOptions& o = r.script->steps[0].options;
    EXPECT_EQ(o.travel_s, 0.7);
    EXPECT_EQ(o.duty, 90);
    EXPECT_FALSE(o.launch_s.has_value());
    const ReplayResult rr = replay(*r.script);
    ASSERT_TRUE(rr.ok());
    EXPECT_DOUBLE_EQ(rr.steps[0].magnets.phases[1].duration_s, 0.7);
    EXPECT_DOUBLE_EQ(rr.steps[0].magnets.phases[0].duration_s, ManeuverTiming{}.pivot_launch_s)
        << "unset fields keep the script's";
    for (const auto& a : rr.steps[0].magnets.phases[0].assignments) EXPECT_EQ(a.duty, 90);
    const LoadResult again = parseScriptJson(writeScriptJson(*r.script), "again.json");
    ASSERT_TRUE(again.ok()) << firstError(again);
    EXPECT_EQ(*again.script, *r.script);

    const LoadResult bad =
        parseScriptJson(R"({"format": "evmc-script", "version": 1, "cubes": [{"id": 1, "cell": [0, 0, 0]}],
      "maneuvers": [{"cube": 1, "axis": "Z", "direction": "CCW", "timing": {"duty": 300, "swing_s": 1}}]})",
                        "bad.json");
    EXPECT_TRUE(anyErrorContains(bad, "maneuvers[0].timing.duty")) << firstError(bad);
    EXPECT_TRUE(anyErrorContains(bad, "swing_s")) << firstError(bad);
}

TEST(Script, ReplayPastRefusalsChecksEveryLaterStep)
{
    Script s;
    s.cubes = {Cube{}, Cube{}};
    s.cubes[0].id = 1;
    s.cubes[1].id = 2;
    s.cubes[1].cell = {1, 0, 0};
    auto step = [](Axis a) {
        ScriptStep st;
        st.request = {2, a, Direction::CCW, 0};
        return st;
    };
    // X first has no neighbour in its plane; Z then pivots; X after it is legal.
    s.steps = {step(Axis::X), step(Axis::Z), step(Axis::X)};
    const ReplayResult stop = replay(s);
    EXPECT_EQ(stop.failed_index, 0);
    EXPECT_TRUE(stop.steps.empty());
    const ReplayResult all = replay(s, true);
    EXPECT_EQ(all.failed_index, 0);
    ASSERT_EQ(all.refused.size(), 1u);
    ASSERT_EQ(all.steps.size(), 2u);
    EXPECT_EQ(all.steps[0].index, 1);
    EXPECT_EQ(all.steps[1].index, 2);
    const ScheduleResult upTo = commandSchedule(all, all.failed_index);
    EXPECT_TRUE(upTo.commands.empty()) << "nothing runs before the first illegal step";
    EXPECT_FALSE(commandSchedule(all).commands.empty());
}

// The cubes array is handed out element by element (the loader's memory stays near the file's
// size); only the root object's listed keys stream, nested arrays of the same name do not.
TEST(Json, StreamedArraysHandEachElementOutAndKeepNone)
{
    json::ParseError e;
    std::vector<std::string> seen;
    const auto v = json::parse(R"({"cubes": [{"id": 1}, {"id": 2}, 3], "other": {"cubes": [4, 5]}, "x": [6]})", e,
                               {"cubes"}, [&](std::string_view key, std::size_t k, const json::Value& element) {
                                   seen.push_back(std::string(key) + "[" + std::to_string(k) + "]=" +
                                                  json::typeName(element.type) + "@" + std::to_string(element.column));
                               });
    ASSERT_TRUE(v) << e.what;
    EXPECT_EQ(seen, (std::vector<std::string>{"cubes[0]=object@12", "cubes[1]=object@23", "cubes[2]=number@34"}));
    ASSERT_TRUE(v->get("cubes"));
    EXPECT_EQ(v->get("cubes")->type, json::Type::Array);
    EXPECT_TRUE(v->get("cubes")->array.empty());
    EXPECT_EQ(v->get("other")->get("cubes")->array.size(), 2u);
    EXPECT_EQ(v->get("x")->array.size(), 1u);
    EXPECT_FALSE(json::parse(R"({"cubes": [{"id": 1}, {"id": 2} "x"]})", e, {"cubes"},
                             [](std::string_view, std::size_t, const json::Value&) {}));
    EXPECT_EQ(e.what, "expected ',' or ']'");
}

// Streaming changes nothing a user sees: cube errors come after the root's, in field order, and a
// text that is not JSON after good cubes reports only that.
TEST(Script, StreamedCubesKeepTheErrorsAndTheirOrder)
{
    const auto r = parseScriptJson(R"({"cubes": [{"id": 1, "cell": [0, 0, 0]}, {"id": 0, "cell": [1, 0, 0]}],
 "format": "evmc-shape", "version": 99})",
                                   "order.json");
    ASSERT_EQ(r.errors.size(), 2u) << firstError(r);
    EXPECT_NE(r.errors[0].format().find("order.json:2:37: version: format version 99 is newer"), std::string::npos)
        << r.errors[0].format();
    EXPECT_NE(r.errors[1].format().find("order.json:1:49: cubes[1].id: 0 is out of range"), std::string::npos)
        << r.errors[1].format();
    const auto broken = parseScriptJson(
        R"({"format": "evmc-shape", "version": 1, "cubes": [{"id": 0, "cell": [0, 0, 0]}, )", "broken.json");
    ASSERT_EQ(broken.errors.size(), 1u);
    EXPECT_NE(firstError(broken).find("broken.json:1:80: not valid JSON"), std::string::npos) << firstError(broken);
}

TEST(Json, StreamedPathsReachIntoObjects)
{
    json::ParseError e;
    std::vector<std::string> seen;
    const auto v = json::parse(
        R"({"script": {"cubes": [1, 2], "x": [3]}, "cubes": [4], "o": {"script": {"cubes": [5]}}})", e,
        {"script.cubes", "cubes"}, [&](std::string_view path, std::size_t k, const json::Value& element) {
            seen.push_back(std::string(path) + "[" + std::to_string(k) + "]@" + std::to_string(element.column));
        });
    ASSERT_TRUE(v) << e.what;
    EXPECT_EQ(seen, (std::vector<std::string>{"script.cubes[0]@23", "script.cubes[1]@26", "cubes[0]@51"}));
    EXPECT_TRUE(v->get("script")->get("cubes")->array.empty());
    EXPECT_EQ(v->get("script")->line, 1);
    EXPECT_EQ(v->get("script")->column, 12);
    EXPECT_EQ(v->get("script")->get("x")->array.size(), 1u);
    EXPECT_EQ(v->get("o")->get("script")->get("cubes")->array.size(), 1u);
}

// Fields are views into the text: padding, carriage returns and comments as before.
TEST(Script, CsvFieldsArePaddedAndCarriageReturnsIgnored)
{
    const auto r =
        parseShapeCsv("\xEF\xBB\xBFx,y,z\r\n 0 ,\t0, 0 \r\n# a comment\r\n\r\n+1,0,0,1, 2 ,3\r\n1,1,0", "crlf.csv");
    ASSERT_TRUE(r.ok()) << firstError(r);
    ASSERT_EQ(r.script->cubes.size(), 3u);
    EXPECT_EQ(r.script->cubes[1].cell, (Vec3i{1, 0, 0}));
    EXPECT_EQ(r.script->cubes[2].cell, (Vec3i{1, 1, 0}));
    const auto bad = parseShapeCsv("x,y,z\r\n0,0,0\r\n1,0,q \r\n", "bad.csv");
    EXPECT_EQ(firstError(bad), "bad.csv:3:3: z: \"q\" is not a whole number within +-1000000");
    EXPECT_EQ(
        firstError(parseShapeCsv("x,y,w\r\n", "h.csv")),
        "h.csv:1:1: header: unknown CSV header \"x,y,w\" (expected \"index,x,y,z,type\" or \"x,y,z[,r,g,b,alpha]\")");
}

// A file of many bad lines keeps the first kMaxErrorsPerFile errors and counts the others: before,
// 16 MB of such lines took 1.2 GB of messages.
TEST(Script, ErrorsOfAFileAreCappedAndCounted)
{
    std::string csv = "x,y,z\n";
    for (int k = 0; k < 10000; ++k) csv += "a,b,c\n"; // three errors a line
    const auto r = parseShapeCsv(csv, "many.csv");
    ASSERT_EQ(r.errors.size(), kMaxErrorsPerFile + 1);
    EXPECT_EQ(r.errors[0].format(), "many.csv:2:1: x: \"a\" is not a whole number within +-1000000");
    EXPECT_EQ(r.errors.back().format(), "many.csv: further errors not shown: 29900");
    EXPECT_EQ(errorCount(r.errors), 30000u); // what a summary line counts: all, not those kept

    std::string json = R"({"format": "evmc-shape", "version": 1, "cubes": [)";
    for (int k = 0; k < 500; ++k) json += std::string(k ? ", " : "") + R"({"id": 0, "cell": [0, 0, 0]})";
    const auto j = parseScriptJson(json + "]}", "many.json");
    ASSERT_EQ(j.errors.size(), kMaxErrorsPerFile + 1);
    EXPECT_EQ(j.errors.back().format(), "many.json: further errors not shown: 400");

    // The checks of a whole configuration too (here: 300 cubes in one cell).
    std::string same = "x,y,z\n";
    for (int k = 0; k < 301; ++k) same += "0,0,0\n";
    const auto s = parseShapeCsv(same, "same.csv");
    ASSERT_EQ(s.errors.size(), kMaxErrorsPerFile + 1);
    EXPECT_EQ(s.errors.back().format(), "same.csv: further errors not shown: 200");
    EXPECT_EQ(errorCount(s.errors), 300u);
    EXPECT_EQ(errorCount(parseShapeCsv("x,y,z\na,0,0\n", "one.csv").errors), 1u);
}

// A value written by one Writer nests in another as the same text as writing it there directly.
TEST(Json, WrittenTextNestsWithTheOuterIndentation)
{
    json::Writer inner;
    inner.beginObject().key("a").beginArray(true).value(1).value(2).endArray().key("b").beginArray();
    inner.beginObject().key("c").value("x\ny").endObject().endArray().endObject();
    json::Writer direct;
    direct.beginObject().key("k").beginObject().key("a").beginArray(true).value(1).value(2).endArray();
    direct.key("b").beginArray().beginObject().key("c").value("x\ny").endObject().endArray().endObject();
    direct.key("n").value(3).endObject();
    json::Writer nested;
    nested.beginObject().key("k").written(inner.str()).key("n").value(3).endObject();
    EXPECT_EQ(std::move(nested).str(), direct.str());
}
