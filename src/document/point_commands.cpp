#include "point_commands.h"

#include "document.h"

namespace fdp {

namespace {

QString describe(FeaturePointId id, const std::optional<FeaturePoint>& before, const std::optional<FeaturePoint>& after)
{
    const QString name = QString::fromStdString(formatFeaturePointId(id));
    if (!after)
        return QObject::tr("Clear %1").arg(name);
    const QString where = QStringLiteral("%1.%2").arg(after->surface).arg(after->vertex);
    return before ? QObject::tr("Move %1 to %2").arg(name, where) : QObject::tr("Define %1 on %2").arg(name, where);
}

}  // namespace

SetPointCommand::SetPointCommand(Document* document, FeaturePointId id, std::optional<FeaturePoint> before,
                                 std::optional<FeaturePoint> after)
    : QUndoCommand(describe(id, before, after)), m_document(document), m_id(id), m_before(std::move(before)),
      m_after(std::move(after))
{}

void SetPointCommand::undo() { apply(m_before); }

void SetPointCommand::redo() { apply(m_after); }

void SetPointCommand::apply(const std::optional<FeaturePoint>& value)
{
    m_document->applyPoint(m_id, value);
    m_document->setCurrentPoint(m_id);
}

ReplacePointsCommand::ReplacePointsCommand(Document* document, FdpFile before, FdpFile after, const QString& text)
    : QUndoCommand(text), m_document(document), m_before(std::move(before)), m_after(std::move(after))
{}

void ReplacePointsCommand::undo() { m_document->applyPointSet(m_before); }

void ReplacePointsCommand::redo() { m_document->applyPointSet(m_after); }

}  // namespace fdp
