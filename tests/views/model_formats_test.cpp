// Another format in the editor, end to end under Xvfb (docs/model-formats.md): File > Open offers the formats
// and opens an OBJ, a point is defined on it and saved, File > Export VRML97 writes the model, and the written
// .wrl opened with the saved .fdp keeps every point on its vertex.
#include "app/editor_actions.h"
#include "app/main_window.h"
#include "app/model_export_controller.h"
#include "document/document.h"
#include "views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "when_shown.h"

#include <gtest/gtest.h>

#include <functional>

namespace fdp {
namespace {

void chooseFile(const QString& path, QStringList* filters = nullptr, QString* suggested = nullptr)
{
    whenShown<QFileDialog>([=](QFileDialog* dialog) {
        if (filters)
            *filters = dialog->nameFilters();
        if (suggested)
            *suggested = QFileInfo(dialog->selectedFiles().value(0)).fileName();
        dialog->selectFile(path);
        QMetaObject::invokeMethod(dialog, "accept");
    });
}

TEST(ModelFormatsInTheEditor, ObjOpenedPointPlacedExportedAndReopened)
{
    QTemporaryDir dir;
    for (const char* name : {"two_groups.obj", "two_groups.mtl", "skin.png"})
        ASSERT_TRUE(QFile::copy(QStringLiteral(FDP_TEST_DATA_DIR "/formats/") + name, dir.filePath(name)));
    const QString obj = dir.filePath("two_groups.obj");

    auto window = std::make_unique<MainWindow>();
    window->resize(1000, 700);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    QApplication::setActiveWindow(window.get());
    Document* document = window->document();

    QStringList filters;
    chooseFile(obj, &filters);
    QSignalSpy opened(window.get(), &MainWindow::modelOpened);
    window->actions().open->trigger();
    ASSERT_TRUE(opened.count() > 0 || opened.wait(20000)) << "the OBJ did not load";
    EXPECT_TRUE(filters.contains("Wavefront OBJ (*.obj)")) << filters.join(" | ").toStdString();
    ASSERT_NE(document->scene(), nullptr);
    ASSERT_EQ(document->scene()->surfaces.size(), 2u);
    EXPECT_EQ(document->scene()->surfaces[0].positions.size(), 9u);

    // Define 2.1 by clicking the face's middle vertex (surface 0, vertex 2: the point 1 1 0) and Enter.
    ViewportWidget* view = window->viewport();
    window->actions().solid->trigger();
    view->setViewPreset(render::ViewPreset::Front);
    view->frameAll();
    QTest::qWait(80);
    const FeaturePointId id{2, 1};
    document->setCurrentPoint(id);
    const QPoint at = view->screenPosition(0, 2).toPoint();
    const render::PickResult expected = view->pickAt(at);
    ASSERT_EQ(expected.surface, 0);
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    QTest::keyClick(view, Qt::Key_Return);
    const FeaturePoint* placed = document->point(id);
    ASSERT_NE(placed, nullptr) << "the click and Enter defined no point";
    const int surface = placed->surface, vertex = placed->vertex;

    const QString fdp = dir.filePath("two_groups.fdp");
    chooseFile(fdp);
    window->actions().save->trigger();
    ASSERT_TRUE(QFileInfo::exists(fdp));

    const QString wrl = dir.filePath("exported.wrl");
    QString suggested;
    chooseFile(wrl, nullptr, &suggested);
    QSignalSpy exported(window->modelExport(), &ModelExportController::exported);
    window->actions().exportVrml->trigger();
    ASSERT_EQ(exported.count(), 1) << "nothing exported";
    EXPECT_EQ(suggested, QStringLiteral("two_groups.wrl"));
    ASSERT_TRUE(QFileInfo::exists(wrl));
    EXPECT_EQ(document->path(), obj) << "the editor keeps the model it has open";

    window->openModel(wrl, fdp);
    ASSERT_TRUE(opened.wait(20000)) << "the exported VRML did not load";
    EXPECT_EQ(document->path(), wrl);
    ASSERT_EQ(document->scene()->surfaces.size(), 2u);
    EXPECT_EQ(document->scene()->surfaces[0].name, "face");
    const FeaturePoint* kept = document->point(id);
    ASSERT_NE(kept, nullptr);
    EXPECT_EQ(kept->surface, surface);
    EXPECT_EQ(kept->vertex, vertex);
    EXPECT_EQ(document->pointState(id), PointState::Defined) << "re-matching found the point where it was";
    EXPECT_FALSE(document->isModified());
}

}  // namespace
}  // namespace fdp
