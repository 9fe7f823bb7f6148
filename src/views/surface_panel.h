#pragma once

#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;
class QToolButton;

namespace fdp {

class Document;

// The list of surfaces (index, name, vertex and triangle counts) with a visibility box each. Double-click or
// "Isolate" shows one surface alone (to reach the tongue behind the lips); "Show all" brings all back.
class SurfacePanel : public QWidget {
    Q_OBJECT
public:
    explicit SurfacePanel(Document* document, QWidget* parent = nullptr);

    // The surface selected in the list, -1 for none.
    int selectedSurface() const;
    void selectSurface(int surface);

public slots:
    void isolateSelected();

private:
    void rebuild();
    void syncVisibility();
    void onItemChanged(QTreeWidgetItem* item, int column);

    Document* m_document;
    QTreeWidget* m_tree;
    QToolButton* m_isolate;
    bool m_syncing = false;
};

}  // namespace fdp
