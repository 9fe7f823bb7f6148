#include "point_markers.h"

#include "document/document.h"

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

}  // namespace fdp
