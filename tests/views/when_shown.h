#pragma once
// For GUI tests: acting on a modal dialog, which blocks the test's own code until it closes.

#include <QApplication>
#include <QTimer>
#include <QWidget>

#include <functional>

namespace fdp {

// Runs `act` on the first visible top-level widget of type T as soon as it shows.
template <typename T>
void whenShown(std::function<void(T*)> act)
{
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, act] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            if (auto* dialog = qobject_cast<T*>(w); dialog && dialog->isVisible()) {
                timer->stop();
                timer->deleteLater();
                act(dialog);
                return;
            }
        }
    });
    timer->start();
}

}  // namespace fdp
