#include "lip_commands.h"

#include "document/document.h"

namespace fdp {

LipAssignmentCommand::LipAssignmentCommand(LipSession* session, const QString& text, LipSession::State before,
                                           LipSession::State after, LipLists listsBefore, LipLists listsAfter)
    : QUndoCommand(text), m_session(session), m_before(std::move(before)), m_after(std::move(after)),
      m_listsBefore(std::move(listsBefore)), m_listsAfter(std::move(listsAfter))
{}

void LipAssignmentCommand::undo() { apply(m_before, m_listsBefore); }

void LipAssignmentCommand::redo() { apply(m_after, m_listsAfter); }

void LipAssignmentCommand::apply(const LipSession::State& state, const LipLists& lists)
{
    m_session->m_document->applyLipLists(lists.first, lists.second);
    m_session->apply(state);
}

}  // namespace fdp
