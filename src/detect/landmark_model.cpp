#include "landmark_model.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>

namespace fdp::detect {

namespace {

constexpr const char* kDebianPredictor = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

dlib::array2d<unsigned char> toDlib(const GreyImage& image)
{
    dlib::array2d<unsigned char> out(image.height, image.width);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out[y][x] = image.pixels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
    return out;
}

}  // namespace

struct LandmarkModel::Impl {
    dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
    dlib::shape_predictor predictor;
    std::mutex mutex;
};

LandmarkModel::LandmarkModel() : m_impl(std::make_unique<Impl>()) {}
LandmarkModel::~LandmarkModel() = default;

std::unique_ptr<LandmarkModel> LandmarkModel::load(const std::string& predictorPath, std::string* error)
{
    std::unique_ptr<LandmarkModel> model(new LandmarkModel());
    try {
        dlib::deserialize(predictorPath) >> model->m_impl->predictor;
    } catch (const std::exception& e) {
        if (error)
            *error = "cannot read the landmark predictor " + predictorPath + ": " + e.what();
        return nullptr;
    }
    if (model->m_impl->predictor.num_parts() != 68) {
        if (error)
            *error = predictorPath + " predicts " + std::to_string(model->m_impl->predictor.num_parts()) +
                     " landmarks, not the 68 of the iBUG markup";
        return nullptr;
    }
    return model;
}

namespace {

// `image` shrunk by an integer factor, each pixel the mean of its block.
GreyImage shrink(const GreyImage& image, int factor)
{
    GreyImage small;
    small.width = image.width / factor;
    small.height = image.height / factor;
    small.pixels.resize(std::size_t(small.width) * std::size_t(small.height));
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) {
            int sum = 0;
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx)
                    sum += image.pixels[std::size_t(y * factor + dy) * std::size_t(image.width) +
                                        std::size_t(x * factor + dx)];
            small.pixels[std::size_t(y) * std::size_t(small.width) + std::size_t(x)] =
                std::uint8_t(sum / (factor * factor));
        }
    return small;
}

}  // namespace

std::vector<FaceLandmarks> LandmarkModel::find(const GreyImage& image, double threshold, int downscale) const
{
    std::vector<FaceLandmarks> faces;
    if (image.width < 16 || image.height < 16 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
        return faces;
    const dlib::array2d<unsigned char> view = toDlib(image);
    downscale = std::clamp(downscale, 1, std::min(image.width, image.height) / 64 + 1);
    const GreyImage small = downscale > 1 ? shrink(image, downscale) : GreyImage{};
    const dlib::array2d<unsigned char> shrunk = downscale > 1 ? toDlib(small) : dlib::array2d<unsigned char>();
    const dlib::array2d<unsigned char>& searched = downscale > 1 ? shrunk : view;
    std::lock_guard lock(m_impl->mutex);
    std::vector<dlib::rect_detection> found;
    m_impl->detector(searched, found, threshold);
    for (dlib::rect_detection& d : found) {
        d.rect = dlib::rectangle(d.rect.left() * downscale, d.rect.top() * downscale,
                                 (d.rect.right() + 1) * downscale - 1, (d.rect.bottom() + 1) * downscale - 1);
        const dlib::full_object_detection shape = m_impl->predictor(view, d.rect);
        FaceLandmarks f;
        f.left = float(d.rect.left());
        f.top = float(d.rect.top());
        f.right = float(d.rect.right() + 1);
        f.bottom = float(d.rect.bottom() + 1);
        f.score = d.detection_confidence;
        for (unsigned long i = 0; i < 68 && i < shape.num_parts(); ++i)
            f.points[i] = {float(shape.part(i).x()) + 0.5f, float(shape.part(i).y()) + 0.5f};
        faces.push_back(f);
    }
    std::sort(faces.begin(), faces.end(),
              [](const FaceLandmarks& a, const FaceLandmarks& b) { return a.score > b.score; });
    return faces;
}

std::string findPredictor(const std::string& explicitPath, std::string* error)
{
    std::error_code ec;
    if (!explicitPath.empty()) {
        if (std::filesystem::is_regular_file(explicitPath, ec))
            return explicitPath;
        if (error)
            *error = "the landmark predictor " + explicitPath + " does not exist";
        return {};
    }
    if (const char* env = std::getenv("FDP_DLIB_PREDICTOR"); env && *env) {
        if (std::filesystem::is_regular_file(env, ec))
            return env;
        if (error)
            *error = std::string("the landmark predictor ") + env + " (FDP_DLIB_PREDICTOR) does not exist";
        return {};
    }
    if (std::filesystem::is_regular_file(kDebianPredictor, ec))
        return kDebianPredictor;
    if (error)
        *error = std::string("no landmark predictor: ") + kDebianPredictor +
                 " is missing (install Debian's libdlib-data: sudo apt-get install libdlib-data), or give the "
                 "file of a 68-point dlib shape predictor with --predictor or in Preferences";
    return {};
}

}  // namespace fdp::detect
