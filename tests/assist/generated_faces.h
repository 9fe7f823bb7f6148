#pragma once

// Generated faces for the assist tests: the guide (the standard guide face, built in memory) and targets of other
// variants, poses, scales and densities, each with its true points.

#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdp::assist::testing {

// A generated model with its geometry view (with triangles, as a VRML scene has them) and its answer.
struct GeneratedFace {
    // `linear`, when given, is applied to every position and landmark after generation (a non-uniform scale and
    // a turn, which FaceOptions cannot express): the truth moves with the model.
    explicit GeneratedFace(const facegen::FaceOptions& options, const glm::mat3& linear = glm::mat3(1.0f))
        : model(transformed(facegen::generateFace(options), linear)), geometry(geometryOf(model)),
          truth(facegen::toFdpFile(model, "face"))
    {
        addTriangles();
    }

    // A model made and then changed by the caller (its landmarks moved with it).
    explicit GeneratedFace(facegen::FaceModel changed)
        : model(std::move(changed)), geometry(geometryOf(model)), truth(facegen::toFdpFile(model, "face"))
    {
        addTriangles();
    }
    GeneratedFace(const GeneratedFace&) = delete;

    // The polygons as triangles, viewed by `geometry`.
    void addTriangles()
    {
        triangles.resize(model.surfaces.size());
        for (std::size_t s = 0; s < model.surfaces.size(); ++s) {
            for (const std::vector<std::uint32_t>& face : model.surfaces[s].faces)
                for (std::size_t k = 2; k < face.size(); ++k)
                    triangles[s].push_back({face[0], face[k - 1], face[k]});
            geometry[s].triangles = TriangleView::of(triangles[s]);
        }
    }

    static facegen::FaceModel transformed(facegen::FaceModel model, const glm::mat3& linear)
    {
        if (linear == glm::mat3(1.0f))
            return model;
        for (facegen::FaceSurface& surface : model.surfaces) {
            for (glm::vec3& p : surface.positions)
                p = linear * p;
            surface.normals.clear();
        }
        for (facegen::Landmark& l : model.landmarks)
            l.position = linear * l.position;
        return model;
    }

    facegen::FaceModel model;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    ModelGeometry geometry;
    FdpFile truth;

    glm::vec3 truePosition(FeaturePointId id) const
    {
        const FeaturePoint* p = truth.find(id);
        return {p->position.x, p->position.y, p->position.z};
    }
    // Only these points of the answer.
    FdpFile only(const std::vector<FeaturePointId>& ids) const
    {
        FdpFile out;
        for (const FeaturePointId& id : ids)
            if (const FeaturePoint* p = truth.find(id))
                out.points.push_back(*p);
        return out;
    }
};

inline facegen::FaceOptions faceOptions(int variant, std::size_t vertices, float scale, glm::vec3 rotation)
{
    facegen::FaceOptions o;
    o.variant = variant;
    o.targetVertices = vertices;
    o.scale = scale;
    o.rotationDegrees = rotation;
    o.normals = false;
    o.texCoords = false;
    return o;
}

// A non-uniform scale (x, y, z in the head's own frame), then a turn by `degrees` about x, then y, then z.
inline glm::mat3 stretchThenTurn(glm::vec3 scale, glm::vec3 degrees)
{
    const auto about = [](int axis, float deg) {
        const float c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
        glm::mat3 r(1.0f);
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        r[a][a] = c;
        r[a][b] = s;
        r[b][a] = -s;
        r[b][b] = c;
        return r;
    };
    const glm::mat3 stretch(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0), glm::vec3(0, 0, scale.z));
    return about(2, degrees.z) * about(1, degrees.y) * about(0, degrees.x) * stretch;
}

// The standard guide face's options (scripts/make-guide-face).
inline facegen::FaceOptions guideOptions() { return faceOptions(0, 14000, 1.0f, glm::vec3(0.0f)); }

// Built once per test program, on first use.
inline const GeneratedFace& standardGuide()
{
    static const GeneratedFace guide(guideOptions());
    return guide;
}

// A target unlike the guide in every respect: variant, density, scale and pose.
inline const GeneratedFace& turnedTarget()
{
    static const GeneratedFace target(faceOptions(6, 8000, 1.6f, glm::vec3(-12.0f, 28.0f, 6.0f)));
    return target;
}

}  // namespace fdp::assist::testing
