#pragma once

#include "document/lip_session.h"

#include <QUndoCommand>

#include <utility>
#include <vector>

namespace fdp {

// The points' NUL/UL and NLL/LL lists: (upper, lower).
using LipLists = std::pair<std::vector<LipVertex>, std::vector<LipVertex>>;

// One lip assignment step: the region's assignment and decided flags, and the points' lip lists, before and
// after. Undo and redo are the same swap.
class LipAssignmentCommand : public QUndoCommand {
public:
    LipAssignmentCommand(LipSession* session, const QString& text, LipSession::State before, LipSession::State after,
                         LipLists listsBefore, LipLists listsAfter);

    void undo() override;
    void redo() override;

private:
    void apply(const LipSession::State& state, const LipLists& lists);

    LipSession* m_session;
    LipSession::State m_before, m_after;
    LipLists m_listsBefore, m_listsAfter;
};

}  // namespace fdp
