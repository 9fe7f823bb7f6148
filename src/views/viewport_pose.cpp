// ViewportWidget's posing (viewport_widget.h, setPosedPositions): kept apart from the view's navigation and picking.
#include "viewport_widget.h"

#include "document/document.h"

namespace fdp {

void ViewportWidget::setPosedPositions(std::vector<std::vector<glm::vec3>> positions,
                                       std::vector<render::Marker> poseMarkers)
{
    if (positions.empty() && m_posed.empty() && !m_poseDirty)
        return;
    m_posed = std::move(positions);
    m_poseMarkers = std::move(poseMarkers);
    m_poseDirty = true;
    if (isPosed())
        setHover({});
    update();
}

void ViewportWidget::uploadPose()
{
    if (!m_poseDirty || !m_renderer)
        return;
    m_poseDirty = false;
    const vrml::Scene* scene = m_document->scene();
    if (m_posed.empty() || !scene) {
        m_renderer->resetSurfacePositions();
        return;
    }
    for (std::size_t s = 0; s < m_posed.size() && s < scene->surfaces.size(); ++s)
        if (m_posed[s].size() == scene->surfaces[s].positions.size())
            m_renderer->setSurfacePositions(int(s), m_posed[s]);
}

}  // namespace fdp
