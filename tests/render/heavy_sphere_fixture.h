#pragma once

// The fixture of the renderer's heavy-scene tests (coarse triangles while moving, the progressive frame at rest):
// a lit sphere of 89,400 triangles on OSMesa at 160x160, turned a little, in solid mode, and renderers that treat
// it as heavy whatever its size.
#include "render/osmesa_context.h"
#include "render/renderer.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace fdp::render::test {

class HeavySphereTest : public ::testing::Test {
protected:
    static constexpr int kSize = 160;

    void SetUp() override
    {
        std::string error;
        context = OsMesaContext::create(kSize, kSize, &error);
        ASSERT_TRUE(context) << error;
        scene.surfaces.push_back(sphere(150, 300));  // 89,400 triangles
        scene.surfaces.back().hasMaterial = true;
        camera.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
        camera.orbit(glm::vec2(80.0f, 80.0f), glm::vec2(95.0f, 70.0f), viewport);
        settings.mode = RenderMode::Solid;
    }

    // A renderer for the scene with these coarse-triangle and progressive-frame budgets (Renderer's setters).
    std::unique_ptr<Renderer> heavyRenderer(std::size_t interactiveBudget, std::size_t refineSlice = 0,
                                            double refineMilliseconds = 0.0)
    {
        std::string error;
        auto r = Renderer::create(OsMesaContext::procAddress(), &error);
        EXPECT_TRUE(r) << error;
        if (!r)
            return r;
        r->setSceneCacheThreshold(0);
        r->setInteractiveTriangleBudget(interactiveBudget);
        r->setRefineBudget(refineSlice, refineMilliseconds);
        r->setScene(&scene);
        return r;
    }

    std::unique_ptr<OsMesaContext> context;
    vrml::Scene scene;
    Camera camera;
    const Viewport viewport{kSize, kSize, 1.0f};
    RenderSettings settings;
};

}  // namespace fdp::render::test
