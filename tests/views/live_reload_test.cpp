// Live reload in the real window under Xvfb: the model is rewritten under a running editor, as an exporter does
// it (in place, by writing another file and renaming it over, and half-written then complete), and the points,
// the undo, the camera and what the artist is told are checked.
#include "app/editor_actions.h"
#include "app/live_reload_controller.h"
#include "app/main_window.h"
#include "document/document.h"
#include "document/model_reloader.h"
#include "document/model_watcher.h"
#include "facegen/face_generator.h"
#include "views/messages_panel.h"
#include "views/preferences_dialog.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "when_shown.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <filesystem>

namespace fdp {
namespace {

constexpr FeaturePointId k8_3{8, 3};
constexpr FeaturePointId k9_3{9, 3};

// A surface an exporter might add in front of the face: every surface after it moves up by one.
const char* const kHat =
    "DEF Hat Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0.3 0, 0.05 0.3 0, 0 0.35 0 ] } "
    "coordIndex [ 0 1 2 -1 ] } }\n";

class LiveReload : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir = new QTemporaryDir;
        facegen::FaceOptions options;
        options.targetVertices = 3000;
        ASSERT_TRUE(facegen::writeVrmlFile(facegen::generateFace(options), dir->filePath("face.wrl").toStdString()));
        QFile f(dir->filePath("face.wrl"));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        *original() = f.readAll();
    }
    static void TearDownTestSuite() { delete dir; }
    static QByteArray* original()
    {
        static QByteArray text;
        return &text;
    }

    void SetUp() override
    {
        path = dir->filePath("face.wrl");
        write(path, *original());
        QFile::remove(dir->filePath("face.fdp"));
        openWindow();
    }

    void openWindow()
    {
        window.reset();
        window = std::make_unique<MainWindow>();
        window->resize(1100, 750);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        QSignalSpy opened(window.get(), &MainWindow::modelOpened);
        window->openModel(path);
        ASSERT_TRUE(opened.wait(20000));
        document = window->document();
        window->liveReload()->reloader()->watcher()->setSettleTime(150);
        // Two points on the skin, saved, so the file's state and the points' state both matter.
        document->definePoint(k8_3, {0, 100});
        document->definePoint(k9_3, {0, 200});
        QString error;
        ASSERT_TRUE(document->savePoints(dir->filePath("face.fdp"), &error)) << error.toStdString();
    }

    void TearDown() override { window.reset(); }  // no close(): it would ask about the unsaved re-match

    static void write(const QString& file, const QByteArray& bytes)
    {
        QFile f(file);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        ASSERT_EQ(f.write(bytes), bytes.size());
    }

    // The face with the hat in front of its first shape.
    static QByteArray withHat()
    {
        QByteArray text = *original();
        const qsizetype firstShape = text.indexOf("\n", text.indexOf("#VRML")) + 1;
        return text.insert(firstShape, kHat);
    }

    QStringList messages() const
    {
        QStringList lines;
        auto* panel = window->findChild<MessagesPanel*>();
        for (int i = 0; i < panel->count(); ++i)
            lines << panel->item(i)->text();
        return lines;
    }

    static QTemporaryDir* dir;
    QString path;
    std::unique_ptr<MainWindow> window;
    Document* document = nullptr;
};

QTemporaryDir* LiveReload::dir = nullptr;

TEST_F(LiveReload, InPlaceRewriteRematchesThePointsKeepsTheCameraAndUndoGivesThemBack)
{
    ViewportWidget* view = window->viewport();
    view->setViewPreset(render::ViewPreset::Left);
    const glm::vec3 eye = view->camera().eye();
    QSignalSpy reloaded(window->liveReload(), &LiveReloadController::modelReloaded);

    write(path, withHat());
    ASSERT_TRUE(reloaded.wait(10000));
    EXPECT_EQ(document->surfaceCount(), 8) << "the hat is on screen";
    EXPECT_EQ(document->point(k8_3)->surface, 1);
    EXPECT_EQ(document->point(k8_3)->vertex, 100);
    EXPECT_EQ(document->point(k9_3)->surface, 1);
    EXPECT_LT(glm::distance(view->camera().eye(), eye), 1e-5f) << "the camera stays where the artist left it";
    EXPECT_TRUE(window->statusBar()->currentMessage().contains("Reloaded face.wrl"));
    EXPECT_EQ(messages().filter("face.wrl: 8.3 re-indexed: 0.100 -> 1.100").size(), 1)
        << messages().join("\n").toStdString();
    EXPECT_TRUE(document->isModified()) << "re-indexed points differ from the saved file";

    document->undoStack()->undo();
    EXPECT_EQ(document->point(k8_3)->surface, 0) << "one undo gives back the points as they were";
    EXPECT_EQ(document->surfaceCount(), 8);
    EXPECT_FALSE(document->isModified());
}

TEST_F(LiveReload, RenamedOverIsSeenAndReadOnce)
{
    QSignalSpy reloaded(window->liveReload(), &LiveReloadController::modelReloaded);
    const QString temporary = dir->filePath("face.wrl.export");
    write(temporary, withHat());
    std::filesystem::rename(temporary.toStdString(), path.toStdString());  // replaces it in one step
    ASSERT_TRUE(reloaded.wait(10000));
    EXPECT_EQ(document->point(k8_3)->surface, 1);
    // The renamed-in file is watched in its turn: the hat taken off again is seen.
    write(temporary, *original());
    std::filesystem::rename(temporary.toStdString(), path.toStdString());
    ASSERT_TRUE(reloaded.wait(10000));
    EXPECT_EQ(document->point(k8_3)->surface, 0);
    EXPECT_FALSE(document->isModified()) << "back at the saved vertices";
    QTest::qWait(400);
    EXPECT_EQ(reloaded.count(), 2);
}

TEST_F(LiveReload, HalfWrittenKeepsTheOldModelThenTheWholeFileIsRead)
{
    QSignalSpy reloaded(window->liveReload(), &LiveReloadController::modelReloaded);
    QSignalSpy failed(window->liveReload(), &LiveReloadController::reloadFailed);
    const QByteArray whole = withHat();
    write(path, whole.left(whole.size() / 2));
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_EQ(document->surfaceCount(), 7) << "the model read before stays on screen";
    EXPECT_EQ(document->point(k8_3)->surface, 0);
    EXPECT_EQ(messages().filter("changed on disk but cannot be read").size(), 1) << messages().join("\n").toStdString();
    EXPECT_TRUE(window->statusBar()->currentMessage().contains("cannot be read yet"));

    write(path, whole);
    ASSERT_TRUE(reloaded.wait(10000));
    EXPECT_EQ(document->surfaceCount(), 8);
    EXPECT_EQ(document->point(k8_3)->surface, 1);
}

// Settings of this process alone while it lives: the test suites' processes share the tests' QSettings, and any
// of them saving its preferences would write live reload back on under this test.
struct PrivateSettings {
    PrivateSettings()
    {
        QCoreApplication::setApplicationName(
            QStringLiteral("%1-%2").arg(shared).arg(QCoreApplication::applicationPid()));
    }
    ~PrivateSettings()
    {
        QFile::remove(QSettings().fileName());
        QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
        QCoreApplication::setApplicationName(shared);
    }
    const QString shared = QCoreApplication::applicationName();
};

TEST_F(LiveReload, OffInPreferencesMeansOffAndTheDialogTurnsItOnAgain)
{
    const PrivateSettings privateSettings;
    QSettings().setValue("files/liveReload", false);
    openWindow();
    QSignalSpy reloaded(window->liveReload(), &LiveReloadController::modelReloaded);
    write(path, withHat());
    EXPECT_FALSE(reloaded.wait(1500));
    EXPECT_EQ(document->surfaceCount(), 7);

    whenShown<PreferencesDialog>([](PreferencesDialog* dialog) {
        auto* box = dialog->findChild<QCheckBox*>("liveReload");
        ASSERT_NE(box, nullptr);
        EXPECT_FALSE(box->isChecked());
        box->setChecked(true);
        dialog->accept();
    });
    window->actions().preferences->trigger();
    EXPECT_TRUE(QSettings().value("files/liveReload").toBool());
    EXPECT_TRUE(reloaded.wait(10000)) << "on again, the change made meanwhile is read";
    EXPECT_EQ(document->surfaceCount(), 8);
    window.reset();  // before its settings go
}

}  // namespace
}  // namespace fdp
