// Document's live reload (document.h: reloadModel): kept apart from the rest of the document so each stays short.
#include "document.h"

#include "commands/point_commands.h"
#include "fdp/model_geometry.h"
#include "lip_session.h"

#include <QUndoStack>

#include <algorithm>
#include <map>
#include <string>
#include <utility>

namespace fdp {

namespace {

// Surfaces by name, the n-th surface of a name being (name, n): exporters often leave several unnamed.
std::map<std::pair<std::string, int>, int> surfacesByName(const vrml::Scene& scene)
{
    std::map<std::pair<std::string, int>, int> byName;
    std::map<std::string, int> seen;
    for (int i = 0; i < int(scene.surfaces.size()); ++i) {
        const std::string& name = scene.surfaces[std::size_t(i)].name;
        byName[{name, seen[name]++}] = i;
    }
    return byName;
}

}  // namespace

void Document::keepVisibilityByName(const vrml::Scene& before, const vrml::Scene& after)
{
    const std::vector<bool> hidden = m_hidden;
    const int isolated = m_isolated;
    m_hidden.assign(after.surfaces.size(), false);
    m_isolated = -1;
    const auto now = surfacesByName(after);
    for (const auto& [key, old] : surfacesByName(before)) {
        const auto it = now.find(key);
        if (it == now.end())
            continue;
        if (std::size_t(old) < hidden.size() && hidden[std::size_t(old)])
            m_hidden[std::size_t(it->second)] = true;
        if (old == isolated)
            m_isolated = it->second;
    }
}

RematchReport Document::reloadModel(std::shared_ptr<const LoadedModel> model)
{
    if (!m_model || !model)
        return {};
    const FdpFile before = m_points;
    // The points refer to the model on screen, not to the one the file's records describe: re-match from it.
    FdpFile current = m_points;
    current.surfaces = surfaceRecords(geometryOf(m_model->scene));
    RematchResult matched = rematch(current, geometryOf(model->scene));
    matched.file.surfaces = before.surfaces;
    keepVisibilityByName(m_model->scene, model->scene);
    m_model = std::move(model);
    m_reloading = true;
    emit sceneReplaced();
    m_undo->clear();
    m_candidate.reset();
    m_rematch = matched.report;
    // A point flagged now is what the artist must see first, as when a .fdp is opened on a re-modelled face.
    for (const PointMatch& m : m_rematch.points)
        if (m.outcome == MatchOutcome::NeedsRepositioning) {
            m_current = m.id;
            break;
        }
    if (!before.samePoints(matched.file))
        m_undo->push(new ReplacePointsCommand(this, before, std::move(matched.file),
                                              tr("Re-match points to the reloaded model")));
    else
        emit pointsReset();
    emit currentPointChanged(m_current);
    emit candidateChanged();
    m_reloading = false;
    return m_rematch;
}

void Document::applyPointSet(const FdpFile& points)
{
    const bool wasReloading = std::exchange(m_reloading, true);
    const FdpFile old = std::exchange(m_points, points);
    std::vector<FeaturePointId> changed;
    const auto differs = [&changed](const FdpFile& from, const FdpFile& to) {
        for (const FeaturePoint& p : from.points) {
            const FeaturePoint* q = to.find(p.id());
            if ((!q || !(*q == p)) && std::find(changed.begin(), changed.end(), p.id()) == changed.end())
                changed.push_back(p.id());
        }
    };
    differs(old, m_points);
    differs(m_points, old);
    for (FeaturePointId id : changed)
        emit pointChanged(id);
    if (old.upperLip != m_points.upperLip || old.lowerLip != m_points.lowerLip)
        emit lipListsChanged();
    emit pointsReset();
    m_reloading = wasReloading;
    updateModified();
}

}  // namespace fdp
