#include "evmc/model/project.h"

#include "test_support.h"
#include "../core/small_file_system.h"

#include "evmc/core/atomic_file.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QTranslator>

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <map>

using namespace evmc;
using namespace evmc::app;

namespace {

Project sampleProject()
{
    const ProjectLoad r = loadProjectOrScript(test::sourcePath("resources/scripts/four-cube-demo.json"));
    EXPECT_TRUE(r.ok());
    Project p = *r.project;
    // The configuration has moved on from the script's start: one maneuver applied.
    const core::Resolution res = core::resolve(p.configuration, p.script.steps.at(0).request);
    EXPECT_TRUE(res.ok());
    core::apply(p.configuration, *res.maneuver);
    p.next_step = 1;
    return p;
}

} // namespace

TEST(Project, WriteThenParseGivesTheSameProject)
{
    const Project p = sampleProject();
    const std::string text = writeProject(p);
    const ProjectLoad back = parseProject(text, "p.evmc");
    ASSERT_TRUE(back.ok()) << (back.errors.empty() ? "" : back.errors[0].format());
    EXPECT_EQ(*back.project, p);
    EXPECT_NE(back.project->configuration, p.script.initialLattice());
}

// docs/examples/four-cube-demo.evmc is the example the docs and the schema test use: it must be
// exactly what evmc writes, so the documented format cannot drift from the writer.
// EVMC_WRITE_EXAMPLE_PROJECT=1 build/bin/app_model_tests --gtest_filter='*DocumentedExample*'
// rewrites it after a deliberate format change.
TEST(Project, DocumentedExampleIsWhatEvmcWrites)
{
    if (qEnvironmentVariableIsSet("EVMC_WRITE_EXAMPLE_PROJECT")) {
        ASSERT_EQ(saveProject(sampleProject(), test::sourcePath("docs/examples/four-cube-demo.evmc")), QString());
    }
    const auto text = readText(test::sourcePath("docs/examples/four-cube-demo.evmc"));
    ASSERT_TRUE(text.has_value());
    const ProjectLoad r = parseProject(*text, "four-cube-demo.evmc");
    ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors[0].format());
    EXPECT_EQ(*r.project, sampleProject());
    EXPECT_EQ(*text, writeProject(sampleProject()));
}

TEST(Project, SavedFileReopensIdentical)
{
    QTemporaryDir dir;
    const Project p = sampleProject();
    const QString path = dir.filePath(QStringLiteral("demo.evmc"));
    ASSERT_EQ(saveProject(p, path), QString());
    const ProjectLoad back = loadProjectOrScript(path);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back.project, p);
}

TEST(Project, SaveToAnUnwritablePlaceSaysWhere)
{
    const QString error = saveProject(sampleProject(), QStringLiteral("/nonexistent-dir/x.evmc"));
    EXPECT_TRUE(error.contains(QStringLiteral("/nonexistent-dir/x.evmc"))) << error.toStdString();
}

TEST(Project, ErrorsInsideTheEmbeddedScriptNameTheirPlaceInTheProjectFile)
{
    std::string text = writeProject(sampleProject());
    const auto at = text.find("\"axis\": \"Z\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 11, "\"axis\": \"Q\"");
    int line = 1;
    for (std::size_t k = 0; k < at; ++k) line += text[k] == '\n';
    const ProjectLoad r = parseProject(text, "broken.evmc");
    ASSERT_FALSE(r.ok());
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0].where.file, "broken.evmc");
    EXPECT_EQ(r.errors[0].where.line, line);
    EXPECT_EQ(r.errors[0].where.field.rfind("script.maneuvers[", 0), 0u) << r.errors[0].where.field;
}

// The embedded objects are read in place in the project's text (no copy): line and column are
// those of the project file, on the objects' first line too (where a copy would start at column 1).
TEST(Project, EmbeddedObjectsReadInPlaceNameLineAndColumnOfTheProjectFile)
{
    // evmc's own layout: the bad value's line and column.
    std::string text = writeProject(sampleProject());
    const auto at = text.find("\"axis\": \"Z\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 11, "\"axis\": \"Q\"");
    const auto lineStart = text.rfind('\n', at) + 1;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const ProjectLoad r = parseProject(text, "broken.evmc");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].where.line, line) << r.errors[0].format();
    EXPECT_EQ(r.errors[0].where.column, static_cast<int>(at - lineStart) + 1 + 8) << r.errors[0].format();
    EXPECT_EQ(r.errors[0].where.field, "script.maneuvers[0].axis");

    // All on one line: the columns count from the start of the project's line, and the later
    // checks (a cell taken twice, found after the whole configuration was read) name theirs too.
    const std::string shape = R"({"format": "evmc-shape", "version": 1, "cubes": [{"id": 1, "cell": [0, 0, 0]}, )"
                              R"({"id": 2, "cell": [0, 0, 0]}]})";
    const std::string script = R"({"format": "evmc-script", "version": 1, "cubes": [{"id": 1, "cell": [0, 0, 0]}], )"
                               R"("maneuvers": [{"cube": 1, "axis": "Z", "direction": "up"}]})";
    const std::string oneLine =
        R"({"format": "evmc-project", "version": 1, "configuration": )" + shape + R"(, "script": )" + script + "}";
    const ProjectLoad bad = parseProject(oneLine, "one-line.evmc");
    ASSERT_EQ(bad.errors.size(), 2u);
    const std::size_t secondCube = oneLine.find(R"({"id": 2)");
    EXPECT_EQ(bad.errors[0].where.field, "script.maneuvers[0].direction");
    EXPECT_EQ(bad.errors[0].where.line, 1);
    EXPECT_EQ(bad.errors[0].where.column, static_cast<int>(oneLine.find(R"("up")")) + 1);
    EXPECT_EQ(bad.errors[1].where.field, "configuration.cubes[1]");
    EXPECT_EQ(bad.errors[1].where.line, 1);
    EXPECT_EQ(bad.errors[1].where.column, static_cast<int>(secondCube) + 1) << bad.errors[1].format();
    EXPECT_EQ(bad.errors[1].where.file, "one-line.evmc");

    // An error of a whole embedded object names where the object starts.
    std::string empty = oneLine;
    empty.replace(empty.find(shape), shape.size(), R"({"format": "evmc-shape", "version": 1, "cubes": []})");
    const ProjectLoad none = parseProject(empty, "empty.evmc");
    ASSERT_FALSE(none.errors.empty());
    EXPECT_EQ(none.errors.back().where.field, "configuration");
    EXPECT_EQ(none.errors.back().where.column, static_cast<int>(empty.find(R"({"format": "evmc-shape")")) + 1);
}

// The cubes of both objects stream to their readers: a second "script" would mix its cubes into the
// first one's, so it is an error of its own.
TEST(Project, AKeyGivenTwiceIsAnError)
{
    std::string text = writeProject(sampleProject());
    const auto at = text.find("\"script\":");
    ASSERT_NE(at, std::string::npos);
    text.insert(at, R"("script": {"format": "evmc-script", "version": 1, "cubes": [{"id": 9, "cell": [9, 9, 9]}]}, )");
    const ProjectLoad r = parseProject(text, "twice.evmc");
    ASSERT_FALSE(r.ok());
    bool twice = false;
    for (const auto& d : r.errors)
        twice = twice || (d.where.field == "script" && d.message.format().find("twice") != std::string::npos);
    EXPECT_TRUE(twice) << r.errors[0].format();
}

TEST(Project, RejectsWrongFormatUnknownFieldsAndBadStep)
{
    EXPECT_FALSE(parseProject("[1, 2]", "a").ok());
    EXPECT_FALSE(parseProject("{\"format\": \"evmc-script\", \"version\": 1}", "a").ok());
    EXPECT_FALSE(parseProject("not json", "a").ok());
    std::string text = writeProject(sampleProject());
    std::string extra = text;
    extra.insert(1, "\"colour\": 1,");
    const ProjectLoad unknown = parseProject(extra, "a");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.errors[0].where.field, "colour");
    const auto at = text.find("\"next_step\": 1");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 14, "\"next_step\": 99");
    const ProjectLoad bad = parseProject(text, "a");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.errors[0].where.field, "next_step");
}

TEST(Project, BuiltInsAreEmbedded)
{
    EXPECT_EQ(builtInScripts().size(), 3);
    EXPECT_EQ(builtInShapes().size(), 3);
    for (const QString& path : builtInScripts() + builtInShapes())
        EXPECT_TRUE(loadProjectOrScript(path).ok()) << path.toStdString();
}

// The reliability review's reproducers (tests/cli/data/reproducers/README.md).
TEST(Project, BracketedKeysAreErrorsWithTheirPlaceNotACrash)
{
    for (const char* name : {"crash-project-bracket-key.evmc", "crash-project-bracket-key3.evmc"}) {
        const QString path = test::sourcePath("tests/cli/data/reproducers/") + QLatin1String(name);
        ProjectLoad r;
        EXPECT_NO_THROW(r = loadProjectOrScript(path)) << name;
        ASSERT_FALSE(r.ok()) << name;
        ASSERT_FALSE(r.errors.empty()) << name;
        const core::Diagnostic& d = r.errors.front();
        EXPECT_EQ(d.where.file, path.toStdString());
        EXPECT_EQ(d.where.line, 1) << d.format();
        EXPECT_GT(d.where.column, 1) << d.format();
        EXPECT_EQ(d.where.field.rfind("script.[", 0), 0u) << d.format();
    }
}

TEST(Project, FilesWithAByteOrderMarkOpen)
{
    const ProjectLoad json = loadProjectOrScript(test::sourcePath("tests/cli/data/reproducers/bom-pivot.json"));
    ASSERT_TRUE(json.ok()) << (json.errors.empty() ? "" : json.errors[0].format());
    EXPECT_EQ(json.project->configuration.size(), 2u);
    const ProjectLoad csv = loadProjectOrScript(test::sourcePath("tests/cli/data/reproducers/bom-chair.csv"));
    ASSERT_TRUE(csv.ok()) << (csv.errors.empty() ? "" : csv.errors[0].format());
    EXPECT_EQ(csv.project->configuration.size(), 19u);
    // Columns count from after the mark: an error on line 1 names the column an editor shows.
    const ProjectLoad bad = parseProject("\xEF\xBB\xBF{\"format\": 7}", "bom.evmc");
    ASSERT_FALSE(bad.errors.empty());
    EXPECT_EQ(bad.errors[0].where.column, 12); // the 7
}

TEST(Project, AScriptNamedEvmcProjectOpensAsTheScript)
{
    const ProjectLoad r =
        loadProjectOrScript(test::sourcePath("tests/cli/data/reproducers/script-named-evmc-project.json"));
    ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors[0].format());
    EXPECT_EQ(r.project->script.name, "evmc-project");
    EXPECT_EQ(r.project->script.steps.size(), 1u);
    EXPECT_EQ(r.project->next_step, 0);
}

TEST(Project, SaveOnAFullFileSystemKeepsTheOldFile)
{
    test::SmallFileSystem fs;
    const Project p = sampleProject();
    QTemporaryDir fallback;
    const QString path =
        fs.mounted() ? QString::fromStdString(fs.path("full.evmc")) : fallback.filePath(QStringLiteral("full.evmc"));
    const std::string old = "{\"an\": \"old project\"}\n";
    {
        std::ofstream out(path.toStdString(), std::ios::binary);
        out << old;
    }
    if (fs.mounted()) {
        ASSERT_TRUE(fs.fill());
    } else {
        // No tmpfs here: a device that is full from the first byte.
        core::setWriteFunctionForTesting([](int, const void*, unsigned long) -> long {
            errno = ENOSPC;
            return -1;
        });
    }
    const QString error = saveProject(p, path);
    core::setWriteFunctionForTesting(nullptr);
    EXPECT_NE(error.indexOf(QStringLiteral("full.evmc: cannot write the file: no space left on the device")), -1)
        << error.toStdString();
    EXPECT_EQ(test::readAll(path.toStdString()), old);
    if (fs.mounted()) {
        EXPECT_EQ(fs.entries().size(), 2u) << "only the old file and the filler may remain";
    }
}

TEST(BuiltIns, NamesAndDescriptionsAreTranslatedFromTheFilesEnglish)
{
    test::app();
    const QStringList all = builtInScripts() + builtInShapes();
    ASSERT_GE(all.size(), 6);
    std::map<QString, QString> english;
    for (const QString& path : all) {
        const auto text = readText(path);
        ASSERT_TRUE(text) << path.toStdString();
        const core::LoadResult r = core::parseScriptJson(*text, path.toStdString());
        ASSERT_TRUE(r.ok()) << path.toStdString();
        // The table of texts to translate is the files' own English: a changed file shows here.
        EXPECT_EQ(builtInTitle(path), QString::fromStdString(r.script->name)) << path.toStdString();
        EXPECT_EQ(builtInDescription(path), QString::fromStdString(r.script->description)) << path.toStdString();
        english[path] = builtInTitle(path);
    }
    QTranslator de;
    ASSERT_TRUE(de.load(QStringLiteral(EVMC_BINARY_DIR "/app/evmc_de.qm")));
    QCoreApplication::installTranslator(&de);
    for (const QString& path : all) {
        EXPECT_NE(builtInTitle(path), english[path]) << path.toStdString() << " stays English in German";
        EXPECT_FALSE(builtInDescription(path).isEmpty());
    }
    QCoreApplication::removeTranslator(&de);
}
