#include "face_search.h"

#include "detect/offscreen_view.h"
#include "image/png_io.h"
#include "vrml/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fdp::detect {

namespace {

struct Orientation {
    glm::vec3 front;  // the way the face would look
    glm::vec3 up;     // the face's up, the camera's up
};

// The search views: the face looking along each axis, its up along each of the four axes across it. The first six
// are the usual exports (Y-up facing +z, Blender's Z-up facing -y, facing -z, Z-up facing +y, and the sides), so a
// clear face there ends the search early.
std::vector<Orientation> searchOrientations()
{
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    const std::array<std::pair<glm::vec3, std::array<glm::vec3, 4>>, 6> axes = {{
        {z, {y, -y, x, -x}},
        {-y, {z, -z, x, -x}},
        {-z, {y, -y, x, -x}},
        {y, {z, -z, x, -x}},
        {x, {y, -y, z, -z}},
        {-x, {y, -y, z, -z}},
    }};
    std::vector<Orientation> out;
    for (int turn = 0; turn < 4; ++turn)
        for (const auto& [front, ups] : axes)
            out.push_back({front, ups[std::size_t(turn)]});
    return out;
}

glm::vec2 meanOf(const FaceLandmarks& face, std::span<const int> indices)
{
    glm::vec2 sum(0.0f);
    for (int i : indices)
        sum += face.points[std::size_t(i)];
    return sum / float(indices.size());
}

struct FaceFrame {
    glm::vec3 centre, front, up, left;
    float eyeToChin;
};

// The face's frame in the world from a detection: the eye corners give its left, the eyes over the mouth corners
// its up, tilted forward by `tilt` radians (the eyes lie deeper than the mouth: a face looking straight ahead has
// its eyes-to-mouth line leaning back). Every landmark used is on the skin, not on an eyeball behind the lids.
std::optional<FaceFrame> faceFrame(const OffscreenView& view, const FaceLandmarks& face, float tilt)
{
    std::array<glm::vec3, 7> at;
    static constexpr std::array<int, 7> ids = {36, 39, 42, 45, 48, 54, 8};
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const std::optional<glm::vec3> p = view.surfacePoint(face.points[std::size_t(ids[i])], i == 6 ? 8 : 3);
        if (!p)
            return std::nullopt;
        at[i] = *p;
    }
    const glm::vec3 eyeR = 0.5f * (at[0] + at[1]), eyeL = 0.5f * (at[2] + at[3]);
    const glm::vec3 eyeMid = 0.5f * (eyeR + eyeL), mouthMid = 0.5f * (at[4] + at[5]);
    const glm::vec3 across = eyeL - eyeR;
    glm::vec3 up = eyeMid - mouthMid;
    if (glm::length(across) <= 0.0f || glm::length(up) <= 0.0f)
        return std::nullopt;
    FaceFrame f;
    f.left = glm::normalize(across);
    up -= f.left * glm::dot(up, f.left);
    if (glm::length(up) <= 1e-6f * glm::length(across))
        return std::nullopt;
    up = glm::normalize(up);
    glm::vec3 front = glm::cross(f.left, up);
    // The face looks at the camera that saw it; a frame facing away would come from landmarks on a mirror image.
    if (glm::dot(front, view.camera().eye() - eyeMid) <= 0.0f)
        return std::nullopt;
    f.up = std::cos(tilt) * up + std::sin(tilt) * front;
    f.front = glm::cross(f.left, f.up);
    f.centre = 0.5f * (eyeMid + mouthMid);
    f.eyeToChin = glm::length(eyeMid - at[6]);
    return f;
}

render::Camera cameraFacing(const vrml::Bounds& bounds, const glm::vec3& front, const glm::vec3& up)
{
    render::Camera camera;
    camera.lookAlong(-front, up);
    camera.frame(bounds.min, bounds.max);
    return camera;
}

struct Found {
    FaceLandmarks face;
    render::Camera camera;
    render::RenderMode mode = render::RenderMode::Solid;
    std::vector<std::uint8_t> rgba;
};

// The best face of the view's last frame, nearest the image's centre among those at least half as clear.
std::optional<FaceLandmarks> bestFace(const OffscreenView& view, const LandmarkModel& model, double threshold,
                                      int downscale)
{
    std::vector<FaceLandmarks> faces = model.find(view.grey(), threshold, downscale);
    if (faces.empty())
        return std::nullopt;
    return faces.front();
}

// FDP_DETECT_DEBUG=DIR writes every view drawn, with its best face, into DIR (for tuning the search).
void debugView(const OffscreenView& view, const std::optional<FaceLandmarks>& face, const char* what)
{
    static const char* dir = std::getenv("FDP_DETECT_DEBUG");
    static int counter = 0;
    if (!dir || !*dir)
        return;
    FaceSearch s;
    s.imageSize = view.size();
    s.rgba = view.rgba();
    if (face)
        s.face = *face;
    image::TextureImage image{view.size(), view.size(), face ? drawLandmarks(s) : view.rgba()};
    char name[64];
    std::snprintf(name, sizeof name, "/%02d-%s-%.2f.png", counter++, what, face ? face->score : -9.0);
    image::writePngFile(dir + std::string(name), image);
}

std::string describeTried(int views, bool textured)
{
    return std::to_string(views) + " views (the model seen along each of its 6 axes, each turned 4 ways), in clay" +
           (textured ? std::string(" and textured") : std::string()) + " shading";
}

}  // namespace

float frameTilt(const FdpFile& points)
{
    const auto at = [&](int group, int index) -> std::optional<glm::vec3> {
        const FeaturePoint* p = points.find({group, index});
        return p ? std::optional(glm::vec3(p->position.x, p->position.y, p->position.z)) : std::nullopt;
    };
    const auto r0 = at(3, 12), r1 = at(3, 8), l0 = at(3, 11), l1 = at(3, 7), m0 = at(8, 3), m1 = at(8, 4);
    if (!r0 || !r1 || !l0 || !l1 || !m0 || !m1)
        return 0.3f;
    const glm::vec3 up = 0.25f * (*r0 + *r1 + *l0 + *l1) - 0.5f * (*m0 + *m1);
    // The lean back about the face's left (x): up has y and -z parts.
    return std::atan2(-up.z, up.y);
}

namespace {

// One search: its views, its progress, what it found so far.
class Search {
public:
    Search(const vrml::Scene& scene, std::span<const image::TextureImage> textures, const LandmarkModel& model,
           const SearchOptions& options, std::string* error)
        : m_scene(scene), m_textures(textures), m_model(model), m_options(options), m_error(error),
          m_bounds(scene.bounds(true)), m_textured(std::any_of(scene.surfaces.begin(), scene.surfaces.end(),
                                                               [](const vrml::Surface& s) { return s.hasTexture; })),
          m_steps(int(searchOrientations().size()) + options.closeUpRounds * (m_textured ? 2 : 1))
    {
        m_out.tried = describeTried(0, false);
    }

    FaceSearch run()
    {
        if (m_bounds.empty)
            return std::move(m_out);
        const std::optional<Found> first = searchViews();
        m_out.tried = describeTried(m_out.viewsDrawn, false);
        if (!first)
            return std::move(m_out);
        const std::optional<Found> kept = closeUps(*first);
        m_out.tried = describeTried(m_out.viewsDrawn, m_textured);
        if (kept)
            finish(*kept);
        return std::move(m_out);
    }

private:
    // Step `what` begins; false when the caller cancelled.
    bool advance(const std::string& what)
    {
        ++m_step;
        if (m_options.progress && !m_options.progress(float(m_step) / float(m_steps), what)) {
            m_out.cancelled = true;
            return false;
        }
        return true;
    }

    // The axis views, until a clear face or the best of all.
    std::optional<Found> searchViews()
    {
        m_search = OffscreenView::create(m_scene, m_textures, m_options.searchSize, m_error);
        if (!m_search)
            return std::nullopt;
        std::optional<Found> found;
        for (const Orientation& o : searchOrientations()) {
            if (!advance("Looking for the face"))
                return std::nullopt;
            if (!m_search->draw(cameraFacing(m_bounds, o.front, o.up), render::RenderMode::Solid))
                continue;
            ++m_out.viewsDrawn;
            const std::optional<FaceLandmarks> face = bestFace(*m_search, m_model, m_options.threshold, 1);
            debugView(*m_search, face, "search");
            if (face && (!found || face->score > found->face.score))
                found = Found{*face, m_search->camera(), render::RenderMode::Solid, {}};
            if (found && found->face.score >= m_options.clearScore)
                break;
        }
        return found;
    }

    // The close-ups, each looking straight at the face frame the one before gave; the clearest is kept.
    std::optional<Found> closeUps(const Found& first)
    {
        m_close = OffscreenView::create(m_scene, m_textures, m_options.closeUpSize, m_error);
        if (!m_close || !m_search->draw(first.camera, first.mode))
            return std::nullopt;
        std::optional<FaceFrame> frame = faceFrame(*m_search, first.face, m_options.tilt);
        std::optional<Found> kept;
        for (int round = 0; frame && round < m_options.closeUpRounds; ++round) {
            const std::optional<Found> best = closeUp(*frame);
            if (!best)
                break;
            m_close->draw(best->camera, best->mode);
            if (std::optional<FaceFrame> next = faceFrame(*m_close, best->face, m_options.tilt))
                frame = next;
            if (!kept || best->face.score > kept->face.score)
                kept = best;
        }
        return kept;
    }

    // One close-up on `frame`, in each shading the model has; the clearer detection.
    std::optional<Found> closeUp(const FaceFrame& frame)
    {
        render::Camera camera = cameraFacing(m_bounds, frame.front, frame.up);
        // Orthographic, as a portrait taken with a long lens: no perspective to swell the nose.
        camera.setProjection(render::Projection::Orthographic);
        camera.focus(frame.centre, m_options.closeUpRadius * frame.eyeToChin);
        std::optional<Found> best;
        for (render::RenderMode mode : {render::RenderMode::Solid, render::RenderMode::Textured}) {
            if (mode == render::RenderMode::Textured && !m_textured)
                continue;
            if (!advance("Framing the face"))
                return std::nullopt;
            if (!m_close->draw(camera, mode))
                continue;
            ++m_out.viewsDrawn;
            const std::optional<FaceLandmarks> face = bestFace(*m_close, m_model, m_options.threshold, 2);
            debugView(*m_close, face, mode == render::RenderMode::Solid ? "clay" : "textured");
            if (face && (!best || face->score > best->face.score))
                best = Found{*face, camera, mode, m_close->rgba()};
        }
        return best;
    }

    // The kept close-up drawn again (its depth serves the landmarks), its face frame and landmarks on the mesh.
    void finish(const Found& kept)
    {
        m_close->draw(kept.camera, kept.mode);
        const std::optional<FaceFrame> frame = faceFrame(*m_close, kept.face, m_options.tilt);
        if (!frame)
            return;
        m_out.found = true;
        m_out.camera = kept.camera;
        m_out.mode = kept.mode;
        m_out.imageSize = m_options.closeUpSize;
        m_out.rgba = kept.rgba;
        m_out.face = kept.face;
        m_out.front = frame->front;
        m_out.up = frame->up;
        m_out.left = frame->left;
        for (const LandmarkPoint& p : landmarkPoints()) {
            const glm::vec2 pixel = meanOf(m_out.face, p.landmarks);
            const std::optional<glm::vec3> at = m_close->surfacePoint(pixel, p.tag == LandmarkTag::Silhouette ? 10 : 3);
            if (!at)
                continue;
            m_out.hits.push_back({p.id, *at, m_close->ray(pixel), p.tag, p.pupil, !m_close->surfacePoint(pixel, 0)});
        }
    }

    const vrml::Scene& m_scene;
    std::span<const image::TextureImage> m_textures;
    const LandmarkModel& m_model;
    const SearchOptions& m_options;
    std::string* m_error;
    const vrml::Bounds m_bounds;
    const bool m_textured;
    const int m_steps;
    int m_step = 0;
    std::unique_ptr<OffscreenView> m_search, m_close;
    FaceSearch m_out;
};

}  // namespace

FaceSearch searchFace(const vrml::Scene& scene, std::span<const image::TextureImage> textures,
                      const LandmarkModel& model, const SearchOptions& options, std::string* error)
{
    return Search(scene, textures, model, options, error).run();
}

std::vector<std::uint8_t> drawLandmarks(const FaceSearch& search)
{
    std::vector<std::uint8_t> image = search.rgba;
    const int size = search.imageSize;
    if (image.size() != std::size_t(size) * std::size_t(size) * 4)
        return image;
    const auto put = [&](int x, int y, std::array<std::uint8_t, 3> c) {
        if (x < 0 || y < 0 || x >= size || y >= size)
            return;
        std::uint8_t* p = image.data() + (std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4;
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
        p[3] = 255;
    };
    const FaceLandmarks& f = search.face;
    for (int x = int(f.left); x < int(f.right); ++x) {
        put(x, int(f.top), {255, 255, 255});
        put(x, int(f.bottom) - 1, {255, 255, 255});
    }
    for (int y = int(f.top); y < int(f.bottom); ++y) {
        put(int(f.left), y, {255, 255, 255});
        put(int(f.right) - 1, y, {255, 255, 255});
    }
    std::array<std::array<std::uint8_t, 3>, 68> colours;
    colours.fill({255, 255, 255});
    for (const LandmarkPoint& p : landmarkPoints())
        for (int i : p.landmarks)
            colours[std::size_t(i)] = p.tag == LandmarkTag::Definition ? std::array<std::uint8_t, 3>{60, 220, 90}
                                      : p.tag == LandmarkTag::Near     ? std::array<std::uint8_t, 3>{250, 210, 40}
                                                                       : std::array<std::uint8_t, 3>{255, 140, 40};
    const int r = std::max(2, size / 250);
    for (std::size_t i = 0; i < 68; ++i) {
        const int cx = int(f.points[i].x), cy = int(f.points[i].y);
        for (int dy = -r - 1; dy <= r + 1; ++dy)
            for (int dx = -r - 1; dx <= r + 1; ++dx) {
                const int d2 = dx * dx + dy * dy;
                if (d2 <= r * r)
                    put(cx + dx, cy + dy, colours[i]);
                else if (d2 <= (r + 1) * (r + 1))
                    put(cx + dx, cy + dy, {0, 0, 0});
            }
    }
    return image;
}

}  // namespace fdp::detect
