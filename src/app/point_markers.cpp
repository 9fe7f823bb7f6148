#include "point_markers.h"

#include "document/document.h"
#include "document/lip_session.h"

namespace fdp {

namespace {

glm::vec3 toVec(const Position& p) { return {p.x, p.y, p.z}; }

}  // namespace

std::vector<render::Marker> pointMarkers(const Document& document)
{
    std::vector<render::Marker> markers;
    const FeaturePointId current = document.currentPoint();
    const FeaturePoint* currentPoint = nullptr;
    for (const FeaturePoint& p : document.points().points) {
        if (p.id() == current) {
            currentPoint = &p;
            continue;
        }
        const render::MarkerKind kind =
            document.needsAttention(p.id()) ? render::MarkerKind::Attention : render::MarkerKind::Defined;
        markers.push_back({toVec(p.position), kind, formatFeaturePointId(p.id())});
    }
    // Drawn last, so they are on top of the others.
    if (currentPoint)
        markers.push_back({toVec(currentPoint->position), render::MarkerKind::Current, formatFeaturePointId(current)});
    if (const std::optional<VertexRef> candidate = document.candidate()) {
        if (const std::optional<Position> at = document.vertexPosition(*candidate))
            markers.push_back({toVec(*at), render::MarkerKind::Candidate, formatFeaturePointId(current)});
    }
    return markers;
}

std::vector<render::Marker> lipMarkers(const Document& document, const std::function<bool(const glm::vec3&)>& shown,
                                       const std::vector<std::vector<glm::vec3>>* posed)
{
    std::vector<render::Marker> markers;
    const LipSession* lips = document.lips();
    const LipClassification* c = lips->classification();
    const vrml::Scene* scene = document.scene();
    if (!lips->isActive() || !c || !scene)
        return markers;
    const auto positionOf = [scene, posed](const LipVertexClass& v) {
        const std::vector<glm::vec3>& neutral = scene->surfaces[std::size_t(v.surface)].positions;
        const std::size_t s = std::size_t(v.surface);
        const bool moved = posed && s < posed->size() && (*posed)[s].size() == neutral.size();
        return moved ? (*posed)[s][std::size_t(v.vertex)] : neutral[std::size_t(v.vertex)];
    };
    markers.reserve(c->vertices.size() + lips->selection().size());
    for (std::size_t i = 0; i < c->vertices.size(); ++i) {
        if (shown && !shown(positionOf(c->vertices[i])))
            continue;
        const render::MarkerKind kind = lips->isUndecided(int(i))             ? render::MarkerKind::LipDoubtful
                                        : lips->assignment()[i] == Lip::Upper ? render::MarkerKind::LipUpper
                                                                              : render::MarkerKind::LipLower;
        markers.push_back({positionOf(c->vertices[i]), kind, {}});
    }
    for (int i : lips->selection())
        if (!shown || shown(positionOf(c->vertices[std::size_t(i)])))
            markers.push_back({positionOf(c->vertices[std::size_t(i)]), render::MarkerKind::Selected, {}});
    return markers;
}

}  // namespace fdp
