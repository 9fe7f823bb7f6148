#include "rematch_messages.h"

#include "views/messages_panel.h"

#include <QObject>

namespace fdp {

namespace {

QString pointName(FeaturePointId id) { return QString::fromStdString(formatFeaturePointId(id)); }

QString where(int surface, int vertex)
{
    return vertex < 0 ? QObject::tr("no vertex") : QStringLiteral("%1.%2").arg(surface).arg(vertex);
}

// One line per re-matched item that is not Kept, for the messages panel.
QString describe(const PointMatch& m)
{
    switch (m.outcome) {
        case MatchOutcome::Reindexed:
            return QObject::tr("%1 re-indexed: %2 -> %3 (same position)")
                .arg(pointName(m.id), where(m.oldSurface, m.oldVertex), where(m.newSurface, m.newVertex));
        case MatchOutcome::PositionUpdated:
            return QObject::tr("%1 position updated: vertex %2 has moved")
                .arg(pointName(m.id), where(m.newSurface, m.newVertex));
        case MatchOutcome::NeedsRepositioning:
            return QObject::tr("%1 needs re-positioning: neither %2 nor its position fits the model")
                .arg(pointName(m.id), where(m.oldSurface, m.oldVertex));
        case MatchOutcome::Kept: break;
    }
    return {};
}

QString describe(const LipMatch& m)
{
    const QString list = m.upper ? QObject::tr("upper lip") : QObject::tr("lower lip");
    const QString item = QObject::tr("%1 vertex %2").arg(list, where(m.oldSurface, m.oldVertex));
    switch (m.outcome) {
        case MatchOutcome::Reindexed:
            return QObject::tr("%1 re-indexed -> %2").arg(item, where(m.newSurface, m.newVertex));
        case MatchOutcome::PositionUpdated: return QObject::tr("%1 position updated").arg(item);
        case MatchOutcome::NeedsRepositioning:
            return QObject::tr("%1 not found in the model: removed from the list").arg(item);
        case MatchOutcome::Kept: break;
    }
    return {};
}

}  // namespace

void addRematchMessages(MessagesPanel& messages, const QString& source, const RematchReport& report)
{
    const auto kind = [](MatchOutcome outcome) {
        return outcome == MatchOutcome::NeedsRepositioning ? MessagesPanel::Kind::Error : MessagesPanel::Kind::Warning;
    };
    // What needs the artist first: the flagged items, then those that followed their vertex.
    for (const bool flagged : {true, false}) {
        for (const PointMatch& m : report.points)
            if (m.outcome != MatchOutcome::Kept && (m.outcome == MatchOutcome::NeedsRepositioning) == flagged)
                messages.addMessage(source + ": " + describe(m), kind(m.outcome));
        for (const LipMatch& m : report.lips)
            if (m.outcome != MatchOutcome::Kept && (m.outcome == MatchOutcome::NeedsRepositioning) == flagged)
                messages.addMessage(source + ": " + describe(m), kind(m.outcome));
    }
}

}  // namespace fdp
