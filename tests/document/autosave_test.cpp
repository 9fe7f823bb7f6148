// Autosave and recovery without a window: when the recovery file is written and removed, what it holds, which
// files count as orphans (their editor died) and how Document::restorePoints puts recovered points back.
#include "document/autosave.h"
#include "document/document.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

namespace fdp {
namespace {

constexpr FeaturePointId k2_1{2, 1};
constexpr FeaturePointId k8_3{8, 3};
constexpr FeaturePointId k9_3{9, 3};

std::shared_ptr<LoadedModel> gridModel(const QString& path)
{
    auto model = std::make_shared<LoadedModel>();
    model->path = path.toStdString();
    vrml::Surface skin;
    skin.name = "Skin";
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            skin.positions.push_back({float(x) * 0.1f, float(y) / 3.0f, 0.0f});
    model->scene.surfaces = {skin};
    return model;
}

LipVertex lip(int vertex, float x) { return {{x, 0.5f, 0.25f}, 0, vertex, true}; }

struct AutosaveTest : ::testing::Test {
    AutosaveTest() : recoveryDir(temp.filePath("recovery"))
    {
        document.setModel(gridModel(temp.filePath("face.wrl")));
        autosave = new Autosave(&document, recoveryDir);
        autosave->setDelay(30);
    }

    bool recoveryExists() const { return QFileInfo::exists(autosave->filePath()); }
    // Waits for the next write.
    bool waitForSave()
    {
        QSignalSpy saved(autosave, &Autosave::saved);
        return saved.wait(3000);
    }

    QTemporaryDir temp;
    QString recoveryDir;
    Document document;
    Autosave* autosave = nullptr;  // a child of the document
};

TEST_F(AutosaveTest, AnEditIsWrittenSoonAfterAndReadsBackWhole)
{
    ASSERT_TRUE(autosave->isActive()) << autosave->lastError().toStdString();
    EXPECT_EQ(document.findChild<Autosave*>(), autosave) << "found through the document";
    EXPECT_FALSE(recoveryExists()) << "nothing to recover before an edit";
    document.definePoint(k8_3, {0, 5});
    document.definePoint(k9_3, {0, 6});
    document.setCurrentPoint(k2_1);
    EXPECT_FALSE(recoveryExists()) << "written after the delay, not on every click";
    ASSERT_TRUE(waitForSave());
    ASSERT_TRUE(recoveryExists());
    EXPECT_TRUE(autosave->filePath().startsWith(recoveryDir));

    QString error;
    const std::optional<Recovery> r = readRecovery(autosave->filePath(), &error);
    ASSERT_TRUE(r) << error.toStdString();
    EXPECT_EQ(r->modelPath, temp.filePath("face.wrl"));
    EXPECT_TRUE(r->pointsPath.isEmpty());
    EXPECT_EQ(r->current, k2_1);
    EXPECT_LE(qAbs(r->time.secsTo(QDateTime::currentDateTimeUtc())), 60);
    ASSERT_EQ(r->points.points.size(), 2u);
    EXPECT_EQ(*r->points.find(k8_3), *document.point(k8_3)) << "positions read back bit for bit";
    EXPECT_EQ(*r->points.find(k9_3), *document.point(k9_3));
}

TEST_F(AutosaveTest, LipListsAndThePointsPathAreKept)
{
    FdpFile points;
    points.points = {{8, 3, {0.1f, 1.0f / 3.0f, 0.0f}, 0, 5}};
    points.upperLip = {lip(1, 0.1f), lip(2, 0.2f)};
    points.lowerLip = {lip(9, 0.3f)};
    points.lowerLip.back().hasPosition = false;
    ASSERT_TRUE(document.restorePoints(points, temp.filePath("face.fdp")));
    ASSERT_TRUE(waitForSave());
    const std::optional<Recovery> r = readRecovery(autosave->filePath());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->pointsPath, temp.filePath("face.fdp"));
    EXPECT_EQ(r->points.upperLip, points.upperLip);
    EXPECT_EQ(r->points.lowerLip.size(), 1u);
    EXPECT_EQ(r->points.lowerLip[0].vertex, 9);
}

TEST_F(AutosaveTest, ALipAssignmentAfterTheFirstEditIsWrittenToo)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(waitForSave());
    // A lip assignment changes only the lists (the document was modified already): it must still be saved.
    emit document.lipListsChanged();
    EXPECT_TRUE(waitForSave()) << "lip edits reschedule the autosave";
}

TEST_F(AutosaveTest, ABurstOfEditsIsWrittenOnce)
{
    autosave->setDelay(200);
    QSignalSpy saved(autosave, &Autosave::saved);
    for (int v = 0; v < 5; ++v)
        document.definePoint(k8_3, {0, v});
    ASSERT_TRUE(saved.wait(3000));
    QTest::qWait(300);
    EXPECT_EQ(saved.count(), 1);
    EXPECT_EQ(readRecovery(autosave->filePath())->points.find(k8_3)->vertex, 4) << "the last state is written";
}

TEST_F(AutosaveTest, UndoingBackToTheSavedStateRemovesIt)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(waitForSave());
    document.undoStack()->undo();
    EXPECT_FALSE(recoveryExists()) << "removed at once: nothing is left to recover";
    QTest::qWait(100);
    EXPECT_FALSE(recoveryExists());
}

TEST_F(AutosaveTest, SavingRemovesIt)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(autosave->saveNow());
    ASSERT_TRUE(recoveryExists());
    QString error;
    ASSERT_TRUE(document.savePoints(temp.filePath("face.fdp"), &error)) << error.toStdString();
    EXPECT_FALSE(recoveryExists());
}

TEST_F(AutosaveTest, OpeningAnotherModelRemovesIt)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(autosave->saveNow());
    document.setModel(gridModel(temp.filePath("other.wrl")));
    EXPECT_FALSE(recoveryExists());
}

TEST_F(AutosaveTest, DiscardRemovesItAndCancelsThePendingWrite)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(autosave->saveNow());
    document.definePoint(k9_3, {0, 6});  // pending
    autosave->discard();
    EXPECT_FALSE(recoveryExists());
    QTest::qWait(100);
    EXPECT_FALSE(recoveryExists()) << "the pending write was cancelled";
}

TEST_F(AutosaveTest, ACleanExitRemovesIt)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(autosave->saveNow());
    const QString path = autosave->filePath();
    delete autosave;
    EXPECT_FALSE(QFileInfo::exists(path));
    EXPECT_TRUE(QDir(recoveryDir).entryList(QDir::Files).isEmpty()) << "the lock file goes too";
}

TEST_F(AutosaveTest, ALiveEditorsFileIsNoOrphan)
{
    document.definePoint(k8_3, {0, 5});
    ASSERT_TRUE(autosave->saveNow());
    EXPECT_TRUE(findOrphanedRecoveries(recoveryDir).isEmpty());
    EXPECT_EQ(claimRecovery(autosave->filePath()), nullptr) << "another editor cannot take it";
    EXPECT_TRUE(recoveryExists()) << "looking does not delete";
}

TEST_F(AutosaveTest, AFileWhoseEditorDiedIsAnOrphan)
{
    // A recovery file and a lock held by a process that then dies without unlocking, as after a kill.
    Recovery r;
    r.modelPath = temp.filePath("face.wrl");
    r.points.points = {{8, 3, {0.1f, 1.0f / 3.0f, 0.0f}, 0, 5}};
    r.current = k8_3;
    r.time = QDateTime::currentDateTimeUtc();
    const QString dead = QDir(recoveryDir).filePath("dead.fdprecovery");
    ASSERT_TRUE(writeRecovery(r, dead));
    const pid_t child = fork();
    if (child == 0) {
        QLockFile lock(dead + ".lock");
        _exit(lock.tryLock(0) ? 0 : 1);  // _exit: the lock file stays behind
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_EQ(WEXITSTATUS(status), 0);
    ASSERT_TRUE(QFileInfo::exists(dead + ".lock"));

    const QStringList orphans = findOrphanedRecoveries(recoveryDir);
    ASSERT_EQ(orphans, QStringList{dead});
    std::unique_ptr<QLockFile> claim = claimRecovery(dead);
    ASSERT_NE(claim, nullptr);
    EXPECT_TRUE(findOrphanedRecoveries(recoveryDir).isEmpty()) << "a claimed file is not offered twice";
    const std::optional<Recovery> read = readRecovery(dead);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->points.points, r.points.points);
    removeRecovery(dead);
    claim.reset();
    EXPECT_FALSE(QFileInfo::exists(dead));
    EXPECT_FALSE(QFileInfo::exists(dead + ".lock"));
}

TEST_F(AutosaveTest, ADamagedFileIsRefusedWithAReason)
{
    const QString path = QDir(recoveryDir).filePath("damaged.fdprecovery");
    for (const QByteArray& bytes : {QByteArray("not json"), QByteArray("{\"format\":\"something else\"}"),
                                    QByteArray("{\"format\":\"fdpedit-recovery\",\"version\":1}")}) {
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(bytes);
        file.close();
        QString error;
        EXPECT_FALSE(readRecovery(path, &error)) << bytes.toStdString();
        EXPECT_TRUE(error.contains("damaged.fdprecovery")) << error.toStdString();
    }
}

TEST_F(AutosaveTest, AFolderThatCannotBeCreatedMeansNoAutosaveAndSaysSo)
{
    QFile blocker(temp.filePath("file"));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    Document other;
    other.setModel(gridModel(temp.filePath("face.wrl")));
    Autosave broken(&other, temp.filePath("file/recovery"));  // a file as a folder component
    EXPECT_FALSE(broken.isActive());
    other.definePoint(k8_3, {0, 5});
    QSignalSpy failed(&broken, &Autosave::failed);
    EXPECT_FALSE(broken.saveNow());
    EXPECT_EQ(failed.count(), 1);
    EXPECT_FALSE(broken.lastError().isEmpty());
}

// --- Document::restorePoints ------------------------------------------------------------------------------

TEST_F(AutosaveTest, RestoredPointsShowAsChangedSinceTheFileOnDisk)
{
    document.definePoint(k8_3, {0, 5});
    QString error;
    const QString fdp = temp.filePath("face.fdp");
    ASSERT_TRUE(document.savePoints(fdp, &error)) << error.toStdString();
    FdpFile recovered = document.points();
    document.setModel(gridModel(temp.filePath("face.wrl")));  // as after a restart
    recovered.points.push_back({9, 3, {0.2f, 1.0f / 3.0f, 0.0f}, 0, 6});

    ASSERT_TRUE(document.restorePoints(recovered, fdp));
    EXPECT_EQ(document.pointsPath(), fdp);
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.pointState(k8_3), PointState::Defined) << "as on disk";
    EXPECT_EQ(document.pointState(k9_3), PointState::Changed) << "the recovered edit";
    EXPECT_EQ(document.changedPoints(), std::vector<FeaturePointId>{k9_3});
    EXPECT_FALSE(document.undoStack()->canUndo());
}

TEST_F(AutosaveTest, RestoredPointsWithoutAFileAreAllChanged)
{
    FdpFile recovered;
    recovered.points = {{8, 3, {0.1f, 1.0f / 3.0f, 0.0f}, 0, 5}};
    ASSERT_TRUE(document.restorePoints(recovered, QString()));
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.pointState(k8_3), PointState::Changed);

    Document empty;
    EXPECT_FALSE(empty.restorePoints(recovered, QString())) << "no model, nothing to restore onto";
    EXPECT_TRUE(empty.points().points.empty());
}

}  // namespace
}  // namespace fdp
