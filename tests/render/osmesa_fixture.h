#pragma once
// For image tests: one OSMesa context of Width x Height for each test suite, made current with a renderer of its
// own for each test. A machine without OSMesa fails every test of the suite with the context's error.
#include "render/osmesa_context.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace fdp::render::test {

template <int Width, int Height>
class OsMesaRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        std::string error;
        s_context = OsMesaContext::create(Width, Height, &error).release();
        if (!s_context)
            s_error = error;
    }
    static void TearDownTestSuite()
    {
        delete s_context;
        s_context = nullptr;
    }
    void SetUp() override
    {
        ASSERT_NE(s_context, nullptr) << s_error;
        ASSERT_TRUE(s_context->makeCurrent());
        std::string error;
        m_renderer = Renderer::create(OsMesaContext::procAddress(), &error);
        ASSERT_NE(m_renderer, nullptr) << error;
    }

    static inline OsMesaContext* s_context = nullptr;
    static inline std::string s_error;
    std::unique_ptr<Renderer> m_renderer;
};

}  // namespace fdp::render::test
