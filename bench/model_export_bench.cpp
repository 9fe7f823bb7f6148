// Export VRML97 (vrml::sceneToVrml, shortest round-trip floats) against the face generator's own writer
// (printf "%g", 6 digits, the style of the exporters) on the same 200k-vertex face; and numbering a mesh that
// arrives with one vertex per face corner, as OBJ does (import::numberSurface), against copying its corners; and the
// generated face's MPEG-4 motion (facegen::generateMotion, 64 morph targets) against generateFace of the same
// 100k-vertex face (goal: well under a second). Both use a few threads: their CPU column is the whole process's.
#include "facegen/face_generator.h"
#include "facegen/face_motion.h"
#include "import/mesh_numbering.h"
#include "vrml/loader.h"
#include "vrml/scene_writer.h"

#include <benchmark/benchmark.h>

#include <sstream>

namespace {

struct Face {
    std::string text;
    fdp::vrml::Scene scene;
    fdp::facegen::FaceModel model;
};

const Face& face()
{
    static const Face f = [] {
        Face out;
        fdp::facegen::FaceOptions options;
        options.targetVertices = 200'000;
        out.model = fdp::facegen::generateFace(options);
        std::ostringstream text;
        fdp::facegen::writeVrml(out.model, text);
        out.text = text.str();
        out.scene = std::move(*fdp::vrml::loadText(out.text, "face.wrl").scene);
        return out;
    }();
    return f;
}

void BM_SceneToVrml(benchmark::State& state)
{
    const Face& f = face();
    for (auto _ : state) {
        std::string text = fdp::vrml::sceneToVrml(f.scene, "out.wrl", nullptr);
        benchmark::DoNotOptimize(text);
    }
    state.counters["vertices"] = double(f.scene.vertexCount());
}

void BM_FacegenWriterBaseline(benchmark::State& state)
{
    const Face& f = face();
    for (auto _ : state) {
        std::ostringstream text;
        fdp::facegen::writeVrml(f.model, text);
        benchmark::DoNotOptimize(text);
    }
}

// The skin as an OBJ importer delivers it: one vertex per triangle corner.
struct Corners {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<fdp::vrml::Triangle> triangles;
};

const Corners& corners()
{
    static const Corners c = [] {
        Corners out;
        const fdp::vrml::Surface& skin = face().scene.surfaces[0];
        for (std::size_t t = 0; t < skin.triangles.size(); ++t) {
            fdp::vrml::Triangle corner{};
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t r = skin.renderTriangles()[t].v[k];
                corner.v[k] = std::uint32_t(out.positions.size());
                out.positions.push_back(skin.positions[skin.triangles[t].v[k]]);
                out.normals.push_back(skin.render.normals[r]);
                out.uvs.push_back(skin.render.texCoords.empty() ? glm::vec2(0.0f) : skin.render.texCoords[r]);
            }
            out.triangles.push_back(corner);
        }
        return out;
    }();
    return c;
}

void BM_NumberCornerMesh(benchmark::State& state)
{
    const Corners& c = corners();
    for (auto _ : state) {
        fdp::vrml::Surface s;
        fdp::import::numberSurface({c.positions, c.normals, c.uvs, {}, c.triangles}, s);
        benchmark::DoNotOptimize(s);
    }
    state.counters["corners"] = double(c.positions.size());
}

void BM_CopyCornersBaseline(benchmark::State& state)
{
    const Corners& c = corners();
    for (auto _ : state) {
        Corners copy = c;
        benchmark::DoNotOptimize(copy);
    }
}

fdp::facegen::FaceOptions motionFaceOptions()
{
    fdp::facegen::FaceOptions options;
    options.targetVertices = 100'000;
    return options;
}

void BM_GenerateFaceForMotion(benchmark::State& state)
{
    for (auto _ : state) {
        fdp::facegen::FaceModel model = fdp::facegen::generateFace(motionFaceOptions());
        benchmark::DoNotOptimize(model);
    }
}

void BM_GenerateMotion(benchmark::State& state)
{
    static const fdp::facegen::FaceModel model = fdp::facegen::generateFace(motionFaceOptions());
    std::size_t offsets = 0;
    for (auto _ : state) {
        fdp::motion::MotionSet motion = fdp::facegen::generateMotion(model);
        offsets = 0;
        for (const fdp::motion::MorphTarget& t : motion.targets)
            for (const fdp::motion::SurfaceDisplacement& d : t.surfaces)
                offsets += d.vertices.size();
        benchmark::DoNotOptimize(motion);
    }
    state.counters["vertices"] = double(model.vertexCount());
    state.counters["offsets"] = double(offsets);
}

}  // namespace

BENCHMARK(BM_SceneToVrml)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FacegenWriterBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NumberCornerMesh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CopyCornersBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GenerateFaceForMotion)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_GenerateMotion)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();
