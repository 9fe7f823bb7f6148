#pragma once

#include "vrml/diagnostic.h"

#include <QListWidget>

namespace fdp {

// The warnings and errors of the last load and of the points file, one line each as "file:line:column: message",
// and what re-matching and validation found.
class MessagesPanel : public QListWidget {
    Q_OBJECT
public:
    explicit MessagesPanel(QWidget* parent = nullptr);
    void setDiagnostics(const vrml::Diagnostics& diagnostics);
    enum class Kind { Error, Warning, Note };
    void addError(const QString& message) { addMessage(message, Kind::Error); }
    void addMessage(const QString& message, Kind kind);
};

}  // namespace fdp
