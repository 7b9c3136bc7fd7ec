#include "evmc/model/project.h"

#include "test_support.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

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
    for (const QString& path : builtInScripts() + builtInShapes()) EXPECT_TRUE(loadProjectOrScript(path).ok()) << path.toStdString();
}
