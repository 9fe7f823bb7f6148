#pragma once

// A generated face written into a temporary folder as face.wrl, with its true points, for the GUI suites that open
// one in the real window (made once per suite: SetUpTestSuite / TearDownTestSuite).

#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"

#include <QTemporaryDir>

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

}  // namespace fdp::views_test
