#include "step_order_dialog.h"

#include "document/document.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace fdp {

namespace {

constexpr int kIdRole = Qt::UserRole + 1;  // int: group * 1000 + index

int encode(FeaturePointId id) { return id.group * 1000 + id.index; }
FeaturePointId decode(int value) { return {value / 1000, value % 1000}; }

QListWidgetItem* makeItem(FeaturePointId id)
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    const QString idText = QString::fromStdString(formatFeaturePointId(id));
    auto* item = new QListWidgetItem(
        QStringLiteral("%1\u2003%2")
            .arg(idText.leftJustified(5, QChar(0x2007)),
                 info ? QString::fromUtf8(info->description.data(), qsizetype(info->description.size())) : QString()));
    item->setData(kIdRole, encode(id));
    item->setToolTip(info ? QString::fromUtf8(info->groupName.data(), qsizetype(info->groupName.size())) : QString());
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    return item;
}

}  // namespace

std::vector<FeaturePointId> StepOrderDialog::normalizedOrder(const std::vector<FeaturePointId>& order)
{
    std::vector<FeaturePointId> result;
    std::set<FeaturePointId> seen;
    for (FeaturePointId id : order)
        if (findFeaturePoint(id) && seen.insert(id).second)
            result.push_back(id);
    for (FeaturePointId id : Document::standardOrder())
        if (seen.insert(id).second)
            result.push_back(id);
    return result;
}

StepOrderDialog::StepOrderDialog(const std::vector<FeaturePointId>& current, QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("Step order"));
    setObjectName("stepOrderDialog");
    auto* hint = new QLabel(tr("The order Next and Previous walk through the points. Drag points to reorder them, "
                               "or select some and move them with the buttons (Ctrl+Up, Ctrl+Down)."),
                            this);
    hint->setWordWrap(true);

    m_list = new QListWidget(this);
    m_list->setObjectName("stepOrderList");
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_list->setDragDropMode(QAbstractItemView::InternalMove);
    m_list->setDefaultDropAction(Qt::MoveAction);
    m_list->setUniformItemSizes(true);
    m_list->setAlternatingRowColors(true);

    m_up = new QPushButton(tr("Move up"), this);
    m_up->setObjectName("moveUpButton");
    m_down = new QPushButton(tr("Move down"), this);
    m_down->setObjectName("moveDownButton");
    m_reset = new QPushButton(tr("Reset to standard order"), this);
    m_reset->setObjectName("resetOrderButton");
    auto* side = new QVBoxLayout;
    side->addWidget(m_up);
    side->addWidget(m_down);
    side->addStretch();
    side->addWidget(m_reset);

    auto* middle = new QHBoxLayout;
    middle->addWidget(m_list, 1);
    middle->addLayout(side);

    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(hint);
    layout->addLayout(middle, 1);
    layout->addWidget(box);

    connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_up, &QPushButton::clicked, this, [this] { moveSelection(-1); });
    connect(m_down, &QPushButton::clicked, this, [this] { moveSelection(+1); });
    connect(m_reset, &QPushButton::clicked, this, &StepOrderDialog::resetToStandardOrder);
    connect(new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Up), m_list), &QShortcut::activated, this,
            [this] { moveSelection(-1); });
    connect(new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Down), m_list), &QShortcut::activated, this,
            [this] { moveSelection(+1); });
    connect(m_list, &QListWidget::itemSelectionChanged, this, &StepOrderDialog::updateButtons);

    setOrder(current);
    resize(460, 620);
}

std::optional<std::vector<FeaturePointId>> StepOrderDialog::edit(const std::vector<FeaturePointId>& current,
                                                                 QWidget* parent)
{
    StepOrderDialog dialog(current, parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return dialog.order();
}

std::vector<FeaturePointId> StepOrderDialog::order() const
{
    std::vector<FeaturePointId> result;
    result.reserve(std::size_t(m_list->count()));
    for (int i = 0; i < m_list->count(); ++i)
        result.push_back(decode(m_list->item(i)->data(kIdRole).toInt()));
    return result;
}

void StepOrderDialog::setOrder(const std::vector<FeaturePointId>& order)
{
    m_list->clear();
    for (FeaturePointId id : normalizedOrder(order))
        m_list->addItem(makeItem(id));
    if (m_list->count() > 0)
        m_list->setCurrentRow(0);
    updateButtons();
}

void StepOrderDialog::resetToStandardOrder() { setOrder(Document::standardOrder()); }

void StepOrderDialog::selectPoints(const std::vector<FeaturePointId>& ids)
{
    m_list->clearSelection();
    for (int i = 0; i < m_list->count(); ++i) {
        QListWidgetItem* item = m_list->item(i);
        const FeaturePointId id = decode(item->data(kIdRole).toInt());
        if (std::find(ids.begin(), ids.end(), id) != ids.end())
            item->setSelected(true);
    }
    updateButtons();
}

void StepOrderDialog::moveSelection(int delta)
{
    std::vector<int> rows;
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->isSelected())
            rows.push_back(i);
    if (rows.empty() || delta == 0)
        return;
    const int n = m_list->count();
    // Walk from the end the block moves towards, so a selected row never jumps over another selected row; a
    // row already at the edge (or blocked by a selected row that could not move) stays.
    if (delta > 0)
        std::reverse(rows.begin(), rows.end());
    std::vector<bool> selected(std::size_t(n), false);
    for (int row : rows)
        selected[std::size_t(row)] = true;
    QListWidgetItem* current = m_list->currentItem();
    for (int row : rows) {
        const int target = row + (delta > 0 ? 1 : -1);
        if (target < 0 || target >= n || selected[std::size_t(target)])
            continue;
        QListWidgetItem* item = m_list->takeItem(row);
        m_list->insertItem(target, item);
        selected[std::size_t(row)] = false;
        selected[std::size_t(target)] = true;
    }
    for (int i = 0; i < n; ++i)
        m_list->item(i)->setSelected(selected[std::size_t(i)]);
    if (current)
        m_list->setCurrentItem(current, QItemSelectionModel::NoUpdate);
    for (int i = 0; i < n; ++i)
        if (selected[std::size_t(i)]) {
            m_list->scrollToItem(m_list->item(i));
            break;
        }
    updateButtons();
}

void StepOrderDialog::updateButtons()
{
    const QList<QListWidgetItem*> selected = m_list->selectedItems();
    bool canUp = false, canDown = false;
    for (QListWidgetItem* item : selected) {
        const int row = m_list->row(item);
        canUp |= row > 0 && !m_list->item(row - 1)->isSelected();
        canDown |= row + 1 < m_list->count() && !m_list->item(row + 1)->isSelected();
    }
    m_up->setEnabled(canUp);
    m_down->setEnabled(canDown);
}

}  // namespace fdp
