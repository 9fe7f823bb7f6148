#include "feature_point_model.h"

#include <QFont>
#include <QHash>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <algorithm>

namespace fdp {

namespace {

// internalId of a point row: its group's row + 1; group rows have 0.
constexpr quintptr kGroupRowId = 0;

const QColor kDimText(140, 143, 150);
const QColor kAccent(74, 163, 255);

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }

QString idText(FeaturePointId id) { return QString::fromStdString(formatFeaturePointId(id)); }

// Icons are drawn rather than shipped, at 1x and 2x, so they stay crisp on HiDPI screens.
template <typename Paint>
QIcon drawnIcon(int size, Paint paint)
{
    QIcon icon;
    for (int scale : {1, 2}) {
        QPixmap pixmap(size * scale, size * scale);
        pixmap.setDevicePixelRatio(scale);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        paint(p, qreal(size));
        p.end();
        icon.addPixmap(pixmap);
    }
    return icon;
}

QIcon pieIcon(double fraction, bool attention)
{
    static QHash<int, QIcon> cache;
    const int key = attention ? -1 : int(std::lround(fraction * 16));
    if (auto it = cache.constFind(key); it != cache.constEnd())
        return *it;
    const QIcon icon = drawnIcon(14, [&](QPainter& p, qreal s) {
        const QRectF r(1.5, 1.5, s - 3, s - 3);
        const QColor done = FeaturePointModel::stateColor(PointState::Defined);
        if (attention) {
            p.setPen(Qt::NoPen);
            p.setBrush(FeaturePointModel::stateColor(PointState::NeedsAttention));
            p.drawEllipse(r);
            return;
        }
        p.setPen(QPen(FeaturePointModel::stateColor(PointState::Undefined), 1.3));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(r);
        if (key > 0) {
            p.setPen(Qt::NoPen);
            p.setBrush(done);
            if (key >= 16)
                p.drawEllipse(r);
            else
                p.drawPie(r, 90 * 16, -key * 360);
        }
    });
    cache.insert(key, icon);
    return icon;
}

}  // namespace

QColor FeaturePointModel::stateColor(PointState state)
{
    switch (state) {
        case PointState::NeedsAttention: return QColor(255, 92, 92);
        case PointState::Changed: return QColor(242, 172, 48);
        case PointState::Defined: return QColor(76, 196, 106);
        case PointState::Undefined: break;
    }
    return QColor(118, 121, 128);
}

QString FeaturePointModel::stateText(PointState state)
{
    switch (state) {
        case PointState::NeedsAttention: return tr("Attention");
        case PointState::Changed: return tr("Changed");
        case PointState::Defined: return tr("Defined");
        case PointState::Undefined: break;
    }
    return tr("Undefined");
}

QIcon FeaturePointModel::stateIcon(PointState state)
{
    static QHash<int, QIcon> cache;
    if (auto it = cache.constFind(int(state)); it != cache.constEnd())
        return *it;
    const QColor colour = stateColor(state);
    const QIcon icon = drawnIcon(14, [&](QPainter& p, qreal s) {
        const QRectF r(2, 2, s - 4, s - 4);
        switch (state) {
            case PointState::Undefined:
                p.setPen(QPen(colour, 1.4));
                p.setBrush(Qt::NoBrush);
                p.drawEllipse(r);
                break;
            case PointState::Defined:
                p.setPen(Qt::NoPen);
                p.setBrush(colour);
                p.drawEllipse(r);
                break;
            case PointState::Changed:
                // Amber with a dark centre: the "unsaved" dot editors use.
                p.setPen(Qt::NoPen);
                p.setBrush(colour);
                p.drawEllipse(r);
                p.setBrush(QColor(40, 30, 10));
                p.drawEllipse(QPointF(s / 2, s / 2), s * 0.14, s * 0.14);
                break;
            case PointState::NeedsAttention: {
                p.setPen(Qt::NoPen);
                p.setBrush(colour);
                p.drawEllipse(QRectF(1, 1, s - 2, s - 2));
                p.setPen(QPen(Qt::white, 1.8, Qt::SolidLine, Qt::RoundCap));
                p.drawLine(QPointF(s / 2, s * 0.27), QPointF(s / 2, s * 0.56));
                p.drawPoint(QPointF(s / 2, s * 0.75));
                break;
            }
        }
    });
    cache.insert(int(state), icon);
    return icon;
}

QIcon FeaturePointModel::issueIcon(bool error)
{
    static QIcon icons[2];
    QIcon& icon = icons[error ? 1 : 0];
    if (icon.isNull()) {
        const QColor colour = error ? stateColor(PointState::NeedsAttention) : stateColor(PointState::Changed);
        icon = drawnIcon(14, [&](QPainter& p, qreal s) {
            QPainterPath triangle;
            triangle.moveTo(s / 2, 1.5);
            triangle.lineTo(s - 1, s - 1.5);
            triangle.lineTo(1, s - 1.5);
            triangle.closeSubpath();
            p.setPen(Qt::NoPen);
            p.setBrush(colour);
            p.drawPath(triangle);
            p.setPen(QPen(QColor(30, 20, 20), 1.6, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(s / 2, s * 0.4), QPointF(s / 2, s * 0.62));
            p.drawPoint(QPointF(s / 2, s * 0.8));
        });
    }
    return icon;
}

QString FeaturePointModel::groupTitle(int group)
{
    QString name = qs(groupName(group));
    if (!name.isEmpty())
        name[0] = name[0].toUpper();
    return name;
}

QString FeaturePointModel::sideText(FaceSide side)
{
    switch (side) {
        case FaceSide::Left: return tr("left");
        case FaceSide::Right: return tr("right");
        case FaceSide::Midline: return tr("midline");
        case FaceSide::Unknown: break;
    }
    return {};
}

FeaturePointModel::FeaturePointModel(Document* document, QObject* parent)
    : QAbstractItemModel(parent), m_document(document), m_current(document->currentPoint())
{
    rebuild();
    connect(m_document, &Document::pointsReset, this, [this] {
        beginResetModel();
        rebuild();
        endResetModel();
    });
    connect(m_document, &Document::pointChanged, this, &FeaturePointModel::onPointChanged);
    connect(m_document, &Document::currentPointChanged, this, &FeaturePointModel::onCurrentPointChanged);
    // Saving turns every Changed into Defined; a profile changes what is required and the counts.
    connect(m_document, &Document::modifiedChanged, this, &FeaturePointModel::refreshAll);
    connect(m_document, &Document::profileChanged, this, &FeaturePointModel::refreshAll);
}

void FeaturePointModel::rebuild()
{
    m_groups.clear();
    for (int g = kFirstGroup; g <= kLastStandardGroup; ++g)
        m_groups.push_back({g, {}});
    for (const FeaturePointInfo& info : standardFeaturePoints())
        m_groups[std::size_t(info.id.group - kFirstGroup)].points.push_back(info.id);
    const auto& points = m_document->points().points;
    if (std::any_of(points.begin(), points.end(), [](const FeaturePoint& p) { return p.group == kVisageGroup; })) {
        Group visage{kVisageGroup, {}};
        for (const FeaturePointInfo& info : allFeaturePoints())
            if (info.id.group == kVisageGroup)
                visage.points.push_back(info.id);
        m_groups.push_back(std::move(visage));
    }
    m_current = m_document->currentPoint();
}

void FeaturePointModel::addVisageGroupIfNeeded()
{
    if (groupRow(kVisageGroup) >= 0)
        return;
    const int row = int(m_groups.size());
    beginInsertRows({}, row, row);
    Group visage{kVisageGroup, {}};
    for (const FeaturePointInfo& info : allFeaturePoints())
        if (info.id.group == kVisageGroup)
            visage.points.push_back(info.id);
    m_groups.push_back(std::move(visage));
    endInsertRows();
}

int FeaturePointModel::groupRow(int group) const
{
    for (std::size_t i = 0; i < m_groups.size(); ++i)
        if (m_groups[i].number == group)
            return int(i);
    return -1;
}

void FeaturePointModel::onPointChanged(FeaturePointId id)
{
    if (id.group == kVisageGroup && m_document->point(id))
        addVisageGroupIfNeeded();
    refreshPoint(id);
}

void FeaturePointModel::onCurrentPointChanged(FeaturePointId id)
{
    const FeaturePointId previous = m_current;
    m_current = id;
    refreshPoint(previous);
    refreshPoint(id);
}

void FeaturePointModel::refreshPoint(FeaturePointId id)
{
    const QModelIndex first = indexOf(id, 0);
    if (!first.isValid())
        return;
    emit dataChanged(first, first.siblingAtColumn(ColumnCount - 1));
    refreshGroup(first.parent().row());
}

void FeaturePointModel::refreshGroup(int row)
{
    const QModelIndex group = index(row, 0);
    emit dataChanged(group, group.siblingAtColumn(ColumnCount - 1));
}

void FeaturePointModel::refreshAll()
{
    for (int row = 0; row < int(m_groups.size()); ++row) {
        const QModelIndex group = index(row, 0);
        const int n = rowCount(group);
        if (n > 0)
            emit dataChanged(index(0, 0, group), index(n - 1, ColumnCount - 1, group));
        refreshGroup(row);
    }
}

void FeaturePointModel::setValidation(const ValidationReport& report)
{
    m_validation = report;
    refreshAll();
}

QModelIndex FeaturePointModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0)
        return {};
    if (!parent.isValid())
        return row < int(m_groups.size()) ? createIndex(row, column, kGroupRowId) : QModelIndex();
    if (parent.internalId() != kGroupRowId || parent.row() >= int(m_groups.size()))
        return {};
    if (row >= int(m_groups[std::size_t(parent.row())].points.size()))
        return {};
    return createIndex(row, column, quintptr(parent.row()) + 1);
}

QModelIndex FeaturePointModel::parent(const QModelIndex& child) const
{
    if (!child.isValid() || child.internalId() == kGroupRowId)
        return {};
    return createIndex(int(child.internalId() - 1), 0, kGroupRowId);
}

int FeaturePointModel::rowCount(const QModelIndex& parent) const
{
    if (!parent.isValid())
        return int(m_groups.size());
    if (parent.column() != 0 || parent.internalId() != kGroupRowId)
        return 0;
    return int(m_groups[std::size_t(parent.row())].points.size());
}

int FeaturePointModel::columnCount(const QModelIndex&) const { return ColumnCount; }

Qt::ItemFlags FeaturePointModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable |
           (index.internalId() == kGroupRowId ? Qt::NoItemFlags : Qt::ItemNeverHasChildren);
}

QVariant FeaturePointModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
            case IdColumn: return tr("Point");
            case DescriptionColumn: return tr("Description");
            case StateColumn: return tr("State");
            case RequiredColumn: return tr("Req");
            case FmcColumn: return tr("FMC");
            default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
            case StateColumn: return tr("Undefined, defined, changed since the last save, or needs attention");
            case RequiredColumn: return tr("Required by the active point profile");
            case FmcColumn: return tr("Facial Motion Cloning uses this point as a correspondence");
            default: return {};
        }
    }
    return {};
}

std::optional<FeaturePointId> FeaturePointModel::pointAt(const QModelIndex& index) const
{
    if (!index.isValid() || index.model() != this || index.internalId() == kGroupRowId)
        return std::nullopt;
    const Group& group = m_groups[std::size_t(index.internalId() - 1)];
    return group.points[std::size_t(index.row())];
}

QModelIndex FeaturePointModel::indexOf(FeaturePointId id, int column) const
{
    const int row = groupRow(id.group);
    if (row < 0)
        return {};
    const auto& points = m_groups[std::size_t(row)].points;
    const auto it = std::find(points.begin(), points.end(), id);
    if (it == points.end())
        return {};
    return createIndex(int(it - points.begin()), column, quintptr(row) + 1);
}

QModelIndex FeaturePointModel::groupIndex(int group) const
{
    const int row = groupRow(group);
    return row < 0 ? QModelIndex() : index(row, 0);
}

QVariant FeaturePointModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.model() != this)
        return {};
    if (index.internalId() == kGroupRowId)
        return groupData(m_groups[std::size_t(index.row())], index.column(), role);
    return pointData(*pointAt(index), index.column(), role);
}

int FeaturePointModel::issueCount(FeaturePointId id, bool* hasError) const
{
    int n = 0;
    bool error = false;
    for (const ValidationIssue& issue : m_validation.issues)
        if (issue.point == id) {
            ++n;
            error |= issue.severity == ValidationIssue::Severity::Error;
        }
    if (hasError)
        *hasError = error;
    return n;
}

int FeaturePointModel::requiredIn(const Group& group) const
{
    const PointProfile& profile = m_document->profile();
    return int(std::count_if(group.points.begin(), group.points.end(),
                             [&](FeaturePointId id) { return profile.isRequired(id); }));
}

int FeaturePointModel::definedRequired(const Group& group) const
{
    const PointProfile& profile = m_document->profile();
    return int(std::count_if(group.points.begin(), group.points.end(), [&](FeaturePointId id) {
        return profile.isRequired(id) && m_document->point(id) != nullptr;
    }));
}

QVariant FeaturePointModel::groupData(const Group& group, int column, int role) const
{
    const int required = requiredIn(group);
    const int defined = definedRequired(group);
    switch (role) {
        case Qt::DisplayRole:
            if (column == IdColumn)
                return QString::number(group.number);
            if (column == DescriptionColumn)
                return groupTitle(group.number);
            if (column == StateColumn) {
                if (required > 0)
                    return QStringLiteral("%1/%2").arg(defined).arg(required);
                const auto all = std::count_if(group.points.begin(), group.points.end(),
                                               [&](FeaturePointId id) { return m_document->point(id) != nullptr; });
                return QStringLiteral("%1/%2").arg(all).arg(group.points.size());
            }
            return {};
        case Qt::DecorationRole:
            if (column == StateColumn) {
                const bool attention = std::any_of(group.points.begin(), group.points.end(),
                                                   [&](FeaturePointId id) { return m_document->needsAttention(id); });
                return pieIcon(required > 0 ? double(defined) / required : 0.0, attention);
            }
            return {};
        case Qt::ToolTipRole:
            return tr("Group %1: %2\n%3 of %4 required points defined")
                .arg(group.number)
                .arg(groupTitle(group.number))
                .arg(defined)
                .arg(required);
        case Qt::FontRole: {
            QFont font;
            font.setBold(true);
            return font;
        }
        case Qt::ForegroundRole:
            if (column == StateColumn && required > 0 && defined == required)
                return stateColor(PointState::Defined);
            return column == StateColumn ? QVariant(kDimText) : QVariant();
        case GroupRole: return group.number;
        case IsGroupRole: return true;
        case StateRole: return -1;
        case RequiredRole: return required > 0;
        case FmcRole:
            return std::any_of(group.points.begin(), group.points.end(), [](FeaturePointId id) { return fmcUses(id); });
        case CurrentRole: return false;
        case IssueCountRole: {
            int n = 0;
            for (FeaturePointId id : group.points)
                n += issueCount(id);
            return n;
        }
        case DefinedCountRole: return defined;
        case RequiredCountRole: return required;
        default: return {};
    }
}

QVariant FeaturePointModel::pointData(FeaturePointId id, int column, int role) const
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    const PointState state = m_document->pointState(id);
    const bool required = m_document->profile().isRequired(id);
    switch (role) {
        case Qt::DisplayRole:
            switch (column) {
                case IdColumn: return idText(id);
                case DescriptionColumn: return info ? qs(info->description) : QString();
                case StateColumn: return stateText(state);
                case RequiredColumn: return required ? QStringLiteral("\u2713") : QString();
                case FmcColumn: return fmcUses(id) ? QStringLiteral("\u2713") : QString();
                default: return {};
            }
        case Qt::DecorationRole:
            if (column == StateColumn)
                return stateIcon(state);
            if (column == DescriptionColumn) {
                bool error = false;
                if (issueCount(id, &error) > 0)
                    return issueIcon(error);
            }
            return {};
        case Qt::ToolTipRole: return pointToolTip(id);
        case Qt::FontRole:
            if (id == m_current) {
                QFont font;
                font.setBold(true);
                return font;
            }
            return {};
        case Qt::ForegroundRole:
            if (column == StateColumn)
                return stateColor(state);
            if (column == FmcColumn)
                return kAccent;
            if (column == RequiredColumn || !required)
                return kDimText;
            return {};
        case Qt::TextAlignmentRole:
            if (column == RequiredColumn || column == FmcColumn)
                return int(Qt::AlignCenter);
            return {};
        case PointIdRole: return idText(id);
        case GroupRole: return id.group;
        case IsGroupRole: return false;
        case StateRole: return int(state);
        case RequiredRole: return required;
        case FmcRole: return fmcUses(id);
        case CurrentRole: return id == m_current;
        case IssueCountRole: return issueCount(id);
        default: return {};
    }
}

QString FeaturePointModel::pointToolTip(FeaturePointId id) const
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    if (!info)
        return {};
    QString tip = QStringLiteral("<b>%1</b> %2<br>%3")
                      .arg(idText(id), qs(info->description).toHtmlEscaped(), groupTitle(id.group).toHtmlEscaped());
    const QString side = sideText(info->side);
    if (!side.isEmpty())
        tip += QStringLiteral(" · ") +
               (info->side == FaceSide::Midline ? tr("on the midline") : tr("the face's %1 side").arg(side));
    if (info->partner) {
        const FeaturePointInfo* partner = findFeaturePoint(*info->partner);
        tip += QStringLiteral("<br>") +
               tr("Mirror partner: %1 %2")
                   .arg(idText(*info->partner), partner ? qs(partner->description).toHtmlEscaped() : QString());
    }
    const PointState state = m_document->pointState(id);
    tip += QStringLiteral("<br><span style='color:%1'>%2</span>").arg(stateColor(state).name(), stateText(state));
    if (const FeaturePoint* p = m_document->point(id)) {
        if (p->positionOnly())
            tip += tr(" at (%1, %2, %3), on no vertex").arg(p->position.x).arg(p->position.y).arg(p->position.z);
        else
            tip += tr(" on vertex %1.%2").arg(p->surface).arg(p->vertex);
    }
    if (state == PointState::Changed)
        tip += tr(" (not saved yet)");
    QStringList uses;
    if (m_document->profile().isRequired(id))
        uses << tr("required by “%1”").arg(QString::fromStdString(m_document->profile().name).toHtmlEscaped());
    if (fmcUses(id))
        uses << tr("used by FMC");
    if (!uses.isEmpty())
        tip += QStringLiteral("<br>") + uses.join(QStringLiteral(" · "));
    for (const ValidationIssue* issue : m_validation.issuesFor(id)) {
        const bool error = issue->severity == ValidationIssue::Severity::Error;
        tip += QStringLiteral("<br><span style='color:%1'>%2: %3</span>")
                   .arg(error ? stateColor(PointState::NeedsAttention).name() : stateColor(PointState::Changed).name(),
                        error ? tr("Error") : tr("Warning"), QString::fromStdString(issue->message).toHtmlEscaped());
    }
    return tip;
}

}  // namespace fdp
