#include "messages_panel.h"

namespace fdp {

MessagesPanel::MessagesPanel(QWidget* parent) : QListWidget(parent)
{
    setObjectName("messages");
    setUniformItemSizes(true);
    setWordWrap(false);
}

void MessagesPanel::setDiagnostics(const vrml::Diagnostics& diagnostics)
{
    clear();
    for (const vrml::Diagnostic& d : diagnostics) {
        auto* item = new QListWidgetItem(QString::fromStdString(d.format()), this);
        item->setForeground(d.severity == vrml::Severity::Error ? QColor(255, 110, 110) : QColor(240, 200, 100));
    }
}

void MessagesPanel::addMessage(const QString& message, Kind kind)
{
    auto* item = new QListWidgetItem(message, this);
    if (kind != Kind::Note)
        item->setForeground(kind == Kind::Error ? QColor(255, 110, 110) : QColor(240, 200, 100));
    scrollToBottom();
}

}  // namespace fdp
