#pragma once

#include "document/document.h"
#include "fdp/validate.h"

#include <QAbstractItemModel>
#include <QColor>
#include <QIcon>

#include <optional>
#include <vector>

namespace fdp {

// The feature points of a Document as a two-level tree for a QTreeView: one top-level row per MPEG-4 group
// ("2", "Chin, jaw, inner lips", "12/14" defined of required), its points below. Group 12 (visage's) appears when
// the point set has a point of it and stays until the next pointsReset, so the row being worked on never
// vanishes. The model keeps no copy of the points: every call asks the document, and the document's signals
// become dataChanged for the rows they touch (a model reset only on pointsReset).
//
// Roles besides the usual display, decoration, tooltip, font and foreground:
//   PointIdRole     QString "8.3"; empty on group rows
//   GroupRole       int, the MPEG-4 group of the row (group and point rows)
//   IsGroupRole     bool
//   StateRole       int, a PointState; -1 on group rows
//   RequiredRole    bool, the active profile requires the point (group rows: it requires one of the group)
//   FmcRole         bool, FMC uses the point as a correspondence (fmcUses)
//   CurrentRole     bool, the document's current point
//   IssueCountRole  int, validation issues about the point (group rows: about any of its points)
//   DefinedCountRole, RequiredCountRole  int, on group rows: required points defined, required points
class FeaturePointModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { IdColumn, DescriptionColumn, StateColumn, RequiredColumn, FmcColumn, ColumnCount };
    enum Role {
        PointIdRole = Qt::UserRole + 1,
        GroupRole,
        IsGroupRole,
        StateRole,
        RequiredRole,
        FmcRole,
        CurrentRole,
        IssueCountRole,
        DefinedCountRole,
        RequiredCountRole,
    };

    // `document` must outlive the model.
    explicit FeaturePointModel(Document* document, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

    // The row of a point (column 0, or `column`); invalid when the point is not listed.
    QModelIndex indexOf(FeaturePointId id, int column = IdColumn) const;
    // The row of a group; invalid when the group is not listed.
    QModelIndex groupIndex(int group) const;
    // The point of a point row (any column); nullopt for group rows and invalid indexes.
    std::optional<FeaturePointId> pointAt(const QModelIndex& index) const;

    // Issues are shown per point (tooltip and an icon on the description) until the next report. The report is
    // not re-run on edits: the owner calls this again when it validates again.
    void setValidation(const ValidationReport& report);
    const ValidationReport& validation() const { return m_validation; }

    // The colours and icons the panel shares with the tree.
    static QColor stateColor(PointState state);
    static QIcon stateIcon(PointState state);
    static QString stateText(PointState state);
    static QIcon issueIcon(bool error);
    // "outer lips" -> "Outer lips".
    static QString groupTitle(int group);
    static QString sideText(FaceSide side);

private:
    struct Group {
        int number = 0;
        std::vector<FeaturePointId> points;
    };

    void rebuild();
    void onPointChanged(FeaturePointId id);
    void onCurrentPointChanged(FeaturePointId id);
    void refreshAll();
    void refreshPoint(FeaturePointId id);
    void refreshGroup(int row);
    void addVisageGroupIfNeeded();
    int groupRow(int group) const;

    QVariant pointData(FeaturePointId id, int column, int role) const;
    QVariant groupData(const Group& group, int column, int role) const;
    QString pointToolTip(FeaturePointId id) const;
    int definedRequired(const Group& group) const;
    int requiredIn(const Group& group) const;
    int issueCount(FeaturePointId id, bool* hasError = nullptr) const;

    Document* m_document;
    std::vector<Group> m_groups;
    FeaturePointId m_current;
    ValidationReport m_validation;
};

}  // namespace fdp
