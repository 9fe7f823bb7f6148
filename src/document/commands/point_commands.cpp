#include "point_commands.h"

#include "document/document.h"

namespace fdp {

namespace {

QString describe(const PointChange& change)
{
    const QString name = QString::fromStdString(formatFeaturePointId(change.id));
    if (!change.after)
        return QObject::tr("Clear %1").arg(name);
    const QString where = QStringLiteral("%1.%2").arg(change.after->surface).arg(change.after->vertex);
    return change.before ? QObject::tr("Move %1 to %2").arg(name, where)
                         : QObject::tr("Define %1 on %2").arg(name, where);
}

}  // namespace

SetPointsCommand::SetPointsCommand(Document* document, std::vector<PointChange> changes, const QString& text)
    : QUndoCommand(text), m_document(document), m_changes(std::move(changes))
{}

void SetPointsCommand::undo()
{
    for (auto it = m_changes.rbegin(); it != m_changes.rend(); ++it)
        apply(it->id, it->before);
}

void SetPointsCommand::redo()
{
    for (const PointChange& change : m_changes)
        apply(change.id, change.after);
}

void SetPointsCommand::apply(FeaturePointId id, const std::optional<FeaturePoint>& value)
{
    m_document->applyPoint(id, value);
    m_document->setCurrentPoint(id);
}

SetPointCommand::SetPointCommand(Document* document, const PointChange& change)
    : SetPointsCommand(document, {change}, describe(change))
{}

ReplacePointsCommand::ReplacePointsCommand(Document* document, FdpFile before, FdpFile after, const QString& text)
    : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after))
{}

void ReplacePointsCommand::undo() { m_document->applyPointSet(m_before); }

void ReplacePointsCommand::redo() { m_document->applyPointSet(m_after); }

}  // namespace fdp
