#include "theme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace fdp {

void applyDarkTheme(QApplication& app)
{
    app.setStyle(QStyleFactory::create("Fusion"));
    QPalette p;
    const QColor window(45, 46, 50), base(32, 33, 36), text(222, 223, 227), disabled(122, 124, 130);
    const QColor accent(74, 163, 255);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(38, 39, 43));
    p.setColor(QPalette::ToolTipBase, QColor(24, 25, 28));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabled);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(56, 58, 63));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(255, 90, 90));
    p.setColor(QPalette::Highlight, accent.darker(140));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Link, accent);
    p.setColor(QPalette::Light, QColor(70, 72, 78));
    p.setColor(QPalette::Midlight, QColor(60, 62, 67));
    p.setColor(QPalette::Mid, QColor(38, 39, 43));
    p.setColor(QPalette::Dark, QColor(25, 26, 29));
    p.setColor(QPalette::Shadow, QColor(10, 10, 12));
    for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, role, disabled);
    app.setPalette(p);
    app.setStyleSheet(
        "QToolTip { border: 1px solid #55585f; padding: 3px; }"
        "QDockWidget::title { padding: 4px 6px; background: #35373c; }"
        "QToolBar { border: none; spacing: 2px; padding: 2px; }"
        "QStatusBar QLabel { padding: 0 6px; }");
}

}  // namespace fdp
