// Automatic detection (issue 17): every feature point found with no clicks, on generated faces in several poses
// and proportions and on the realistic head of ../shared/data when it is there.
//
//   detect_bench --accuracy [--points]   the accuracy table of docs/automatic-detection.md (median and 90th
//                                         percentile distance to the true point, % of |3.5 - 2.1|), with 0, 3 and
//                                         6 points given; --points lists each face's worst points
//   detect_bench [benchmark flags]        time: detection and registration on a 100k-vertex face, facing +z and
//                                         Z-up, against loading the same model (BM_LoadModel) in the same run
//
// Needs the dlib predictor (libdlib-data); says so and exits 0 without it.

#include "assist/suggest.h"
#include "detect/face_search.h"
#include "detect/landmark_model.h"
#include "detect/placement.h"
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "import/model_import.h"

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace fdp;

std::string scratch()
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fdp-detect-bench";
    std::filesystem::create_directories(dir);
    return dir.string();
}

struct Case {
    std::string name;
    int variant = 0;
    std::size_t vertices = 12000;
    glm::vec3 rotation{0.0f};
    glm::vec3 scale{1.0f};  // applied after the pose, along the world axes
};

// A generated face written as a user would get it, stretched along the world axes; its truth beside it.
std::string writeCase(const Case& c, FdpFile& truth)
{
    facegen::FaceOptions o;
    o.variant = c.variant;
    o.targetVertices = c.vertices;
    o.rotationDegrees = c.rotation;
    facegen::FaceModel model = facegen::generateFace(o);
    for (facegen::FaceSurface& s : model.surfaces)
        for (glm::vec3& p : s.positions)
            p *= c.scale;
    for (facegen::Landmark& l : model.landmarks)
        l.position *= c.scale;
    const std::string path = scratch() + "/" + c.name + ".wrl";
    std::string error;
    if (!facegen::writeFaceFiles(model, path, scratch() + "/" + c.name + ".fdp", &error))
        std::cerr << error << '\n';
    truth = facegen::toFdpFile(model, c.name);
    return path;
}

struct Guide {
    vrml::Scene scene;
    assist::GuideFace face;
};

const Guide& guide()
{
    static const Guide* g = [] {
        auto* out = new Guide;
        out->scene = std::move(*import::loadModel(FDP_GUIDE_FACES "/standard.wrl.gz").scene);
        out->face.geometry = geometryOf(out->scene);
        out->face.points = readFdpFile(FDP_GUIDE_FACES "/standard.fdp").file;
        return out;
    }();
    return *g;
}

const detect::LandmarkModel* landmarks()
{
    static const std::unique_ptr<detect::LandmarkModel> model = [] {
        std::string error;
        const std::string path = detect::findPredictor("", &error);
        return path.empty() ? nullptr : detect::LandmarkModel::load(path, &error);
    }();
    return model.get();
}

struct Outcome {
    bool found = false;
    detect::Placement placement;
};

Outcome detectOn(const vrml::Scene& scene, const FdpFile& given)
{
    Outcome out;
    detect::SearchOptions options;
    options.tilt = detect::frameTilt(guide().face.points);
    std::string error;
    const detect::FaceSearch search = detect::searchFace(scene, {}, *landmarks(), options, &error);
    if (!search.found)
        return out;
    const ModelGeometry geometry = geometryOf(scene);
    const assist::SuggestionEngine engine(guide().face, geometry);
    out.found = true;
    out.placement = detect::placePoints(engine, search, given);
    return out;
}

FdpFile only(const FdpFile& truth, const std::vector<FeaturePointId>& ids)
{
    FdpFile out;
    for (const FeaturePointId& id : ids)
        if (const FeaturePoint* p = truth.find(id))
            out.points.push_back(*p);
    return out;
}

glm::vec3 at(const FeaturePoint& p) { return {p.position.x, p.position.y, p.position.z}; }

struct Errors {
    std::vector<std::pair<float, std::string>> points;  // % of |3.5 - 2.1|, id
    int missing = 0;
    float quantile(float q) const
    {
        if (points.empty())
            return 0.0f;
        return points[std::min(points.size() - 1, std::size_t(q * float(points.size())))].first;
    }
};

Errors compare(const detect::Placement& placement, const FdpFile& truth, const FdpFile& given)
{
    Errors e;
    const float size = glm::length(at(*truth.find({3, 5})) - at(*truth.find({2, 1})));
    for (const FeaturePoint& t : truth.points) {
        if (given.find(t.id()))
            continue;
        const detect::PlacedPoint* p = placement.find(t.id());
        if (!p) {
            ++e.missing;
            e.points.push_back({100.0f, formatFeaturePointId(t.id())});
            continue;
        }
        e.points.push_back({100.0f * glm::length(at(p->point) - at(t)) / size, formatFeaturePointId(t.id())});
    }
    std::sort(e.points.begin(), e.points.end());
    return e;
}

std::vector<Case> accuracyCases()
{
    std::vector<Case> cases;
    const std::pair<const char*, glm::vec3> poses[] = {
        {"upright", {0, 0, 0}}, {"z-up", {-90, 0, 0}}, {"facing-z", {0, 180, 0}}, {"turned-30", {0, 30, 0}}};
    for (int variant : {1, 3, 5, 7, 9}) {
        for (const auto& [pose, rotation] : poses) {
            // Stretched 12% between the widest and the narrowest axis, a different way per variant.
            const glm::vec3 scale = variant % 2 ? glm::vec3(1.06f, 0.95f, 1.0f) : glm::vec3(0.95f, 1.0f, 1.07f);
            cases.push_back({"v" + std::to_string(variant) + "-" + pose, variant, 12000, rotation, scale});
        }
    }
    return cases;
}

std::string onlyCases;  // --only=TEXT: the faces whose name has TEXT

void printRow(const std::string& name, const Errors& none, const Errors& three, const Errors& six, bool points)
{
    std::printf("| %s | %.2f%% / %.2f%% | %.2f%% / %.2f%% | %.2f%% / %.2f%% |\n", name.c_str(), none.quantile(0.5f),
                none.quantile(0.9f), three.quantile(0.5f), three.quantile(0.9f), six.quantile(0.5f),
                six.quantile(0.9f));
    if (points) {
        std::printf("    worst with none:");
        for (std::size_t i = none.points.size() >= 8 ? none.points.size() - 8 : 0; i < none.points.size(); ++i)
            std::printf(" %s %.1f", none.points[i].second.c_str(), none.points[i].first);
        std::printf("\n");
    }
}

int runAccuracy(bool points)
{
    const std::vector<FeaturePointId> three = {{3, 5}, {3, 6}, {2, 1}};
    const std::vector<FeaturePointId> six = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};
    std::printf("| face | none given: median / p90 | 3 given | 6 given |\n| --- | --- | --- | --- |\n");
    Errors all[3], generated[3];
    const auto run = [&](const std::string& name, const vrml::Scene& scene, const FdpFile& truth, Errors* also) {
        Errors e[3];
        const FdpFile given[3] = {FdpFile{}, only(truth, three), only(truth, six)};
        for (int k = 0; k < 3; ++k) {
            const Outcome o = detectOn(scene, given[k]);
            if (!o.found) {
                std::printf("| %s | no face found | | |\n", name.c_str());
                return;
            }
            e[k] = compare(o.placement, truth, given[k]);
            all[k].points.insert(all[k].points.end(), e[k].points.begin(), e[k].points.end());
            if (also)
                also[k].points.insert(also[k].points.end(), e[k].points.begin(), e[k].points.end());
        }
        printRow(name, e[0], e[1], e[2], points);
    };
    for (const Case& c : accuracyCases()) {
        if (!onlyCases.empty() && c.name.find(onlyCases) == std::string::npos)
            continue;
        FdpFile truth;
        const std::string path = writeCase(c, truth);
        run(c.name, *import::loadModel(path).scene, truth, generated);
    }
    const std::string head = FDP_SHARED_DATA "/makehuman-head.wrl";
    const std::string headTruth = FDP_SOURCE_DIR "/tests/data/fdp/makehuman-head-truth.fdp";
    if (std::filesystem::exists(head) && std::filesystem::exists(headTruth))
        run("realistic head", *import::loadModel(head).scene, readFdpFile(headTruth).file, nullptr);
    for (Errors* set : {all, generated})
        for (int k = 0; k < 3; ++k)
            std::sort(set[k].points.begin(), set[k].points.end());
    printRow("**generated faces**", generated[0], generated[1], generated[2], false);
    printRow("**all**", all[0], all[1], all[2], false);
    return 0;
}

// --- time ---

const vrml::Scene& timedFace(bool zUp)
{
    static std::unique_ptr<vrml::Scene> scenes[2];
    std::unique_ptr<vrml::Scene>& scene = scenes[zUp];
    if (!scene) {
        FdpFile truth;
        const std::string path = writeCase(
            {zUp ? "timed-z-up" : "timed-front", 7, 100'000, zUp ? glm::vec3(-90, 0, 0) : glm::vec3(0.0f)}, truth);
        scene = std::make_unique<vrml::Scene>(std::move(*import::loadModel(path).scene));
    }
    return *scene;
}

void BM_LoadModel(benchmark::State& state)
{
    timedFace(false);
    const std::string path = scratch() + "/timed-front.wrl";
    for (auto _ : state)
        benchmark::DoNotOptimize(import::loadModel(path));
}

void BM_DetectAndRegister(benchmark::State& state)
{
    const vrml::Scene& scene = timedFace(state.range(0) != 0);
    guide();
    for (auto _ : state) {
        const Outcome o = detectOn(scene, {});
        if (!o.found)
            state.SkipWithError("no face found");
    }
}

void BM_LoadPredictor(benchmark::State& state)
{
    std::string error;
    const std::string path = detect::findPredictor("", &error);
    for (auto _ : state)
        benchmark::DoNotOptimize(detect::LandmarkModel::load(path, &error));
}

BENCHMARK(BM_LoadModel)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DetectAndRegister)->Arg(0)->Arg(1)->ArgName("z_up")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LoadPredictor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv)
{
    if (!landmarks()) {
        std::printf("detect_bench: no dlib landmark predictor (install libdlib-data); nothing measured\n");
        return 0;
    }
    bool accuracy = false, points = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--only=", 7) == 0)
            onlyCases = argv[i] + 7;
        accuracy |= std::strcmp(argv[i], "--accuracy") == 0;
        points |= std::strcmp(argv[i], "--points") == 0;
    }
    if (accuracy)
        return runAccuracy(points);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
