// The document's point editing: undo commands, states, the step-through workflow, open and save with
// re-matching. No GL, no window.
#include "document/document.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace fdp {
namespace {

constexpr FeaturePointId k2_1{2, 1};
constexpr FeaturePointId k2_2{2, 2};
constexpr FeaturePointId k8_3{8, 3};

// Two surfaces: "Skin" with a 4x4 grid of vertices, "Tongue" with three.
std::shared_ptr<LoadedModel> gridModel(float shift = 0.0f)
{
    auto model = std::make_shared<LoadedModel>();
    model->path = "/tmp/grid.wrl";
    vrml::Surface skin;
    skin.name = "Skin";
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            skin.positions.push_back({float(x) + shift, float(y), 0.0f});
    vrml::Surface tongue;
    tongue.name = "Tongue";
    tongue.positions = {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}};
    model->scene.surfaces = {skin, tongue};
    return model;
}

struct DocumentPoints : ::testing::Test {
    DocumentPoints() { document.setModel(gridModel()); }
    Document document;
};

TEST_F(DocumentPoints, ANewModelStartsEmptyAtTheFirstPoint)
{
    EXPECT_TRUE(document.points().points.empty());
    EXPECT_EQ(document.currentPoint(), k2_1);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(document.pointState(k2_1), PointState::Undefined);
    EXPECT_EQ(document.requiredCount(), 84);
    EXPECT_EQ(document.requiredDefinedCount(), 0);
}

TEST_F(DocumentPoints, DefineUndoRedo)
{
    QSignalSpy changed(&document, &Document::pointChanged);
    QSignalSpy modified(&document, &Document::modifiedChanged);
    document.definePoint(k8_3, {0, 5});
    ASSERT_NE(document.point(k8_3), nullptr);
    EXPECT_EQ(document.point(k8_3)->surface, 0);
    EXPECT_EQ(document.point(k8_3)->vertex, 5);
    EXPECT_EQ(document.point(k8_3)->position, (Position{1, 1, 0}));
    EXPECT_EQ(document.pointState(k8_3), PointState::Changed);
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(modified.count(), 1);
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Define 8.3 on 0.5"));

    document.undoStack()->undo();
    EXPECT_EQ(document.point(k8_3), nullptr);
    EXPECT_FALSE(document.isModified()) << "undoing back to the saved state is not a change";
    EXPECT_EQ(changed.count(), 2);
    EXPECT_EQ(modified.count(), 2);

    document.undoStack()->redo();
    ASSERT_NE(document.point(k8_3), nullptr);
    EXPECT_EQ(document.point(k8_3)->vertex, 5);
    EXPECT_EQ(document.currentPoint(), k8_3) << "undo and redo show the point they touched";
}

TEST_F(DocumentPoints, RedefineAndClearAreCommandsToo)
{
    document.definePoint(k2_1, {0, 1});
    document.definePoint(k2_1, {1, 2});
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Move 2.1 to 1.2"));
    document.clearPoint(k2_1);
    EXPECT_EQ(document.point(k2_1), nullptr);
    EXPECT_EQ(document.undoStack()->count(), 3);
    document.undoStack()->undo();
    ASSERT_NE(document.point(k2_1), nullptr);
    EXPECT_EQ(document.point(k2_1)->surface, 1);
    document.undoStack()->undo();
    EXPECT_EQ(document.point(k2_1)->surface, 0);
}

TEST_F(DocumentPoints, EditsThatChangeNothingAreNotPushed)
{
    document.clearPoint(k2_1);              // undefined already
    document.definePoint(k2_1, {0, 99});    // no such vertex
    document.definePoint(k2_1, {7, 0});     // no such surface
    document.definePoint({13, 1}, {0, 0});  // no such point
    EXPECT_EQ(document.undoStack()->count(), 0);
    document.definePoint(k2_1, {0, 1});
    document.definePoint(k2_1, {0, 1});
    EXPECT_EQ(document.undoStack()->count(), 1);
}

TEST_F(DocumentPoints, ABatchOfDefinitionsIsOneUndoStep)
{
    document.definePoint(k2_1, {0, 1});
    const FeaturePoint movedFrom = *document.point(k2_1);
    QSignalSpy changed(&document, &Document::pointChanged);
    // 2.1 moves, 2.2 and 8.3 are new; a vertex the model lacks and a point already there change nothing.
    EXPECT_TRUE(document.definePoints({{k2_1, {1, 2}}, {k2_2, {0, 3}}, {k8_3, {0, 99}}, {k8_3, {0, 5}}},
                                      QStringLiteral("Accept 3 suggestions")));
    EXPECT_EQ(document.undoStack()->count(), 2) << "one push for the whole batch";
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Accept 3 suggestions"));
    EXPECT_EQ(changed.count(), 3);
    EXPECT_EQ(document.point(k2_1)->surface, 1);
    EXPECT_EQ(document.point(k2_2)->vertex, 3);
    EXPECT_EQ(document.point(k8_3)->vertex, 5);
    EXPECT_EQ(document.currentPoint(), k8_3) << "the last point defined is current";

    document.undoStack()->undo();
    ASSERT_NE(document.point(k2_1), nullptr);
    EXPECT_EQ(*document.point(k2_1), movedFrom) << "undo puts a moved point back where it was";
    EXPECT_EQ(document.point(k2_2), nullptr);
    EXPECT_EQ(document.point(k8_3), nullptr);
    EXPECT_EQ(document.points().points.size(), 1u);
    EXPECT_EQ(document.currentPoint(), k2_1) << "the first point of the batch is current after the undo";

    document.undoStack()->redo();
    EXPECT_EQ(document.point(k2_1)->surface, 1);
    EXPECT_EQ(document.point(k2_1)->vertex, 2);
    EXPECT_EQ(document.point(k2_2)->vertex, 3);
    EXPECT_EQ(document.point(k8_3)->vertex, 5);
    EXPECT_EQ(document.points().points.size(), 3u);
    EXPECT_EQ(document.undoStack()->count(), 2);

    document.undoStack()->undo();
    document.undoStack()->undo();
    EXPECT_TRUE(document.points().points.empty());
    EXPECT_FALSE(document.isModified());
}

TEST_F(DocumentPoints, ABatchThatChangesNothingIsNotPushed)
{
    document.definePoint(k2_1, {0, 1});
    EXPECT_FALSE(document.definePoints({}, QStringLiteral("nothing")));
    EXPECT_FALSE(document.definePoints({{k2_1, {0, 1}}, {k2_2, {7, 0}}, {{13, 1}, {0, 0}}}, QStringLiteral("same")));
    EXPECT_EQ(document.undoStack()->count(), 1);
}

TEST_F(DocumentPoints, ALaterDefinitionOfTheSamePointInABatchWinsAndUndoGoesBackToTheStart)
{
    ASSERT_TRUE(document.definePoints({{k2_1, {0, 1}}, {k2_1, {0, 2}}}, QStringLiteral("twice")));
    EXPECT_EQ(document.point(k2_1)->vertex, 2);
    document.undoStack()->undo();
    EXPECT_EQ(document.point(k2_1), nullptr);
    document.undoStack()->redo();
    EXPECT_EQ(document.point(k2_1)->vertex, 2);
}

TEST_F(DocumentPoints, AcceptDefinesTheCurrentPointAndMovesToTheNextOpenOne)
{
    document.definePoint(k2_2, {0, 3});  // already defined: skipped by the step
    document.setCurrentPoint(k2_1);
    QSignalSpy candidate(&document, &Document::candidateChanged);
    EXPECT_FALSE(document.acceptCandidate()) << "nothing picked yet";
    document.setCandidate({0, 7});
    EXPECT_EQ(candidate.count(), 1);
    EXPECT_TRUE(document.acceptCandidate());
    EXPECT_EQ(document.point(k2_1)->vertex, 7);
    EXPECT_FALSE(document.candidate());
    EXPECT_EQ(document.currentPoint(), (FeaturePointId{2, 3}));

    document.undoStack()->undo();
    EXPECT_EQ(document.point(k2_1), nullptr);
    EXPECT_EQ(document.currentPoint(), k2_1) << "undo of an accept goes back to the point";
}

TEST_F(DocumentPoints, ChangingTheCurrentPointDropsTheCandidate)
{
    document.setCandidate({0, 2});
    ASSERT_TRUE(document.candidate());
    document.goToNext();
    EXPECT_EQ(document.currentPoint(), k2_2);
    EXPECT_FALSE(document.candidate());
    document.setCandidate({0, 99});
    EXPECT_FALSE(document.candidate()) << "a vertex the model does not have is no candidate";
}

TEST_F(DocumentPoints, StepOrderWrapsAndKeepsTheArtistsOrder)
{
    document.goToPrevious();
    EXPECT_EQ(document.currentPoint(), (FeaturePointId{11, 6})) << "previous from the first wraps to the last";
    document.goToNext();
    EXPECT_EQ(document.currentPoint(), k2_1);

    QSignalSpy orderChanged(&document, &Document::stepOrderChanged);
    document.setStepOrder({{8, 3}, {8, 4}, {99, 1}, {8, 3}, {2, 1}});
    EXPECT_EQ(orderChanged.count(), 1);
    ASSERT_EQ(document.stepOrder().size(), 84u) << "unknown and repeated ids dropped, missing ones appended";
    EXPECT_EQ(document.stepOrder()[0], k8_3);
    EXPECT_EQ(document.stepOrder()[1], (FeaturePointId{8, 4}));
    EXPECT_EQ(document.stepOrder()[2], k2_1);
    EXPECT_EQ(document.stepOrder()[3], k2_2);
    document.setCurrentPoint(k8_3);
    document.goToNext();
    EXPECT_EQ(document.currentPoint(), (FeaturePointId{8, 4}));
}

TEST_F(DocumentPoints, NextOpenPointFollowsTheProfile)
{
    PointProfile profile;
    profile.name = "two";
    profile.required = {k2_1, k8_3};
    document.setProfile(profile);
    EXPECT_EQ(document.requiredCount(), 2);
    EXPECT_EQ(document.nextOpenPoint(), k8_3);
    document.definePoint(k8_3, {0, 0});
    EXPECT_EQ(document.currentPoint(), k8_3) << "an edit shows the point it changed";
    EXPECT_EQ(document.nextOpenPoint(), k2_1);
    document.definePoint(k2_1, {0, 1});
    EXPECT_FALSE(document.nextOpenPoint()) << "both required points defined: nothing is open";
    EXPECT_EQ(document.requiredDefinedCount(), 2);
}

TEST_F(DocumentPoints, PointAtFindsTheVertexOwner)
{
    document.definePoint(k8_3, {0, 4});
    EXPECT_EQ(document.pointAt({0, 4}), k8_3);
    EXPECT_FALSE(document.pointAt({0, 5}));
}

TEST(DocumentPaths, DefaultPointsPathIsBesideTheModel)
{
    EXPECT_EQ(Document::defaultPointsPath("/a/face.wrl"), QStringLiteral("/a/face.fdp"));
    EXPECT_EQ(Document::defaultPointsPath("/a/face.wrl.gz"), QStringLiteral("/a/face.fdp"));
    EXPECT_EQ(Document::defaultPointsPath("/a/FACE.WRZ"), QStringLiteral("/a/FACE.fdp"));
    EXPECT_EQ(Document::defaultPointsPath("/a/b.c/face"), QStringLiteral("/a/b.c/face.fdp"));
    EXPECT_EQ(Document::defaultPointsPath(""), QString());
}

struct DocumentFiles : DocumentPoints {
    QTemporaryDir dir;
    QString file(const char* name) const { return dir.filePath(QLatin1String(name)); }
};

TEST_F(DocumentFiles, SaveMakesTheStateCleanAndReopenFindsThePoints)
{
    document.definePoint(k8_3, {0, 5});
    document.definePoint(k2_1, {1, 2});
    QString error;
    ASSERT_TRUE(document.savePoints(file("a.fdp"), &error)) << error.toStdString();
    EXPECT_FALSE(document.isModified());
    EXPECT_TRUE(document.undoStack()->isClean());
    EXPECT_EQ(document.pointState(k8_3), PointState::Defined);
    EXPECT_EQ(document.pointsPath(), file("a.fdp"));

    Document reopened;
    reopened.setModel(gridModel());
    ASSERT_TRUE(reopened.openPoints(file("a.fdp"), &error)) << error.toStdString();
    EXPECT_FALSE(reopened.isModified());
    EXPECT_FALSE(reopened.lastRematch().anyChanged());
    ASSERT_NE(reopened.point(k2_1), nullptr);
    EXPECT_EQ(reopened.point(k2_1)->surface, 1);
    EXPECT_EQ(reopened.point(k2_1)->vertex, 2);
    EXPECT_EQ(reopened.pointState(k8_3), PointState::Defined);
}

TEST_F(DocumentFiles, AFailedSaveChangesNothing)
{
    document.definePoint(k8_3, {0, 5});
    QString error;
    EXPECT_FALSE(document.savePoints(file("missing-folder/a.fdp"), &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.pointState(k8_3), PointState::Changed);
    EXPECT_TRUE(document.pointsPath().isEmpty());
}

TEST_F(DocumentFiles, OpenAgainstAMovedModelShowsWhatRematchingChanged)
{
    document.definePoint(k8_3, {0, 5});
    document.definePoint(k2_1, {1, 2});
    QString error;
    ASSERT_TRUE(document.savePoints(file("a.fdp"), &error));

    // The skin moved by a tenth: same vertex count, so 8.3 keeps its index and takes the new position; the
    // tongue did not move.
    Document reopened;
    reopened.setModel(gridModel(0.1f));
    ASSERT_TRUE(reopened.openPoints(file("a.fdp"), &error)) << error.toStdString();
    EXPECT_TRUE(reopened.isModified());
    EXPECT_EQ(reopened.pointState(k8_3), PointState::Changed);
    EXPECT_EQ(reopened.pointState(k2_1), PointState::Defined);
    EXPECT_FLOAT_EQ(reopened.point(k8_3)->position.x, 1.1f);
    EXPECT_EQ(reopened.lastRematch().count(MatchOutcome::PositionUpdated), 1);
}

TEST_F(DocumentFiles, AFlaggedPointNeedsAttentionAndBecomesCurrent)
{
    std::ofstream(file("b.fdp").toStdString()) << "1.0 test 0 0 0 0 0 0\n"
                                                  "    2.1 0.0 0.0 -1.0 1.0\n"
                                                  "    8.3 40.0 40.0 40.0 0.99\n";
    QString error;
    ASSERT_TRUE(document.openPoints(file("b.fdp"), &error)) << error.toStdString();
    EXPECT_EQ(document.pointState(k8_3), PointState::NeedsAttention);
    EXPECT_EQ(document.currentPoint(), k8_3);
    EXPECT_TRUE(document.lastRematch().anyFlagged());
    EXPECT_EQ(document.requiredDefinedCount(), 1);
    EXPECT_EQ(document.nextOpenPoint().value_or(FeaturePointId{}), (FeaturePointId{8, 4}));

    document.definePoint(k8_3, {0, 6});
    EXPECT_EQ(document.pointState(k8_3), PointState::Changed);
    document.undoStack()->undo();
    EXPECT_EQ(document.pointState(k8_3), PointState::NeedsAttention);
}

TEST_F(DocumentFiles, AnUnreadableFileChangesNothing)
{
    document.definePoint(k8_3, {0, 5});
    QString error;
    EXPECT_FALSE(document.openPoints(file("none.fdp"), &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_NE(document.point(k8_3), nullptr);
    EXPECT_EQ(document.undoStack()->count(), 1);
}

TEST_F(DocumentFiles, DroppedLinesMakeTheOpenedFileModified)
{
    std::ofstream(file("c.fdp").toStdString()) << "1.0 test 0 0 0 0 0 0\n"
                                                  "    2.1 0.0 0.0 -1.0 1.0\n"
                                                  "    8.3 zero 0.0 0.0 0.0\n";
    QString error;
    ASSERT_TRUE(document.openPoints(file("c.fdp"), &error));
    EXPECT_TRUE(document.isModified()) << "saving would lose the damaged line: the user must be asked";
    EXPECT_FALSE(document.lastReadDiagnostics().empty());
}

}  // namespace
}  // namespace fdp
