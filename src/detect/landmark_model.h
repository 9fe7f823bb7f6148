#pragma once

// The face detector and the 68-landmark shape predictor of dlib (Debian's libdlib-dev and libdlib-data), behind
// a small interface: this header and landmark_model.cpp are the only places that know dlib, so its heavy headers
// are compiled once. Plain C++20 + GLM, no Qt.

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fdp::detect {

// An 8-bit grey image, rows from the top.
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;
};

// A face the detector found: its box in pixels, the detector's score (about -0.5 for a doubtful face, above 1 for
// a clear one) and the 68 iBUG landmarks (docs/automatic-detection.md has the markup), in pixels with the origin
// at the image's top-left corner. Index 0 is on the subject's right jaw, at the image's left in a front view.
struct FaceLandmarks {
    float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;
    double score = 0.0;
    std::array<glm::vec2, 68> points{};
};

class LandmarkModel {
public:
    // Reads the predictor file (about 95 MB; 1-2 s). Returns null and sets `error` ("cannot read ...: what dlib
    // said") when the file is missing or is not a 68-point shape predictor.
    static std::unique_ptr<LandmarkModel> load(const std::string& predictorPath, std::string* error);
    ~LandmarkModel();
    LandmarkModel(const LandmarkModel&) = delete;
    LandmarkModel& operator=(const LandmarkModel&) = delete;

    // Every face whose detector score is at least `threshold`, best first, each with its landmarks. Safe to call
    // from several threads (calls are serialised: dlib's detector keeps scratch state).
    // With `downscale` > 1 the faces are searched in the image shrunk by that factor (a close-up whose face is
    // large: several times faster) and the landmarks placed on the full image.
    std::vector<FaceLandmarks> find(const GreyImage& image, double threshold = -0.6, int downscale = 1) const;

private:
    LandmarkModel();
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Where the predictor file is: `explicitPath` when given (a Preferences entry or --predictor), else
// $FDP_DLIB_PREDICTOR, else Debian's /usr/share/dlib/shape_predictor_68_face_landmarks.dat. Empty with a message
// in `error` that says what was looked for and how to get it, when none exists.
std::string findPredictor(const std::string& explicitPath, std::string* error);

}  // namespace fdp::detect
