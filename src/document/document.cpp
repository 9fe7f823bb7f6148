#include "document.h"

#include "commands/point_commands.h"
#include "fdp/model_geometry.h"
#include "lip_session.h"

#include <QDir>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>

namespace fdp {

namespace {

FeaturePointId firstStandardPoint() { return standardFeaturePoints().front().id; }

}  // namespace

Document::Document(QObject* parent)
    : QObject(parent), m_undo(new QUndoStack(this)), m_lips(new LipSession(this)), m_current(firstStandardPoint()),
      m_order(standardOrder()), m_profile(PointProfile::allStandard())
{}

Document::~Document() = default;

// --- the model ---------------------------------------------------------------------------------------------

void Document::setModel(std::shared_ptr<const LoadedModel> model)
{
    m_model = std::move(model);
    m_hidden.assign(std::size_t(surfaceCount()), false);
    m_isolated = -1;
    m_pointsPath.clear();
    m_readDiagnostics.clear();
    m_rematch = {};
    m_openDroppedLines = false;
    emit sceneReplaced();
    emit pointsPathChanged(m_pointsPath);
    resetPoints({}, {});
}

QString Document::path() const { return m_model ? QString::fromStdString(m_model->path) : QString(); }

int Document::surfaceCount() const { return m_model ? int(m_model->scene.surfaces.size()) : 0; }

std::optional<Position> Document::vertexPosition(VertexRef vertex) const
{
    if (!m_model || vertex.surface < 0 || vertex.surface >= surfaceCount() || vertex.vertex < 0)
        return std::nullopt;
    const auto& positions = m_model->scene.surfaces[std::size_t(vertex.surface)].positions;
    if (std::size_t(vertex.vertex) >= positions.size())
        return std::nullopt;
    const glm::vec3& p = positions[std::size_t(vertex.vertex)];
    return Position{p.x, p.y, p.z};
}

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

// --- the points file ---------------------------------------------------------------------------------------

QString Document::defaultPointsPath(const QString& modelPath)
{
    if (modelPath.isEmpty())
        return {};
    QString base = modelPath;
    for (const char* suffix : {".wrl.gz", ".wrz", ".wrl", ".vrml.gz", ".vrml", ".gz"}) {
        if (base.endsWith(QLatin1String(suffix), Qt::CaseInsensitive)) {
            base.chop(int(qstrlen(suffix)));
            return base + QStringLiteral(".fdp");
        }
    }
    const QFileInfo info(modelPath);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".fdp"));
}

namespace {

// Suffixes of the models fdpedit opens, most specific first.
constexpr const char* kModelSuffixes[] = {".wrl.gz", ".wrz", ".wrl", ".vrml.gz", ".vrml", ".obj",
                                          ".gltf",   ".glb", ".fbx", ".dae",     ".ply",  ".stl"};

QString existingModel(const QDir& dir, const QString& name)
{
    if (name.isEmpty())
        return {};
    if (QFileInfo(dir.filePath(name)).isFile() && !name.endsWith(QLatin1String(".fdp"), Qt::CaseInsensitive))
        return QFileInfo(dir.filePath(name)).absoluteFilePath();
    for (const char* suffix : kModelSuffixes) {
        const QFileInfo candidate(dir.filePath(name + QLatin1String(suffix)));
        if (candidate.isFile())
            return candidate.absoluteFilePath();
    }
    return {};
}

// The model named by a header line's rest: "C:\My Documents\face.wrl 0 0 0 0 0 0" -> "face.wrl".
QString headerModelName(const std::string& headerRest)
{
    QStringList words = QString::fromStdString(headerRest).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (int numbers = 0; numbers < 6 && !words.isEmpty(); ++numbers) {
        bool isNumber = false;
        words.back().toDouble(&isNumber);
        if (!isNumber)
            break;
        words.removeLast();
    }
    QString name = words.join(QLatin1Char(' '));
    name = name.mid(int(std::max(name.lastIndexOf(QLatin1Char('/')), name.lastIndexOf(QLatin1Char('\\')))) + 1);
    return name;
}

}  // namespace

QString Document::modelForPoints(const QString& pointsPath)
{
    const QFileInfo points(pointsPath);
    const ReadResult read = readFdpFile(pointsPath.toStdString());
    if (QString named = existingModel(points.dir(), headerModelName(read.file.headerRest)); !named.isEmpty())
        return named;
    return existingModel(points.dir(), points.completeBaseName());
}

bool Document::openPoints(const QString& path, QString* error)
{
    if (!m_model) {
        if (error)
            *error = tr("Open a model before its feature points.");
        return false;
    }
    ReadResult read = readFdpFile(path.toStdString());
    if (!read.loaded) {
        if (error)
            *error = read.diagnostics.empty() ? tr("Cannot read %1.").arg(path)
                                              : QString::fromStdString(read.diagnostics.front().format());
        return false;
    }
    RematchResult matched = rematch(read.file, geometryOf(m_model->scene));
    m_readDiagnostics = std::move(read.diagnostics);
    m_rematch = std::move(matched.report);
    m_openDroppedLines = !read.dropped.empty();
    m_pointsPath = path;
    emit pointsPathChanged(m_pointsPath);
    resetPoints(std::move(matched.file), std::move(read.file));
    return true;
}

bool Document::savePoints(const QString& path, QString* error)
{
    FdpFile out = m_points;
    if (out.headerRest.empty() && m_model)
        out.headerRest = QFileInfo(path).completeBaseName().toStdString() + " 0 0 0 0 0 0";
    if (m_model)
        out.surfaces = surfaceRecords(geometryOf(m_model->scene));
    std::string message;
    if (!writeFdpFile(out, path.toStdString(), &message)) {
        if (error)
            *error = QString::fromStdString(message);
        return false;
    }
    const std::vector<FeaturePointId> wereChanged = changedPoints();
    m_points.headerRest = out.headerRest;
    m_points.surfaces = out.surfaces;
    m_saved = m_points;
    m_openDroppedLines = false;
    m_undo->setClean();
    if (m_pointsPath != path) {
        m_pointsPath = path;
        emit pointsPathChanged(m_pointsPath);
    }
    for (FeaturePointId id : wereChanged)
        emit pointChanged(id);
    updateModified();
    return true;
}

bool Document::restorePoints(FdpFile points, const QString& pointsPath)
{
    if (!m_model)
        return false;
    FdpFile onDisk;
    if (!pointsPath.isEmpty() && QFileInfo(pointsPath).isFile())
        if (ReadResult read = readFdpFile(pointsPath.toStdString()); read.loaded)
            onDisk = std::move(read.file);
    m_readDiagnostics.clear();
    m_rematch = {};
    m_openDroppedLines = false;
    m_pointsPath = pointsPath;
    emit pointsPathChanged(m_pointsPath);
    resetPoints(std::move(points), std::move(onDisk));
    return true;
}

bool Document::isModified() const { return m_modified; }

// --- the points --------------------------------------------------------------------------------------------

bool Document::needsAttention(FeaturePointId id) const
{
    const FeaturePoint* p = point(id);
    return p && !vertexPosition({p->surface, p->vertex});
}

PointState Document::pointState(FeaturePointId id) const
{
    if (!point(id))
        return PointState::Undefined;
    if (needsAttention(id))
        return PointState::NeedsAttention;
    return isChangedSinceSave(id) ? PointState::Changed : PointState::Defined;
}

bool Document::isChangedSinceSave(FeaturePointId id) const
{
    const FeaturePoint* now = m_points.find(id);
    const FeaturePoint* saved = m_saved.find(id);
    if (!now || !saved)
        return now != saved;
    return !(*now == *saved);
}

std::vector<FeaturePointId> Document::changedPoints() const
{
    std::vector<FeaturePointId> ids;
    for (const FeaturePoint& p : m_points.points)
        if (isChangedSinceSave(p.id()))
            ids.push_back(p.id());
    for (const FeaturePoint& p : m_saved.points)
        if (!m_points.find(p.id()))
            ids.push_back(p.id());
    std::sort(ids.begin(), ids.end(), [](FeaturePointId a, FeaturePointId b) {
        return unsigned(catalogueIndex(a)) < unsigned(catalogueIndex(b));
    });
    return ids;
}

std::optional<FeaturePointId> Document::pointAt(VertexRef vertex) const
{
    std::optional<FeaturePointId> found;
    for (const FeaturePoint& p : m_points.points) {
        if (p.surface == vertex.surface && p.vertex == vertex.vertex &&
            (!found || unsigned(catalogueIndex(p.id())) < unsigned(catalogueIndex(*found))))
            found = p.id();
    }
    return found;
}

std::optional<FeaturePoint> Document::pointOn(FeaturePointId id, VertexRef vertex) const
{
    const std::optional<Position> position = vertexPosition(vertex);
    if (!position || !findFeaturePoint(id))
        return std::nullopt;
    return FeaturePoint{id.group, id.index, *position, vertex.surface, vertex.vertex};
}

void Document::definePoint(FeaturePointId id, VertexRef vertex)
{
    const std::optional<FeaturePoint> value = pointOn(id, vertex);
    if (!value)
        return;
    const FeaturePoint* before = point(id);
    if (before && *before == *value)
        return;
    m_undo->push(new SetPointCommand(this, {id, before ? std::optional(*before) : std::nullopt, value}));
}

bool Document::definePoints(const std::vector<PointDefinition>& batch, const QString& text)
{
    std::vector<PointChange> changes;
    // What each point is after the definitions so far: a later definition of the same id starts from there.
    const auto valueSoFar = [this, &changes](FeaturePointId id) -> std::optional<FeaturePoint> {
        for (auto it = changes.rbegin(); it != changes.rend(); ++it)
            if (it->id == id)
                return it->after;
        const FeaturePoint* now = point(id);
        return now ? std::optional(*now) : std::nullopt;
    };
    for (const PointDefinition& definition : batch) {
        std::optional<FeaturePoint> value = pointOn(definition.id, definition.vertex);
        std::optional<FeaturePoint> before = value ? valueSoFar(definition.id) : std::nullopt;
        if (value && !(before && *before == *value))
            changes.push_back({definition.id, std::move(before), std::move(value)});
    }
    if (changes.empty())
        return false;
    m_undo->push(new SetPointsCommand(this, std::move(changes), text));
    return true;
}

void Document::clearPoint(FeaturePointId id)
{
    const FeaturePoint* before = point(id);
    if (!before)
        return;
    m_undo->push(new SetPointCommand(this, {id, *before, std::nullopt}));
}

void Document::applyPoint(FeaturePointId id, const std::optional<FeaturePoint>& value)
{
    auto& points = m_points.points;
    const auto it = std::find_if(points.begin(), points.end(), [id](const FeaturePoint& p) { return p.id() == id; });
    if (value) {
        if (it != points.end()) {
            *it = *value;
        } else {
            // Keep catalogue order, so the file and the panel agree.
            const auto at = std::find_if(points.begin(), points.end(), [id](const FeaturePoint& p) {
                return unsigned(catalogueIndex(p.id())) > unsigned(catalogueIndex(id));
            });
            points.insert(at, *value);
        }
    } else if (it != points.end()) {
        points.erase(it);
    }
    emit pointChanged(id);
    updateModified();
}

void Document::applyLipLists(std::vector<LipVertex> upper, std::vector<LipVertex> lower)
{
    m_points.upperLip = std::move(upper);
    m_points.lowerLip = std::move(lower);
    emit lipListsChanged();
    updateModified();
}

void Document::resetPoints(FdpFile points, FdpFile saved)
{
    m_points = std::move(points);
    m_saved = std::move(saved);
    m_undo->clear();
    m_candidate.reset();
    // The first flagged point, else the first open one, else the start of the order.
    FeaturePointId current = m_order.front();
    const auto flagged =
        std::find_if(m_order.begin(), m_order.end(), [this](FeaturePointId id) { return needsAttention(id); });
    if (flagged != m_order.end()) {
        current = *flagged;
    } else {
        const auto open = std::find_if(m_order.begin(), m_order.end(),
                                       [this](FeaturePointId id) { return m_profile.isRequired(id) && !point(id); });
        if (open != m_order.end())
            current = *open;
    }
    m_current = current;
    m_modified = !m_points.samePoints(m_saved) || m_openDroppedLines;
    emit pointsReset();
    emit currentPointChanged(m_current);
    emit candidateChanged();
    emit modifiedChanged(m_modified);
}

void Document::updateModified()
{
    const bool modified = !m_points.samePoints(m_saved) || m_openDroppedLines;
    if (modified == m_modified)
        return;
    m_modified = modified;
    emit modifiedChanged(m_modified);
}

// --- the workflow ------------------------------------------------------------------------------------------

void Document::setCurrentPoint(FeaturePointId id)
{
    if (!findFeaturePoint(id) || id == m_current)
        return;
    m_current = id;
    if (m_candidate) {
        m_candidate.reset();
        emit candidateChanged();
    }
    emit currentPointChanged(m_current);
}

void Document::setCandidate(VertexRef vertex)
{
    if (!vertexPosition(vertex) || m_candidate == vertex)
        return;
    m_candidate = vertex;
    emit candidateChanged();
}

void Document::clearCandidate()
{
    if (!m_candidate)
        return;
    m_candidate.reset();
    emit candidateChanged();
}

bool Document::acceptCandidate()
{
    if (!m_candidate)
        return false;
    const VertexRef vertex = *m_candidate;
    definePoint(m_current, vertex);
    clearCandidate();
    if (const std::optional<FeaturePointId> next = nextOpenPoint())
        setCurrentPoint(*next);
    return true;
}

std::vector<FeaturePointId> Document::standardOrder()
{
    std::vector<FeaturePointId> order;
    for (const FeaturePointInfo& info : standardFeaturePoints())
        order.push_back(info.id);
    return order;
}

void Document::setStepOrder(std::vector<FeaturePointId> order)
{
    std::vector<FeaturePointId> cleaned;
    for (FeaturePointId id : order)
        if (findFeaturePoint(id) && std::find(cleaned.begin(), cleaned.end(), id) == cleaned.end())
            cleaned.push_back(id);
    for (FeaturePointId id : standardOrder())
        if (std::find(cleaned.begin(), cleaned.end(), id) == cleaned.end())
            cleaned.push_back(id);
    if (cleaned == m_order)
        return;
    m_order = std::move(cleaned);
    emit stepOrderChanged();
}

void Document::goToNext()
{
    const auto it = std::find(m_order.begin(), m_order.end(), m_current);
    if (it == m_order.end() || it + 1 == m_order.end())
        setCurrentPoint(m_order.front());
    else
        setCurrentPoint(*(it + 1));
}

void Document::goToPrevious()
{
    const auto it = std::find(m_order.begin(), m_order.end(), m_current);
    if (it == m_order.end() || it == m_order.begin())
        setCurrentPoint(m_order.back());
    else
        setCurrentPoint(*(it - 1));
}

std::optional<FeaturePointId> Document::nextOpenPoint() const
{
    const auto here = std::find(m_order.begin(), m_order.end(), m_current);
    const std::size_t start = here == m_order.end() ? m_order.size() - 1 : std::size_t(here - m_order.begin());
    for (std::size_t step = 1; step <= m_order.size(); ++step) {
        const FeaturePointId id = m_order[(start + step) % m_order.size()];
        if (id == m_current)
            continue;
        if (m_profile.isRequired(id) && (!point(id) || needsAttention(id)))
            return id;
    }
    return std::nullopt;
}

void Document::setProfile(PointProfile profile)
{
    m_profile = std::move(profile);
    emit profileChanged();
}

int Document::requiredDefinedCount() const
{
    return int(std::count_if(m_profile.required.begin(), m_profile.required.end(),
                             [this](FeaturePointId id) { return point(id) && !needsAttention(id); }));
}

}  // namespace fdp
