#pragma once

#include "fdp/rematch.h"

#include <QString>

namespace fdp {

class MessagesPanel;

// One line in the messages panel for every re-matched point and lip vertex that was not kept, each prefixed
// with `source` ("face.fdp: 8.3 re-indexed: 0.120 -> 0.131 (same position)"): flagged ones first, as errors,
// then the rest as warnings. Opening a .fdp against a re-modelled face and a live reload report the same way.
void addRematchMessages(MessagesPanel& messages, const QString& source, const RematchReport& report);

}  // namespace fdp
