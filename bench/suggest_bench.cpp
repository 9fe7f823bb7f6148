// Assisted placement on generated targets of 10k to 3M vertices (issue 6, issue 8): the update after one more
// accepted point (SuggestionEngine::suggest, goal under 100 ms) against one brute-force nearest-vertex pass over
// the target (BM_NearestVertexPass), measured in the same run so the figures can be read as ratios on a shared
// machine. The one-off costs (building the engine's trees, the shape alignment with no accepted point) are shown
// too, on the 100k target.
// Run with --benchmark_repetitions=5 or so and read the _min rows.

#include "assist/shape_alignment.h"
#include "assist/suggest.h"
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include <limits>
#include <memory>
#include <vector>

namespace {

using namespace fdp;

struct Face {
    explicit Face(const facegen::FaceOptions& options)
        : model(facegen::generateFace(options)), geometry(geometryOf(model)), truth(facegen::toFdpFile(model, "face"))
    {}
    facegen::FaceModel model;
    ModelGeometry geometry;
    FdpFile truth;

    FdpFile only(const std::vector<FeaturePointId>& ids) const
    {
        FdpFile out;
        for (const FeaturePointId& id : ids)
            out.points.push_back(*truth.find(id));
        return out;
    }
};

facegen::FaceOptions options(int variant, std::size_t vertices, float scale, glm::vec3 rotation)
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

// Built on first use, kept for the program's life.
const Face& guide()
{
    static const Face face(options(0, 14000, 1.0f, glm::vec3(0.0f)));
    return face;
}
// The target of `vertices` vertices and its engine; only the last size asked for is kept (a 3M face is large).
struct Target {
    std::size_t size = 0;
    std::unique_ptr<Face> face;
    std::unique_ptr<assist::SuggestionEngine> engine;
};
Target& current()
{
    static Target t;
    return t;
}

const Face& target(std::size_t vertices = 100'000)
{
    Target& t = current();
    if (t.size != vertices || !t.face) {
        t.engine.reset();
        t.face.reset();
        t.face = std::make_unique<Face>(options(7, vertices, 1.4f, glm::vec3(-8.0f, 24.0f, 4.0f)));
        t.size = vertices;
    }
    return *t.face;
}
const assist::GuideFace& guideFace()
{
    static const assist::GuideFace g{guide().geometry, guide().truth};
    return g;
}
const assist::SuggestionEngine& engine(std::size_t vertices = 100'000)
{
    const Face& face = target(vertices);
    Target& t = current();
    if (!t.engine)
        t.engine = std::make_unique<assist::SuggestionEngine>(guideFace(), face.geometry);
    return *t.engine;
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (std::int64_t n : {10'000, 100'000, 1'000'000, 3'000'000})
        b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

const std::vector<FeaturePointId> kSix = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

void BM_NearestVertexPass(benchmark::State& state)
{
    const Face& face = target(std::size_t(state.range(0)));
    const ModelGeometry& model = face.geometry;
    const glm::vec3 query = face.model.landmark("9.3")->position;
    for (auto _ : state) {
        float best = std::numeric_limits<float>::max();
        int bestSurface = -1, bestVertex = -1;
        for (std::size_t s = 0; s < model.size(); ++s)
            for (std::size_t v = 0; v < model[s].positions.size(); ++v) {
                const glm::vec3 d = model[s].positions[v] - query;
                const float d2 = glm::dot(d, d);
                if (d2 < best) {
                    best = d2;
                    bestSurface = int(s);
                    bestVertex = int(v);
                }
            }
        benchmark::DoNotOptimize(bestSurface);
        benchmark::DoNotOptimize(bestVertex);
    }
    state.counters["vertices"] = double(face.model.vertexCount());
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(face.model.vertexCount()));
}
BENCHMARK(BM_NearestVertexPass)->Apply(sizes);

// The update after the 7th accepted point: what the editor does on every Enter.
void BM_SuggestAfterAccept(benchmark::State& state)
{
    std::vector<FeaturePointId> ids = kSix;
    ids.push_back({10, 1});
    const assist::SuggestionEngine& e = engine(std::size_t(state.range(0)));
    const Face& face = target(std::size_t(state.range(0)));
    const FdpFile accepted = face.only(ids);
    std::size_t count = 0;
    for (auto _ : state) {
        const assist::Suggestions s = e.suggest(accepted);
        count = s.points.size();
        benchmark::DoNotOptimize(s.points.data());
    }
    state.counters["suggested"] = double(count);
    state.counters["vertices"] = double(face.model.vertexCount());
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(face.model.vertexCount()));
}
BENCHMARK(BM_SuggestAfterAccept)->Apply(sizes);

// The same update without the surface registration (SuggestOptions::registerSurfaces off): the engine before
// issue 17.
void BM_SuggestAfterAcceptNoRegistration(benchmark::State& state)
{
    std::vector<FeaturePointId> ids = kSix;
    ids.push_back({10, 1});
    const assist::SuggestionEngine& e = engine();
    const FdpFile accepted = target().only(ids);
    assist::SuggestOptions options;
    options.registerSurfaces = false;
    for (auto _ : state)
        benchmark::DoNotOptimize(e.suggest(accepted, options).points.data());
}
BENCHMARK(BM_SuggestAfterAcceptNoRegistration)->Unit(benchmark::kMillisecond);

// The registration alone (issue 17), at 100k target vertices, from the similarity fitted to the 6 points.
void BM_Registration(benchmark::State& state)
{
    const assist::SuggestionEngine& e = engine();
    const Face& face = target();
    std::vector<assist::WeightedPair> pairs;
    for (const FeaturePointId& id : kSix) {
        const FeaturePoint* g = guide().truth.find(id);
        const FeaturePoint* t = face.truth.find(id);
        pairs.push_back({{g->position.x, g->position.y, g->position.z}, {t->position.x, t->position.y, t->position.z}});
    }
    std::vector<glm::dvec3> from, to;
    for (const assist::WeightedPair& p : pairs) {
        from.push_back(p.from);
        to.push_back(p.to);
    }
    const assist::Similarity start = *assist::fitSimilarity(from, to);
    const double faceSize = glm::length(to[0] - to[5]);
    for (auto _ : state)
        benchmark::DoNotOptimize(assist::registerSurfaces(e.guide(), e.target(), start, faceSize, pairs).residual());
}
BENCHMARK(BM_Registration)->Unit(benchmark::kMillisecond);

// With no accepted point, once the shape alignment is kept: the same path, aligned from shapes.
void BM_SuggestFromShapesKept(benchmark::State& state)
{
    const assist::SuggestionEngine& e = engine();
    e.shapeAlignment();
    for (auto _ : state)
        benchmark::DoNotOptimize(e.suggest(FdpFile{}).points.data());
}
BENCHMARK(BM_SuggestFromShapesKept)->Unit(benchmark::kMillisecond);

// One-off: the engine's nearest-vertex trees of both models.
void BM_BuildEngine(benchmark::State& state)
{
    target();
    for (auto _ : state) {
        const assist::SuggestionEngine e(guideFace(), target().geometry);
        benchmark::DoNotOptimize(&e);
    }
}
BENCHMARK(BM_BuildEngine)->Unit(benchmark::kMillisecond);

// One-off: laying the guide over the target from the shapes alone (the first suggestion with no accepted point).
void BM_ShapeAlignment(benchmark::State& state)
{
    const assist::SuggestionEngine& e = engine();
    for (auto _ : state)
        benchmark::DoNotOptimize(assist::alignShapes(e.guide(), e.target()).residual);
}
BENCHMARK(BM_ShapeAlignment)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
