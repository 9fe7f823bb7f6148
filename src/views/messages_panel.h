#pragma once

#include "vrml/diagnostic.h"

#include <QListWidget>

namespace fdp {

// The warnings and errors of the last load, one line each as "file:line:column: message".
class MessagesPanel : public QListWidget {
    Q_OBJECT
public:
    explicit MessagesPanel(QWidget* parent = nullptr);
    void setDiagnostics(const vrml::Diagnostics& diagnostics);
    void addError(const QString& message);
};

}  // namespace fdp
