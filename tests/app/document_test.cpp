#include "evmc/model/document.h"

#include "test_support.h"

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::app;

namespace {

Project twoCubes()
{
    Project p;
    core::Cube a, b;
    a.id = 1;
    b.id = 2;
    b.cell = {1, 0, 0};
    p.configuration.add(a);
    p.configuration.add(b);
    p.script.cubes = p.configuration.cubes();
    core::ScriptStep s;
    s.request = {2, core::Axis::Z, core::Direction::CCW, 0};
    p.script.steps.push_back(s);
    return p;
}

} // namespace

TEST(Document, EditsAreUndoneAndRedone)
{
    Document doc;
    doc.reset(twoCubes(), QString());
    const core::Lattice start = doc.lattice();
    EXPECT_FALSE(doc.isModified());

    EXPECT_EQ(doc.addCube({2, 0, 0}), QString());
    EXPECT_EQ(doc.lattice().size(), 3u);
    EXPECT_TRUE(doc.isModified());
    EXPECT_NE(doc.addCube({2, 0, 0}), QString()) << "an occupied cell takes no second cube";
    EXPECT_NE(doc.addCube({5, 5, 5}), QString()) << "a cube must touch the structure";

    EXPECT_NE(doc.removeCubes({2}), QString()) << "removing the middle cube would split the structure";
    EXPECT_EQ(doc.removeCubes({3}), QString());
    EXPECT_EQ(doc.moveCubes({2}, {0, 1, 0}), QString("the moved cubes would not be face-connected to the rest"));
    EXPECT_EQ(doc.moveCubes({1, 2}, {0, 0, 3}), QString());
    EXPECT_EQ(doc.lattice().find(1)->cell, (core::Vec3i{0, 0, 3}));

    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    EXPECT_EQ(doc.lattice(), start);
    EXPECT_FALSE(doc.isModified());
    doc.undoStack()->redo();
    EXPECT_EQ(doc.lattice().size(), 3u);
}

TEST(Document, RecordingInsertsAfterTheCurrentStepAndUndoBringsItBack)
{
    Document doc;
    Project p = twoCubes();
    p.script.steps.clear();
    doc.reset(p, QString());
    const core::Resolution r = doc.recordManeuver({2, core::Axis::Z, core::Direction::CCW, 0});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.maneuver->kind, core::ManeuverKind::Pivot);
    EXPECT_EQ(doc.lattice().find(2)->cell, (core::Vec3i{0, 1, 0}));
    EXPECT_EQ(doc.currentStep(), 1);
    EXPECT_EQ(doc.stepCount(), 1);
    EXPECT_EQ(doc.undoStack()->text(0), QStringLiteral("Append pivot of cube 2"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.lattice().find(2)->cell, (core::Vec3i{1, 0, 0}));
    EXPECT_EQ(doc.currentStep(), 0);
    EXPECT_EQ(doc.stepCount(), 0);
    doc.undoStack()->redo();
    doc.setCurrentStep(0);
    EXPECT_EQ(doc.lattice(), doc.script().initialLattice());
    EXPECT_EQ(doc.undoStack()->count(), 1) << "navigation is not an edit";
}

TEST(Document, RefusedManeuverChangesNothing)
{
    Document doc;
    doc.reset(twoCubes(), QString());
    const core::Resolution r = doc.recordManeuver({2, core::Axis::X, core::Direction::CCW, 0});
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(doc.undoStack()->canUndo());
    EXPECT_FALSE(doc.isModified());
}
