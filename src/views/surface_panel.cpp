#include "surface_panel.h"

#include "document/document.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLocale>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace fdp {

namespace {
enum Column { Name, Vertices, Triangles };
}

SurfacePanel::SurfacePanel(Document* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName("surfaceTree");
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({tr("Surface"), tr("Vertices"), tr("Triangles")});
    m_tree->setRootIsDecorated(false);
    m_tree->setUniformRowHeights(true);
    m_tree->setAlternatingRowColors(true);
    m_tree->header()->setSectionResizeMode(Name, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(Vertices, QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(Triangles, QHeaderView::ResizeToContents);
    m_tree->header()->setStretchLastSection(false);
    m_tree->setToolTip(tr("Tick to show a surface; double-click to isolate it"));

    m_isolate = new QToolButton(this);
    m_isolate->setObjectName("isolateButton");
    m_isolate->setText(tr("Isolate"));
    m_isolate->setCheckable(true);
    m_isolate->setToolTip(tr("Show only the selected surface (/)"));
    auto* showAll = new QToolButton(this);
    showAll->setText(tr("Show all"));
    showAll->setToolTip(tr("Show every surface (Alt+H)"));

    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->addWidget(m_isolate);
    buttons->addWidget(showAll);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(buttons);
    layout->addWidget(m_tree);

    connect(m_document, &Document::sceneReplaced, this, &SurfacePanel::rebuild);
    connect(m_document, &Document::visibilityChanged, this, &SurfacePanel::syncVisibility);
    connect(m_tree, &QTreeWidget::itemChanged, this, &SurfacePanel::onItemChanged);
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        const int surface = m_tree->indexOfTopLevelItem(item);
        m_document->setIsolatedSurface(m_document->isolatedSurface() == surface ? -1 : surface);
    });
    connect(m_isolate, &QToolButton::clicked, this, [this](bool on) {
        if (on)
            isolateSelected();
        else
            m_document->setIsolatedSurface(-1);
    });
    connect(showAll, &QToolButton::clicked, m_document, &Document::showAllSurfaces);
    rebuild();
}

int SurfacePanel::selectedSurface() const
{
    QTreeWidgetItem* item = m_tree->currentItem();
    return item ? m_tree->indexOfTopLevelItem(item) : -1;
}

void SurfacePanel::selectSurface(int surface)
{
    if (QTreeWidgetItem* item = m_tree->topLevelItem(surface))
        m_tree->setCurrentItem(item);
}

void SurfacePanel::isolateSelected()
{
    const int surface = selectedSurface();
    m_document->setIsolatedSurface(surface >= 0 && m_document->isolatedSurface() != surface ? surface : -1);
}

void SurfacePanel::rebuild()
{
    m_syncing = true;
    m_tree->clear();
    const vrml::Scene* scene = m_document->scene();
    const QLocale locale;
    if (scene) {
        for (std::size_t i = 0; i < scene->surfaces.size(); ++i) {
            const vrml::Surface& s = scene->surfaces[i];
            auto* item = new QTreeWidgetItem(m_tree);
            item->setText(Name, QStringLiteral("%1  %2").arg(i).arg(QString::fromStdString(s.name)));
            item->setText(Vertices, locale.toString(qulonglong(s.positions.size())));
            item->setText(Triangles, locale.toString(qulonglong(s.triangles.size())));
            item->setTextAlignment(Vertices, Qt::AlignRight | Qt::AlignVCenter);
            item->setTextAlignment(Triangles, Qt::AlignRight | Qt::AlignVCenter);
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(Name, Qt::Checked);
            item->setToolTip(Name, QString::fromStdString(s.name));
        }
    }
    m_syncing = false;
    syncVisibility();
}

void SurfacePanel::syncVisibility()
{
    m_syncing = true;
    const int isolated = m_document->isolatedSurface();
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = m_tree->topLevelItem(i);
        item->setCheckState(Name, m_document->isSurfaceHidden(i) ? Qt::Unchecked : Qt::Checked);
        QFont font = item->font(Name);
        font.setBold(i == isolated);
        item->setFont(Name, font);
        const bool visible = m_document->isSurfaceVisible(i);
        for (int c = 0; c < 3; ++c)
            item->setForeground(c, visible ? palette().text() : palette().placeholderText());
    }
    m_isolate->setChecked(isolated >= 0);
    m_syncing = false;
}

void SurfacePanel::onItemChanged(QTreeWidgetItem* item, int column)
{
    if (m_syncing || column != Name)
        return;
    m_document->setSurfaceHidden(m_tree->indexOfTopLevelItem(item), item->checkState(Name) != Qt::Checked);
}

}  // namespace fdp
