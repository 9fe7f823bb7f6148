#include "document.h"

namespace fdp {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::setModel(std::shared_ptr<const LoadedModel> model)
{
    m_model = std::move(model);
    m_hidden.assign(std::size_t(surfaceCount()), false);
    m_isolated = -1;
    emit sceneReplaced();
}

QString Document::path() const { return m_model ? QString::fromStdString(m_model->path) : QString(); }

int Document::surfaceCount() const { return m_model ? int(m_model->scene.surfaces.size()) : 0; }

void Document::setIsolatedSurface(int surface)
{
    if (surface >= surfaceCount() || surface < -1)
        surface = -1;
    if (surface == m_isolated)
        return;
    m_isolated = surface;
    emit visibilityChanged();
}

bool Document::isSurfaceHidden(int surface) const
{
    return surface >= 0 && std::size_t(surface) < m_hidden.size() && m_hidden[std::size_t(surface)];
}

void Document::setSurfaceHidden(int surface, bool hidden)
{
    if (surface < 0 || std::size_t(surface) >= m_hidden.size() || m_hidden[std::size_t(surface)] == hidden)
        return;
    m_hidden[std::size_t(surface)] = hidden;
    emit visibilityChanged();
}

void Document::showAllSurfaces()
{
    m_hidden.assign(m_hidden.size(), false);
    m_isolated = -1;
    emit visibilityChanged();
}

bool Document::isSurfaceVisible(int surface) const
{
    if (m_isolated >= 0)
        return surface == m_isolated;
    return !isSurfaceHidden(surface);
}

}  // namespace fdp
