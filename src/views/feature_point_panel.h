#pragma once

#include "fdp/feature_points.h"
#include "fdp/validate.h"

#include <QWidget>

#include <optional>

class QAction;
class QFrame;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QModelIndex;
class QProgressBar;
class QSortFilterProxyModel;
class QToolButton;
class QTreeView;

namespace fdp {

class Document;
class FeaturePointFilter;
class FeaturePointModel;

// The feature point dock: the current point large at the top ("8.3", its description, group, side, state), the
// Previous/Next/Accept/Clear buttons, progress over the profile's required points and the validation summary,
// a jump/filter field and the tree of all points by group.
//
// The jump field: "8.3" + Enter makes 8.3 current; words filter the tree by description (all words must match)
// and Enter makes the first match current; digits and dots filter by id prefix; Esc clears; Down moves into
// the tree. Selecting a row in the tree (click or keys) makes its point current; when the current point changes
// elsewhere the row is selected and scrolled into view.
class FeaturePointPanel : public QWidget {
    Q_OBJECT
public:
    // `document` must outlive the panel.
    explicit FeaturePointPanel(Document* document, QWidget* parent = nullptr);
    ~FeaturePointPanel() override;

    // The buttons show and trigger these actions (QToolButton::setDefaultAction); a null action hides its
    // button. The panel does not own them.
    void setActions(QAction* previous, QAction* next, QAction* accept, QAction* clear);

    // Shows the report's counts on top and its per-point issues in the tree's tooltips and icons, until the next
    // call. clearValidation() hides them (before the first validation, or when the model changed).
    void setValidation(const ValidationReport& report);
    void clearValidation();

    // "8.3 · Left corner of outer lip contour · outer lips"; empty for an id not in the catalogue.
    static QString pointSummary(FeaturePointId id);

    // For tests and the wiring.
    QTreeView* tree() const { return m_tree; }
    QLineEdit* jumpField() const { return m_jump; }
    FeaturePointModel* model() const { return m_model; }
    QSortFilterProxyModel* filterModel() const;
    QProgressBar* progressBar() const { return m_progress; }
    QLabel* issueLabel() const { return m_issues; }
    QLabel* currentIdLabel() const { return m_currentId; }
    QLabel* currentDescriptionLabel() const { return m_currentDescription; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* buildCurrentCard();
    QHBoxLayout* buildButtonRow();
    QHBoxLayout* buildProgressRow();
    QLineEdit* buildJumpField();
    QTreeView* buildTree();
    void connectDocument();
    void updateCurrentCard();
    void updateProgress();
    void updateColumns();
    void selectCurrentRow();
    void onFilterEdited(const QString& text);
    void onJump();
    void onTreeCurrentChanged(const QModelIndex& current);
    void setJumpError(const QString& message);
    std::optional<FeaturePointId> firstVisiblePoint() const;

    Document* m_document;
    FeaturePointModel* m_model;
    FeaturePointFilter* m_filter;
    QTreeView* m_tree;
    QLineEdit* m_jump;
    QProgressBar* m_progress;
    QLabel* m_issues;
    QFrame* m_card;
    QLabel* m_currentId;
    QLabel* m_currentDescription;
    QLabel* m_currentDetail;
    QLabel* m_currentState;
    QLabel* m_currentIssues;
    QToolButton* m_previous;
    QToolButton* m_next;
    QToolButton* m_accept;
    QToolButton* m_clear;
    QString m_jumpToolTip;
    bool m_hasValidation = false;
    bool m_syncing = false;
};

}  // namespace fdp
