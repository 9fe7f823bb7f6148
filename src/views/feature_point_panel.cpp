#include "feature_point_panel.h"

#include "document/document.h"
#include "feature_point_model.h"

#include <QAction>
#include <QEvent>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSortFilterProxyModel>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>

namespace fdp {

// Digits and dots filter by id prefix ("8.1" shows 8.1 and 8.10); anything else filters by words, each of which
// must occur in the description (not the group name: "lip corner" would match every chin point through
// "inner lips"). A group row stays when one of its points does.
class FeaturePointFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setQuery(const QString& text)
    {
        const QString t = text.trimmed();
        static const QRegularExpression idLike(QStringLiteral("^[0-9.]+$"));
        m_idPrefix = idLike.match(t).hasMatch() ? t : QString();
        m_words = m_idPrefix.isEmpty() ? t.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts)
                                       : QStringList();
        invalidateFilter();
    }
    bool isFiltering() const { return !m_idPrefix.isEmpty() || !m_words.isEmpty(); }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override
    {
        if (!parent.isValid())
            return !isFiltering();  // group rows: only through their points (recursive filtering)
        const QModelIndex index = sourceModel()->index(row, 0, parent);
        if (!m_idPrefix.isEmpty())
            return index.data(FeaturePointModel::PointIdRole).toString().startsWith(m_idPrefix);
        const QString haystack = index.siblingAtColumn(FeaturePointModel::DescriptionColumn).data().toString();
        for (const QString& word : m_words)
            if (!haystack.contains(word, Qt::CaseInsensitive))
                return false;
        return true;
    }

private:
    QString m_idPrefix;
    QStringList m_words;
};

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }

QToolButton* makeButton(QWidget* parent, const char* name)
{
    auto* button = new QToolButton(parent);
    button->setObjectName(QLatin1String(name));
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setIconSize(QSize(16, 16));
    button->hide();
    return button;
}

}  // namespace

QString FeaturePointPanel::pointSummary(FeaturePointId id)
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    if (!info)
        return {};
    return QStringLiteral("%1 · %2 · %3")
        .arg(QString::fromStdString(formatFeaturePointId(id)), qs(info->description), qs(info->groupName));
}

FeaturePointPanel::FeaturePointPanel(Document* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_model(new FeaturePointModel(document, this))
{
    m_filter = new FeaturePointFilter(this);
    m_filter->setSourceModel(m_model);
    m_filter->setRecursiveFilteringEnabled(true);

    // Created in tab order (buttons, jump field, tree, then the card), laid out with the card on top.
    QHBoxLayout* buttons = buildButtonRow();
    QHBoxLayout* progressRow = buildProgressRow();
    buildJumpField();
    buildTree();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(5);
    layout->addWidget(buildCurrentCard());
    layout->addLayout(buttons);
    layout->addLayout(progressRow);
    layout->addWidget(m_jump);
    layout->addWidget(m_tree, 1);

    connect(m_tree->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { onTreeCurrentChanged(current); });
    connect(m_tree, &QTreeView::clicked, this, [this](const QModelIndex& index) { onTreeCurrentChanged(index); });
    connect(m_jump, &QLineEdit::textChanged, this, &FeaturePointPanel::onFilterEdited);
    connect(m_jump, &QLineEdit::returnPressed, this, &FeaturePointPanel::onJump);
    connectDocument();
    // A group row inserted (visage's group 12) comes collapsed: open it like the others.
    connect(m_filter, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex& parent, int first, int last) {
        if (!parent.isValid())
            for (int row = first; row <= last; ++row)
                m_tree->expand(m_filter->index(row, 0));
    });

    updateCurrentCard();
    updateProgress();
    updateColumns();
    selectCurrentRow();
}

QHBoxLayout* FeaturePointPanel::buildButtonRow()
{
    m_previous = makeButton(this, "previousButton");
    m_next = makeButton(this, "nextButton");
    m_accept = makeButton(this, "acceptButton");
    m_clear = makeButton(this, "clearButton");
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->setSpacing(3);
    for (QToolButton* b : {m_previous, m_next, m_accept, m_clear})
        buttons->addWidget(b);
    return buttons;
}

QHBoxLayout* FeaturePointPanel::buildProgressRow()
{
    m_progress = new QProgressBar(this);
    m_progress->setObjectName("pointProgress");
    m_progress->setTextVisible(true);
    m_progress->setMaximumHeight(18);
    m_progress->setStyleSheet(
        "QProgressBar { border: 1px solid #4a4c52; border-radius: 3px; background: #26272b; text-align: center;"
        " color: #e4e5e8; font-size: 11px; }"
        "QProgressBar::chunk { background: #2f7d46; border-radius: 2px; }");
    m_issues = new QLabel(this);
    m_issues->setObjectName("issueLabel");
    m_issues->hide();
    auto* progressRow = new QHBoxLayout;
    progressRow->setContentsMargins(0, 0, 0, 0);
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_issues);
    return progressRow;
}

QLineEdit* FeaturePointPanel::buildJumpField()
{
    m_jump = new QLineEdit(this);
    m_jump->setObjectName("jumpField");
    m_jump->setPlaceholderText(tr("Go to point (8.3) or filter (lip corner)…"));
    m_jump->setClearButtonEnabled(true);
    m_jumpToolTip =
        tr("Type a point id and press Enter to make it current, or words to filter the list.\n"
           "Esc clears; Down moves into the list.");
    m_jump->setToolTip(m_jumpToolTip);
    m_jump->installEventFilter(this);
    return m_jump;
}

QTreeView* FeaturePointPanel::buildTree()
{
    m_tree = new QTreeView(this);
    m_tree->setObjectName("featurePointTree");
    m_tree->setModel(m_filter);
    m_tree->setUniformRowHeights(true);
    m_tree->setAlternatingRowColors(true);
    m_tree->setIndentation(12);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_tree->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_tree->setTextElideMode(Qt::ElideRight);
    m_tree->setIconSize(QSize(14, 14));
    m_tree->setAllColumnsShowFocus(true);
    m_tree->setStyleSheet("QTreeView::item { padding: 1px 2px; }");
    QHeaderView* header = m_tree->header();
    header->setStretchLastSection(false);
    header->setMinimumSectionSize(24);
    header->setSectionResizeMode(FeaturePointModel::IdColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(FeaturePointModel::DescriptionColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(FeaturePointModel::StateColumn, QHeaderView::ResizeToContents);
    for (int column : {int(FeaturePointModel::RequiredColumn), int(FeaturePointModel::FmcColumn)}) {
        header->setSectionResizeMode(column, QHeaderView::Fixed);
        header->resizeSection(column, 34);
    }
    m_tree->expandAll();
    return m_tree;
}

void FeaturePointPanel::connectDocument()
{
    connect(m_document, &Document::currentPointChanged, this, [this] {
        updateCurrentCard();
        selectCurrentRow();
    });
    connect(m_document, &Document::pointsReset, this, [this] {
        m_tree->expandAll();
        updateCurrentCard();
        updateProgress();
        selectCurrentRow();
    });
    connect(m_document, &Document::pointChanged, this, [this](FeaturePointId id) {
        if (id == m_document->currentPoint())
            updateCurrentCard();
        updateProgress();
    });
    connect(m_document, &Document::modifiedChanged, this, &FeaturePointPanel::updateCurrentCard);
    connect(m_document, &Document::profileChanged, this, [this] {
        updateCurrentCard();
        updateProgress();
        updateColumns();
    });
}

FeaturePointPanel::~FeaturePointPanel() = default;

QSortFilterProxyModel* FeaturePointPanel::filterModel() const { return m_filter; }

QWidget* FeaturePointPanel::buildCurrentCard()
{
    m_card = new QFrame(this);
    m_card->setObjectName("currentPointCard");
    m_currentId = new QLabel(m_card);
    m_currentId->setObjectName("currentPointId");
    QFont idFont = m_currentId->font();
    idFont.setPointSizeF(idFont.pointSizeF() * 2.0);
    idFont.setBold(true);
    m_currentId->setFont(idFont);
    m_currentId->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_currentId->setMinimumWidth(QFontMetrics(idFont).horizontalAdvance(QStringLiteral("10.10")) + 4);

    m_currentDescription = new QLabel(m_card);
    m_currentDescription->setObjectName("currentPointDescription");
    m_currentDescription->setWordWrap(true);
    QFont descriptionFont = m_currentDescription->font();
    descriptionFont.setPointSizeF(descriptionFont.pointSizeF() * 1.12);
    descriptionFont.setBold(true);
    m_currentDescription->setFont(descriptionFont);
    m_currentDetail = new QLabel(m_card);
    m_currentDetail->setObjectName("currentPointDetail");
    m_currentDetail->setStyleSheet("color: #a4a7ae;");
    m_currentDetail->setWordWrap(true);
    m_currentState = new QLabel(m_card);
    m_currentState->setObjectName("currentPointState");
    m_currentState->setTextFormat(Qt::RichText);
    m_currentIssues = new QLabel(m_card);
    m_currentIssues->setObjectName("currentPointIssues");
    m_currentIssues->setWordWrap(true);
    m_currentIssues->setTextFormat(Qt::RichText);
    m_currentIssues->hide();

    auto* text = new QVBoxLayout;
    text->setContentsMargins(0, 0, 0, 0);
    text->setSpacing(1);
    text->addWidget(m_currentDescription);
    text->addWidget(m_currentDetail);
    text->addWidget(m_currentState);
    text->addWidget(m_currentIssues);
    auto* layout = new QHBoxLayout(m_card);
    layout->setContentsMargins(10, 6, 8, 6);
    layout->setSpacing(10);
    layout->addWidget(m_currentId);
    layout->addLayout(text, 1);
    return m_card;
}

void FeaturePointPanel::updateCurrentCard()
{
    const FeaturePointId id = m_document->currentPoint();
    const FeaturePointInfo* info = findFeaturePoint(id);
    const PointState state = m_document->pointState(id);
    const QColor colour = FeaturePointModel::stateColor(state);
    m_card->setStyleSheet(QStringLiteral("QFrame#currentPointCard { background: #34363b; border: 1px solid #45474d;"
                                         " border-left: 4px solid %1; border-radius: 3px; }")
                              .arg(colour.name()));
    m_currentId->setText(QString::fromStdString(formatFeaturePointId(id)));
    m_currentDescription->setText(info ? qs(info->description) : QString());
    QStringList detail{FeaturePointModel::groupTitle(id.group)};
    if (info) {
        if (info->side == FaceSide::Midline)
            detail << tr("midline");
        else if (info->side != FaceSide::Unknown)
            detail << tr("face's %1 (%2x)")
                          .arg(FeaturePointModel::sideText(info->side),
                               info->side == FaceSide::Left ? QStringLiteral("+") : QStringLiteral("−"));
        if (info->partner)
            detail << tr("mirror %1").arg(QString::fromStdString(formatFeaturePointId(*info->partner)));
    }
    m_currentDetail->setText(detail.join(QStringLiteral(" · ")));

    QString stateText =
        QStringLiteral("<span style='color:%1'>● %2</span>").arg(colour.name(), FeaturePointModel::stateText(state));
    if (const FeaturePoint* p = m_document->point(id)) {
        if (!p->positionOnly())
            stateText += tr(" on %1.%2").arg(p->surface).arg(p->vertex);
        else
            stateText += tr(" (no vertex)");
    }
    if (state == PointState::Changed)
        stateText += tr(" · unsaved");
    QStringList marks;
    if (!m_document->profile().isRequired(id))
        marks << tr("optional");
    if (fmcUses(id))
        marks << QStringLiteral("<span style='color:#4aa3ff'>FMC</span>");
    if (!marks.isEmpty())
        stateText +=
            QStringLiteral(" &nbsp;<span style='color:#8d9097'>%1</span>").arg(marks.join(QStringLiteral(" · ")));
    m_currentState->setText(stateText);

    QStringList issues;
    if (m_hasValidation)
        for (const ValidationIssue* issue : m_model->validation().issuesFor(id))
            issues << QStringLiteral("<span style='color:%1'>%2</span>")
                          .arg(issue->severity == ValidationIssue::Severity::Error ? QStringLiteral("#ff6a6a")
                                                                                   : QStringLiteral("#f2ac30"),
                               QString::fromStdString(issue->message).toHtmlEscaped());
    m_currentIssues->setText(issues.join(QStringLiteral("<br>")));
    m_currentIssues->setVisible(!issues.isEmpty());
    m_card->setToolTip(pointSummary(id));
}

void FeaturePointPanel::updateColumns()
{
    // With every standard point required (the default profile) a tick on each row says nothing.
    const PointProfile& profile = m_document->profile();
    const auto points = standardFeaturePoints();
    const bool allRequired =
        std::all_of(points.begin(), points.end(), [&](const FeaturePointInfo& p) { return profile.isRequired(p.id); });
    m_tree->setColumnHidden(FeaturePointModel::RequiredColumn, allRequired);
}

void FeaturePointPanel::updateProgress()
{
    const int required = m_document->requiredCount();
    const int defined = m_document->requiredDefinedCount();
    m_progress->setRange(0, std::max(required, 1));
    m_progress->setValue(std::min(defined, std::max(required, 1)));
    m_progress->setFormat(tr("%1 / %2 required points defined").arg(defined).arg(required));
    m_progress->setToolTip(tr("Profile “%1”: %2 of %3 required points defined")
                               .arg(QString::fromStdString(m_document->profile().name))
                               .arg(defined)
                               .arg(required));
}

void FeaturePointPanel::setValidation(const ValidationReport& report)
{
    m_hasValidation = true;
    m_model->setValidation(report);
    const int errors = report.errorCount();
    const int warnings = report.warningCount();
    QString text;
    QString colour;
    if (errors == 0 && warnings == 0) {
        text = tr("✓ Valid");
        colour = FeaturePointModel::stateColor(PointState::Defined).name();
    } else {
        QStringList parts;
        if (errors > 0)
            parts << (errors == 1 ? tr("1 error") : tr("%1 errors").arg(errors));
        if (warnings > 0)
            parts << (warnings == 1 ? tr("1 warning") : tr("%1 warnings").arg(warnings));
        text = parts.join(QStringLiteral(" · "));
        colour = FeaturePointModel::stateColor(errors > 0 ? PointState::NeedsAttention : PointState::Changed).name();
    }
    m_issues->setText(text);
    m_issues->setStyleSheet(QStringLiteral("color: %1; font-weight: bold; padding: 0 2px;").arg(colour));
    QStringList lines;
    for (const ValidationIssue& issue : report.issues)
        if (lines.size() < 12)
            lines << QString::fromStdString(issue.message).toHtmlEscaped();
    if (int(report.issues.size()) > lines.size())
        lines << tr("… and %1 more").arg(int(report.issues.size()) - int(lines.size()));
    m_issues->setToolTip(lines.join(QStringLiteral("<br>")));
    m_issues->show();
    updateCurrentCard();
}

void FeaturePointPanel::clearValidation()
{
    m_hasValidation = false;
    m_model->setValidation({});
    m_issues->hide();
    updateCurrentCard();
}

void FeaturePointPanel::setActions(QAction* previous, QAction* next, QAction* accept, QAction* clear)
{
    const std::pair<QToolButton*, QAction*> pairs[] = {
        {m_previous, previous}, {m_next, next}, {m_accept, accept}, {m_clear, clear}};
    for (const auto& [button, action] : pairs) {
        if (action)
            button->setDefaultAction(action);
        button->setVisible(action != nullptr);
    }
}

void FeaturePointPanel::selectCurrentRow()
{
    const QModelIndex source = m_model->indexOf(m_document->currentPoint());
    const QModelIndex index = m_filter->mapFromSource(source);
    m_syncing = true;
    if (index.isValid()) {
        m_tree->expand(index.parent());
        m_tree->selectionModel()->setCurrentIndex(index,
                                                  QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        // A row already in view stays where it is; one scrolled off comes to the middle, among its neighbours.
        if (!m_tree->viewport()->rect().contains(m_tree->visualRect(index)))
            m_tree->scrollTo(index, QAbstractItemView::PositionAtCenter);
    } else {
        m_tree->selectionModel()->clearSelection();
    }
    m_syncing = false;
}

void FeaturePointPanel::onTreeCurrentChanged(const QModelIndex& current)
{
    if (m_syncing)
        return;
    const std::optional<FeaturePointId> id = m_model->pointAt(m_filter->mapToSource(current));
    if (id && *id != m_document->currentPoint())
        m_document->setCurrentPoint(*id);
}

void FeaturePointPanel::onFilterEdited(const QString& text)
{
    m_jump->setStyleSheet(QString());
    m_jump->setToolTip(m_jumpToolTip);
    m_filter->setQuery(text);
    m_tree->expandAll();
    selectCurrentRow();
}

std::optional<FeaturePointId> FeaturePointPanel::firstVisiblePoint() const
{
    for (int g = 0; g < m_filter->rowCount(); ++g) {
        const QModelIndex group = m_filter->index(g, 0);
        if (m_filter->rowCount(group) > 0)
            return m_model->pointAt(m_filter->mapToSource(m_filter->index(0, 0, group)));
    }
    return std::nullopt;
}

void FeaturePointPanel::onJump()
{
    const QString text = m_jump->text().trimmed();
    if (text.isEmpty())
        return;
    const std::optional<FeaturePointId> id = parseFeaturePointId(text.toStdString());
    if (id && m_model->indexOf(*id).isValid()) {
        m_document->setCurrentPoint(*id);
        m_jump->clear();
        return;
    }
    if (id) {
        setJumpError(tr("There is no feature point %1").arg(text));
        return;
    }
    if (const std::optional<FeaturePointId> first = firstVisiblePoint())
        m_document->setCurrentPoint(*first);
    else
        setJumpError(tr("No point matches “%1”").arg(text));
}

void FeaturePointPanel::setJumpError(const QString& message)
{
    m_jump->setStyleSheet(QStringLiteral("QLineEdit { border: 1px solid #ff5c5c; }"));
    m_jump->setToolTip(message);
}

bool FeaturePointPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_jump && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Escape && !m_jump->text().isEmpty()) {
            m_jump->clear();
            return true;
        }
        if (key == Qt::Key_Down) {
            m_tree->setFocus();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace fdp
