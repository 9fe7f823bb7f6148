// Live reload below the window: the watcher that tells a finished export from one under way, the document's
// reload that re-matches the points as one undo step, and the reloader that ties them to real files. No GL.
#include "document/document.h"
#include "document/model_loader.h"
#include "document/model_reloader.h"
#include "document/model_watcher.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <string>

namespace fdp {
namespace {

constexpr FeaturePointId k2_1{2, 1};
constexpr FeaturePointId k8_3{8, 3};
constexpr FeaturePointId k8_4{8, 4};

void writeFile(const QString& path, const std::string& text)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    ASSERT_EQ(f.write(text.data(), qint64(text.size())), qint64(text.size()));
}

// A VRML97 face stand-in: "Skin", a 4x4 grid, after `extra` vertices put in front of it (as a re-modelled
// face gains vertices), then "Tongue", three vertices.
std::string gridVrml(int extra = 0, float moveX = 0.0f)
{
    std::string points;
    for (int i = 0; i < extra; ++i)
        points += "9 9 " + std::to_string(i) + ", ";
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            points += std::to_string(float(x) + moveX) + " " + std::to_string(y) + " 0, ";
    std::string faces;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            const int a = extra + y * 4 + x;
            faces += std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 5) + " " +
                     std::to_string(a + 4) + " -1 ";
        }
    return "#VRML V2.0 utf8\n"
           "DEF Skin Shape { geometry IndexedFaceSet { coord Coordinate { point [ " +
           points + " ] } coordIndex [ " + faces +
           " ] } }\n"
           "DEF Tongue Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 -1, 1 0 -1, 0 1 -1 ] } "
           "coordIndex [ 0 1 2 -1 ] } }\n";
}

std::shared_ptr<LoadedModel> load(const QString& path)
{
    QString error;
    std::shared_ptr<LoadedModel> model = ModelLoader::loadNow(path, &error);
    EXPECT_TRUE(model) << error.toStdString();
    return model;
}

struct DocumentReload : ::testing::Test {
    DocumentReload()
    {
        writeFile(path, gridVrml());
        document.setModel(load(path));
    }
    QTemporaryDir dir;
    QString path = dir.filePath("face.wrl");
    Document document;
};

TEST_F(DocumentReload, PointsFollowTheirVerticesAndOneUndoGivesThemBack)
{
    document.definePoint(k8_3, {0, 5});   // (1, 1, 0)
    document.definePoint(k8_4, {0, 10});  // (2, 2, 0)
    document.definePoint(k2_1, {1, 2});   // the tongue, untouched by the re-modelling
    document.setCurrentPoint(k8_4);
    const FdpFile before = document.points();

    writeFile(path, gridVrml(3));
    const RematchReport report = document.reloadModel(load(path));

    EXPECT_EQ(report.count(MatchOutcome::Reindexed), 2);
    EXPECT_EQ(report.count(MatchOutcome::Kept), 1);
    EXPECT_EQ(document.point(k8_3)->vertex, 8);
    EXPECT_EQ(document.point(k8_4)->vertex, 13);
    EXPECT_EQ(document.point(k2_1)->vertex, 2);
    EXPECT_EQ(document.model()->scene.surfaces[0].positions.size(), 19u) << "the new model is the document's";
    EXPECT_EQ(document.currentPoint(), k8_4) << "the artist stays where they were";
    EXPECT_EQ(document.undoStack()->count(), 1) << "the edits before it numbered the old model's vertices";
    EXPECT_EQ(document.undoStack()->undoText(), QStringLiteral("Re-match points to the reloaded model"));
    EXPECT_TRUE(document.isModified());

    document.undoStack()->undo();
    EXPECT_TRUE(document.points().samePoints(before)) << "the points as they were before the reload";
    EXPECT_EQ(document.model()->scene.surfaces[0].positions.size(), 19u) << "the model stays what is on disk";
    document.undoStack()->redo();
    EXPECT_EQ(document.point(k8_3)->vertex, 8);
}

TEST_F(DocumentReload, AnUnchangedReexportIsNoEdit)
{
    document.definePoint(k8_3, {0, 5});
    QString error;
    ASSERT_TRUE(document.savePoints(dir.filePath("face.fdp"), &error)) << error.toStdString();
    QSignalSpy reset(&document, &Document::pointsReset);

    const RematchReport report = document.reloadModel(load(path));
    EXPECT_FALSE(report.anyChanged());
    EXPECT_EQ(document.undoStack()->count(), 0);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(document.pointsPath(), dir.filePath("face.fdp")) << "the points file stays";
    EXPECT_EQ(reset.count(), 1) << "views still refresh against the new model";
}

TEST_F(DocumentReload, MovedVertexIsFollowedAndAVanishedOneFlagged)
{
    document.definePoint(k8_3, {0, 5});
    document.definePoint(k8_4, {1, 2});
    // Same layout, skin moved by a little: the position is updated. The tongue is re-modelled (a vertex more, the
    // third one elsewhere): the point on it is flagged, not moved to whatever vertex now has its number.
    std::string text = gridVrml(0, 0.01f);
    const std::string tongue = "0 0 -1, 1 0 -1, 0 1 -1";
    text.replace(text.find(tongue), tongue.size(), "0 0 -1, 1 0 -1, 0.5 0 -1, 0.2 0.2 -1");
    writeFile(path, text);
    const RematchReport report = document.reloadModel(load(path));
    EXPECT_EQ(report.count(MatchOutcome::PositionUpdated), 1);
    EXPECT_EQ(report.count(MatchOutcome::NeedsRepositioning), 1);
    EXPECT_EQ(document.pointState(k8_4), PointState::NeedsAttention);
    EXPECT_EQ(document.currentPoint(), k8_4) << "the flagged point is the one to look at";
    EXPECT_NEAR(document.point(k8_3)->position.x, 1.01f, 1e-5f);
}

TEST_F(DocumentReload, HiddenSurfacesAreKeptByName)
{
    document.setSurfaceHidden(1, true);
    // The re-export writes the tongue first.
    std::string text = gridVrml();
    const std::size_t tongue = text.find("DEF Tongue");
    text = "#VRML V2.0 utf8\n" + text.substr(tongue) + text.substr(16, tongue - 16);
    writeFile(path, text);
    QSignalSpy replaced(&document, &Document::sceneReplaced);
    bool reloadingDuringSignal = false;
    QObject::connect(&document, &Document::sceneReplaced, &document,
                     [&] { reloadingDuringSignal = document.isReloading(); });
    document.reloadModel(load(path));
    ASSERT_EQ(document.model()->scene.surfaces[0].name, "Tongue");
    EXPECT_TRUE(document.isSurfaceHidden(0));
    EXPECT_FALSE(document.isSurfaceHidden(1));
    EXPECT_EQ(replaced.count(), 1);
    EXPECT_TRUE(reloadingDuringSignal) << "views keep their camera";
    EXPECT_FALSE(document.isReloading());
}

// --- the watcher -----------------------------------------------------------------------------------------

struct Watcher : ::testing::Test {
    Watcher()
    {
        writeFile(path, "one");
        watcher.setSettleTime(150);
        watcher.watch({stampFile(path.toStdString())});
    }
    QTemporaryDir dir;
    QString path = dir.filePath("face.wrl");
    ModelWatcher watcher;
    QSignalSpy changed{&watcher, &ModelWatcher::changed};
};

TEST_F(Watcher, InPlaceRewriteIsSeenOnce)
{
    QTest::qWait(20);
    writeFile(path, "two, longer");
    ASSERT_TRUE(changed.wait(3000));
    EXPECT_EQ(changed.front().at(0).toStringList(), QStringList{QFileInfo(path).absoluteFilePath()});
    watcher.setBaseline({stampFile(path.toStdString())});  // taken as read, as the reloader does
    QTest::qWait(2500);                                    // past the slow poll
    EXPECT_EQ(changed.count(), 1) << "one notice for one change";
}

TEST_F(Watcher, RenameOverIsSeen)
{
    writeFile(dir.filePath("face.wrl.tmp"), "renamed in");
    ASSERT_TRUE(QFile::remove(path));
    ASSERT_TRUE(QFile::rename(dir.filePath("face.wrl.tmp"), path));
    ASSERT_TRUE(changed.wait(3000));
    // And the renamed-in file is watched in turn.
    watcher.setBaseline({stampFile(path.toStdString())});
    writeFile(path, "and again");
    EXPECT_TRUE(changed.wait(3000));
}

TEST_F(Watcher, ABurstOfWritesIsSeenAfterTheLast)
{
    watcher.setSettleTime(400);  // well above the gaps, even on a loaded machine
    QElapsedTimer clock;
    clock.start();
    qint64 lastWrite = 0;
    for (int i = 0; i < 6; ++i) {
        writeFile(path, std::string(std::size_t(100 * (i + 1)), 'x'));
        lastWrite = clock.elapsed();
        QTest::qWait(60);  // shorter than the settle time
    }
    ASSERT_TRUE(changed.wait(3000));
    EXPECT_EQ(changed.count(), 1);
    EXPECT_GE(clock.elapsed() - lastWrite, 390) << "it waited for the file to stop changing";
}

TEST_F(Watcher, OtherFilesInTheFolderAndDisabledWatchStartNothing)
{
    writeFile(dir.filePath("face.fdp"), "points saved beside the model");
    EXPECT_FALSE(changed.wait(700));
    watcher.setEnabled(false);
    writeFile(path, "changed while off");
    EXPECT_FALSE(changed.wait(700));
    watcher.setEnabled(true);
    EXPECT_TRUE(changed.wait(3000)) << "turning it on again sees what changed meanwhile";
}

TEST_F(Watcher, ADeletedModelIsSaidOnceAndItsReturnSeen)
{
    watcher.setMissingTime(300);
    QSignalSpy missing(&watcher, &ModelWatcher::missing);
    ASSERT_TRUE(QFile::remove(path));
    ASSERT_TRUE(missing.wait(3000));
    EXPECT_EQ(missing.front().at(0).toString(), QFileInfo(path).absoluteFilePath());
    QTest::qWait(2600);  // past the slow poll
    EXPECT_EQ(missing.count(), 1) << "said once, not at every poll";
    EXPECT_EQ(changed.count(), 0);
    writeFile(path, "back again");
    EXPECT_TRUE(changed.wait(4000));
}

// --- the reloader, on real files -------------------------------------------------------------------------

struct Reloader : DocumentReload {
    Reloader() { reloader.watcher()->setSettleTime(150); }
    ModelReloader reloader{&document};
    QSignalSpy reloaded{&reloader, &ModelReloader::reloaded};
    QSignalSpy failed{&reloader, &ModelReloader::reloadFailed};
};

TEST_F(Reloader, ARewrittenModelIsReadAgainAndThePointsRematched)
{
    document.definePoint(k8_3, {0, 5});
    writeFile(path, gridVrml(2));
    ASSERT_TRUE(reloaded.wait(5000));
    EXPECT_EQ(document.point(k8_3)->vertex, 7);
    const RematchReport report = reloaded.front().at(1).value<RematchReport>();
    EXPECT_EQ(report.count(MatchOutcome::Reindexed), 1);
    EXPECT_EQ(failed.count(), 0);
}

TEST_F(Reloader, AHalfWrittenFileKeepsTheModelAndIsTriedAgain)
{
    document.definePoint(k8_3, {0, 5});
    const std::string whole = gridVrml(1);
    writeFile(path, whole.substr(0, whole.size() / 2));
    ASSERT_TRUE(failed.wait(5000));
    EXPECT_TRUE(failed.front().at(1).toString().contains("face.wrl:")) << "the reader's error with its place";
    EXPECT_EQ(document.model()->scene.surfaces[0].positions.size(), 16u) << "the model read before stays";
    EXPECT_EQ(document.point(k8_3)->vertex, 5);
    QTest::qWait(2500);  // past the slow poll: a file that stays broken is not read again and again
    EXPECT_EQ(failed.count(), 1);

    writeFile(path, whole);
    ASSERT_TRUE(reloaded.wait(5000));
    EXPECT_EQ(document.point(k8_3)->vertex, 6);
}

TEST_F(Reloader, OpeningAnotherModelRetargetsTheWatch)
{
    const QString other = dir.filePath("other.wrl");
    writeFile(other, gridVrml());
    document.setModel(load(other));
    writeFile(path, gridVrml(1));
    EXPECT_FALSE(reloaded.wait(1000)) << "the old model's file is no longer watched";
    writeFile(other, gridVrml(1));
    EXPECT_TRUE(reloaded.wait(5000));
}

TEST_F(Reloader, InlineFilesAreWatchedToo)
{
    writeFile(dir.filePath("tongue.wrl"),
              "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { "
              "point [ 0 0 -1, 1 0 -1, 0 1 -1 ] } coordIndex [ 0 1 2 -1 ] } }\n");
    writeFile(path, gridVrml().substr(0, gridVrml().find("DEF Tongue")) + "Inline { url \"tongue.wrl\" }\n");
    document.setModel(load(path));
    ASSERT_EQ(document.surfaceCount(), 2);
    writeFile(dir.filePath("tongue.wrl"),
              "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { "
              "point [ 0 0 -1, 1 0 -1, 0 1 -1, 1 1 -1 ] } coordIndex [ 0 1 2 -1 ] } }\n");
    ASSERT_TRUE(reloaded.wait(5000));
    EXPECT_EQ(document.model()->scene.surfaces[1].positions.size(), 4u);
}

}  // namespace
}  // namespace fdp
