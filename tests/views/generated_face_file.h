#pragma once

// A generated face written into a temporary folder as face.wrl, with its true points, for the GUI suites that open
// one in the real window (made once per suite: SetUpTestSuite / TearDownTestSuite).

#include "app/main_window.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "views/guide_view.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <gtest/gtest.h>

#include <memory>

namespace fdp::views_test {

struct GeneratedFaceFile {
    GeneratedFaceFile(std::size_t vertices, int variant, glm::vec3 rotationDegrees)
    {
        facegen::FaceOptions options;
        options.targetVertices = vertices;
        options.variant = variant;
        options.rotationDegrees = rotationDegrees;
        model = facegen::generateFace(options);
        written = facegen::writeVrmlFile(model, dir.filePath("face.wrl").toStdString());
    }

    QString path() const { return dir.filePath("face.wrl"); }

    // Distance from `p` to the generator's true position of point `id`, in percent of |3.5 - 2.1|; a huge
    // number (and a test failure) when `p` is null.
    float errorPercent(const FeaturePoint* p, const char* id) const
    {
        EXPECT_NE(p, nullptr) << id;
        if (!p)
            return 1e9f;
        const float unit = glm::distance(model.landmark("3.5")->position, model.landmark("2.1")->position);
        return 100.0f *
               glm::distance(glm::vec3(p->position.x, p->position.y, p->position.z), model.landmark(id)->position) /
               unit;
    }

    QTemporaryDir dir;
    facegen::FaceModel model;
    bool written = false;
};

// A shown, active 1200 x 800 window with `path` open and the guide face ready; a test failure (and null) when
// either does not happen within 20 s each.
inline std::unique_ptr<MainWindow> windowWith(const QString& path)
{
    auto window = std::make_unique<MainWindow>();
    window->resize(1200, 800);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    QApplication::setActiveWindow(window.get());
    QSignalSpy opened(window.get(), &MainWindow::modelOpened);
    window->openModel(path);
    if (!opened.wait(20000)) {
        ADD_FAILURE() << "the model did not open";
        return nullptr;
    }
    QElapsedTimer clock;
    clock.start();
    while (!window->guideView()->isReady() && clock.elapsed() < 20000)
        QTest::qWait(50);
    if (!window->guideView()->isReady()) {
        ADD_FAILURE() << window->guideView()->message().toStdString();
        return nullptr;
    }
    return window;
}

}  // namespace fdp::views_test
