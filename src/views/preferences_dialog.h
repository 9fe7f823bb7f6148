#pragma once

#include "preferences.h"

#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QComboBox;
class QGroupBox;
class QLineEdit;

namespace fdp {

class ColorButton;

// Edits a copy of the preferences; the caller applies and saves them when the dialog is accepted.
class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(const Preferences& preferences, QWidget* parent = nullptr);
    Preferences preferences() const;

private:
    QGroupBox* createPointsGroup(const Preferences& p);

    ColorButton* m_defined;
    ColorButton* m_current;
    ColorButton* m_candidate;
    ColorButton* m_attention;
    ColorButton* m_lipUpper;
    ColorButton* m_lipLower;
    ColorButton* m_lipDoubtful;
    ColorButton* m_backgroundTop;
    ColorButton* m_backgroundBottom;
    QDoubleSpinBox* m_markerSize;
    QCheckBox* m_depthScaling;
    QDoubleSpinBox* m_nearest;
    QDoubleSpinBox* m_farthest;
    QDoubleSpinBox* m_pulseRate;
    QDoubleSpinBox* m_pickRadius;
    QComboBox* m_navigation;
    QLineEdit* m_guideFace;
    QLineEdit* m_profile;
    QCheckBox* m_liveReload;
    QLineEdit* m_predictor;
    Preferences m_base;  // what the dialog does not edit is passed through
};

}  // namespace fdp
