#pragma once

// Finds the face in renders of a model whose front and up are unknown (issue 17): the model drawn from the six
// axis directions, each turned four ways in the image plane, until dlib's detector finds a face; then closer
// renders framed on it, looking straight at the face frame its landmarks give, in clay and (when the model has
// textures) textured shading, the best detection kept. The landmarks are then taken back to the mesh through the
// depth buffer. No Qt; runs on any one thread (it makes its own OSMesa context).

#include "detect/ibug_points.h"
#include "detect/landmark_model.h"
#include "fdp/fdp_file.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/renderer.h"

#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fdp::vrml {
struct Scene;
}

namespace fdp::detect {

struct SearchOptions {
    int searchSize = 400;     // pixels of the views that look for the face
    int closeUpSize = 800;    // pixels of the close-ups
    int closeUpRounds = 2;    // close-ups, each framed on the previous one's face
    double threshold = -0.6;  // the detector's score to count as a face
    // A face this clear in a search view ends the search (the first views are those of common exports).
    double clearScore = 0.6;
    // The close-up's framing: this times the eyes-to-chin distance fills a third of its height.
    float closeUpRadius = 0.8f;
    // How far (radians) the line from the mouth corners up to the eye corners leans back from the face's up:
    // frameTilt() of the guide face.
    float tilt = 0.3f;
    // Called between the steps with the share done and what is being done; returning false cancels.
    std::function<bool(float fraction, const std::string& step)> progress;
};

// A landmark-derived feature point, in the world.
struct LandmarkHit {
    FeaturePointId id;
    glm::vec3 position{0.0f};  // the mesh point under the landmark (depth buffer)
    render::Ray ray;           // through the landmark, from the close-up's camera
    LandmarkTag tag = LandmarkTag::Definition;
    bool pupil = false;
    bool offSilhouette = false;  // no mesh under the landmark; the nearest covered pixel was taken
};

struct FaceSearch {
    bool found = false;
    bool cancelled = false;
    std::string tried;  // what was tried, for the message when nothing was found
    int viewsDrawn = 0;
    // The close-up kept: its camera, shading, picture and detection.
    render::Camera camera;
    render::RenderMode mode = render::RenderMode::Solid;
    int imageSize = 0;
    std::vector<std::uint8_t> rgba;
    FaceLandmarks face;
    // The face frame in the world, from the landmarks: front (the way the face looks), up, and its left (+x of
    // the MPEG-4 face, the subject's left).
    glm::vec3 front{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f}, left{1.0f, 0.0f, 0.0f};
    std::vector<LandmarkHit> hits;  // catalogue order
};

// The `tilt` of a face whose points are known (up +y, looking along +z): from its eye corners 3.7, 3.8, 3.11,
// 3.12 and mouth corners 8.3, 8.4; 0.3 when it lacks one.
float frameTilt(const FdpFile& points);

FaceSearch searchFace(const vrml::Scene& scene, std::span<const image::TextureImage> textures,
                      const LandmarkModel& model, const SearchOptions& options, std::string* error);

// The close-up with the face's box and landmarks drawn over it (green: landmark, yellow: near, orange:
// silhouette; white: the others), RGBA8 rows from the top, `search.imageSize` square.
std::vector<std::uint8_t> drawLandmarks(const FaceSearch& search);

}  // namespace fdp::detect
