#include "face_motion.h"

#include "face_fdp.h"
#include "face_motion_parts.h"

#include <thread>

namespace fdp::facegen {

namespace detail {

MotionContext::MotionContext(const FaceModel& m, const Anatomy& anatomy)
    : model(m), a(anatomy), shape(anatomy), place(m.options, anatomy),
      units(motion::measureFapUnits(toFdpFile(m, "face")))
{
    head.resize(m.surfaces.size());
    for (std::size_t s = 0; s < m.surfaces.size(); ++s) {
        head[s].reserve(m.surfaces[s].positions.size());
        for (const glm::vec3& p : m.surfaces[s].positions)
            head[s].push_back(place.unplace(p));
    }
    // The mouth line through its points: the middle between 2.2 and 2.3 (lowered with FaceOptions::upperLipDip,
    // as the generator lowers it), the inner corners level with the line outside them.
    mouthMiddleY = 0.5f * (point("2.2").y + point("2.3").y);
    mouthCornerY = 0.5f * (point("2.4").y + point("2.5").y);
    cornerX = std::max(0.5f * (point("8.3").x - point("8.4").x), 0.5f);
    innerX = std::clamp(0.5f * (point("2.4").x - point("2.5").x), 0.3f, cornerX);
    upperLipHeight = std::max(point("8.1").y - mouthLineY(0.0f), 0.2f);
    lowerLipHeight = std::max(mouthLineY(0.0f) - point("8.2").y, 0.2f);
    mouthZ = point("2.2").z;
}

glm::vec3 MotionContext::point(const std::string& id) const
{
    const Landmark* l = model.landmark(id);
    if (!l || std::size_t(l->surface) >= head.size() || std::size_t(l->vertex) >= head[std::size_t(l->surface)].size())
        return glm::vec3(0.0f);
    return head[std::size_t(l->surface)][std::size_t(l->vertex)];
}

float MotionContext::amount(const motion::FapInfo& fap) const
{
    if (fap.unit == motion::FapUnit::AU)
        return float(double(fap.fullValue) * units.au);
    return float(double(fap.fullValue) * units.of(fap.unit) / double(place.unit));
}

float MotionContext::mouthLineY(float x) const
{
    const float s = x / std::max(innerX, 1e-3f);
    const float q = std::abs(s) < 1.0f ? (1.0f - s * s) * (1.0f - s * s) : 0.0f;
    return mouthCornerY + (mouthMiddleY - mouthCornerY) * q;
}

}  // namespace detail

namespace {

// The drafts (head centimetres) placed with the face's pose, small offsets dropped, in FAP order.
motion::MotionSet assemble(const detail::MotionContext& c, std::vector<detail::TargetDraft>&& drafts)
{
    motion::MotionSet set;
    for (const FaceSurface& s : c.model.surfaces)
        set.surfaces.push_back({s.name, s.positions.size()});
    const float minOffset = 1e-7f * c.place.unit * detail::kHeadHeightCm;  // of the head's height
    for (detail::TargetDraft& d : drafts) {
        motion::MorphTarget t;
        t.fap = d.fap;
        t.value = motion::findFap(d.fap)->fullValue;
        std::sort(d.surfaces.begin(), d.surfaces.end(),
                  [](const motion::SurfaceDisplacement& x, const motion::SurfaceDisplacement& y) {
                      return x.surface < y.surface;
                  });
        for (motion::SurfaceDisplacement& s : d.surfaces) {
            motion::SurfaceDisplacement placed;
            placed.surface = s.surface;
            for (std::size_t i = 0; i < s.vertices.size(); ++i) {
                const glm::vec3 o = c.place.placeOffset(s.offsets[i]);
                if (glm::length(o) > minOffset) {
                    placed.vertices.push_back(s.vertices[i]);
                    placed.offsets.push_back(o);
                }
            }
            if (!placed.vertices.empty())
                t.surfaces.push_back(std::move(placed));
        }
        if (!t.surfaces.empty())
            set.targets.push_back(std::move(t));
    }
    std::sort(set.targets.begin(), set.targets.end(),
              [](const motion::MorphTarget& x, const motion::MorphTarget& y) { return x.fap < y.fap; });
    return set;
}

}  // namespace

std::vector<int> unexpressedFaps() { return {29, 30}; }

motion::MotionSet generateMotion(const FaceModel& model)
{
    if (model.surfaces.size() != std::size_t(detail::kSurfaceCount) ||
        model.skinParts.size() != model.surfaces[0].positions.size())
        return {};
    detail::Anatomy anatomy = detail::makeAnatomy(model.options.variant);
    if (model.options.upperLipDip > 0.0f)
        anatomy.mouthDip = std::min(model.options.upperLipDip, 1.0f);
    const detail::MotionContext c(model, anatomy);
    if (!c.units.valid)
        return {};

    // Each region writes only its own drafts, so the result does not depend on the thread count.
    using Region = void (*)(const detail::MotionContext&, std::vector<detail::TargetDraft>&);
    const Region regions[] = {detail::addJawMotion,  detail::addLipMotion,    detail::addEyeMotion,
                              detail::addFaceMotion, detail::addTongueMotion, detail::addHeadMotion};
    constexpr std::size_t kRegions = std::size(regions);
    std::vector<std::vector<detail::TargetDraft>> parts(kRegions);
    if (model.vertexCount() < 20000 || std::thread::hardware_concurrency() < 2) {
        for (std::size_t r = 0; r < kRegions; ++r)
            regions[r](c, parts[r]);
    } else {
        std::vector<std::thread> pool;
        for (std::size_t r = 0; r < kRegions; ++r)
            pool.emplace_back([&, r] { regions[r](c, parts[r]); });
        for (std::thread& t : pool)
            t.join();
    }
    std::vector<detail::TargetDraft> drafts;
    for (std::vector<detail::TargetDraft>& p : parts)
        for (detail::TargetDraft& d : p)
            drafts.push_back(std::move(d));
    return assemble(c, std::move(drafts));
}

}  // namespace fdp::facegen
