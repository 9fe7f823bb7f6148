#include "preferences_dialog.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace fdp {

// A button that shows a colour and opens a colour picker.
class ColorButton : public QPushButton {
public:
    ColorButton(const QColor& color, QWidget* parent) : QPushButton(parent)
    {
        setColor(color);
        connect(this, &QPushButton::clicked, this, &ColorButton::pick);
    }
    QColor color() const { return m_color; }

private:
    void setColor(const QColor& c)
    {
        m_color = c;
        setText(c.name());
        setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; min-width: 6em; }")
                          .arg(c.name(), c.lightnessF() > 0.55 ? "#111" : "#eee"));
    }
    void pick()
    {
        const QColor c = QColorDialog::getColor(m_color, this);
        if (c.isValid())
            setColor(c);
    }

    QColor m_color;
};

namespace {

// A path field with a Browse button; empty means the built-in default named by `placeholder`.
QWidget* pathRow(QLineEdit* field, const QString& placeholder, const QString& filter, QWidget* parent)
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    field->setPlaceholderText(placeholder);
    field->setClearButtonEnabled(true);
    field->setMinimumWidth(260);
    auto* browse = new QPushButton(QObject::tr("Browse..."), row);
    QObject::connect(browse, &QPushButton::clicked, field, [field, filter] {
        const QString path = QFileDialog::getOpenFileName(field, QObject::tr("Choose a file"), field->text(), filter);
        if (!path.isEmpty())
            field->setText(path);
    });
    layout->addWidget(field, 1);
    layout->addWidget(browse);
    return row;
}

}  // namespace

PreferencesDialog::PreferencesDialog(const Preferences& p, QWidget* parent) : QDialog(parent), m_base(p)
{
    setWindowTitle(tr("Preferences"));
    auto spin = [this](double value, double lo, double hi, double step, const QString& suffix) {
        auto* s = new QDoubleSpinBox(this);
        s->setRange(lo, hi);
        s->setSingleStep(step);
        s->setValue(value);
        s->setSuffix(suffix);
        return s;
    };
    m_defined = new ColorButton(p.definedColor, this);
    m_current = new ColorButton(p.currentColor, this);
    m_candidate = new ColorButton(p.candidateColor, this);
    m_attention = new ColorButton(p.attentionColor, this);
    m_lipUpper = new ColorButton(p.lipUpperColor, this);
    m_lipLower = new ColorButton(p.lipLowerColor, this);
    m_lipDoubtful = new ColorButton(p.lipDoubtfulColor, this);
    m_markerSize = spin(p.markerSize, 3, 40, 1, tr(" px"));
    m_markerSize->setToolTip(tr("The diameter of the markers in the middle of the view"));
    m_depthScaling = new QCheckBox(tr("Nearer markers larger, farther ones smaller"), this);
    m_depthScaling->setObjectName("markerDepthScaling");
    m_depthScaling->setChecked(p.markerDepthScaling);
    m_depthScaling->setToolTip(
        tr("In perspective, markers take the size of the mesh around them, within the limits "
           "below; in orthographic they all keep their size"));
    m_nearest = spin(p.markerNearestPercent, 100, 300, 10, tr(" %"));
    m_nearest->setObjectName("markerNearest");
    m_nearest->setPrefix(tr("up to "));
    m_nearest->setDecimals(0);
    m_farthest = spin(p.markerFarthestPercent, 20, 100, 10, tr(" %"));
    m_farthest->setObjectName("markerFarthest");
    m_farthest->setPrefix(tr("down to "));
    m_farthest->setDecimals(0);
    for (QDoubleSpinBox* limit : {m_nearest, m_farthest}) {
        limit->setToolTip(tr("Of the size, for the nearest and the farthest markers"));
        limit->setEnabled(p.markerDepthScaling);
        connect(m_depthScaling, &QCheckBox::toggled, limit, &QWidget::setEnabled);
    }
    m_pulseRate = spin(p.pulseRate, 0, 5, 0.1, tr(" /s"));
    m_backgroundTop = new ColorButton(p.backgroundTop, this);
    m_backgroundBottom = new ColorButton(p.backgroundBottom, this);
    m_pickRadius = spin(p.pickRadius, 2, 50, 1, tr(" px"));
    m_navigation = new QComboBox(this);
    m_navigation->addItems({tr("Turntable (the up axis stays up)"), tr("Trackball (free rotation)")});
    m_navigation->setCurrentIndex(p.trackball ? 1 : 0);

    auto* markers = new QGroupBox(tr("Feature point markers"), this);
    auto* mf = new QFormLayout(markers);
    mf->addRow(tr("Defined"), m_defined);
    mf->addRow(tr("Current"), m_current);
    mf->addRow(tr("Candidate"), m_candidate);
    mf->addRow(tr("Needs attention"), m_attention);
    mf->addRow(tr("Upper lip"), m_lipUpper);
    mf->addRow(tr("Lower lip"), m_lipLower);
    mf->addRow(tr("Doubtful lip vertex"), m_lipDoubtful);
    mf->addRow(tr("Size"), m_markerSize);
    mf->addRow(tr("Depth"), m_depthScaling);
    mf->addRow(tr("Nearest"), m_nearest);
    mf->addRow(tr("Farthest"), m_farthest);
    mf->addRow(tr("Pulse rate"), m_pulseRate);
    auto* view = new QGroupBox(tr("View"), this);
    auto* vf = new QFormLayout(view);
    vf->addRow(tr("Background top"), m_backgroundTop);
    vf->addRow(tr("Background bottom"), m_backgroundBottom);
    vf->addRow(tr("Pick radius"), m_pickRadius);
    vf->addRow(tr("Navigation"), m_navigation);

    QGroupBox* points = createPointsGroup(p);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(markers);
    layout->addWidget(view);
    layout->addWidget(points);
    layout->addWidget(buttons);
}

QGroupBox* PreferencesDialog::createPointsGroup(const Preferences& p)
{
    m_guideFace = new QLineEdit(p.guideFace, this);
    m_guideFace->setObjectName("guideFace");
    m_profile = new QLineEdit(p.profile, this);
    m_profile->setObjectName("profile");
    auto* points = new QGroupBox(tr("Feature points"), this);
    auto* pf = new QFormLayout(points);
    pf->addRow(tr("Guide face"), pathRow(m_guideFace, tr("Standard guide face"),
                                         tr("VRML97 models with a .fdp beside them (*.wrl *.wrl.gz *.wrz)"), this));
    pf->addRow(tr("Required points"), pathRow(m_profile, tr("All 84 MPEG-4 points"),
                                              tr("Point profiles (*.profile *.txt);;All files (*)"), this));
    m_liveReload = new QCheckBox(tr("Reload the model when it changes on disk"), this);
    m_liveReload->setObjectName("liveReload");
    m_liveReload->setToolTip(
        tr("When an exporter rewrites the open model, read it again and re-match the points; "
           "Undo gives back the points as they were."));
    m_liveReload->setChecked(p.liveReload);
    pf->addRow(tr("Live reload"), m_liveReload);
    m_predictor = new QLineEdit(p.predictor, this);
    m_predictor->setObjectName("predictor");
    m_predictor->setToolTip(
        tr("dlib's 68-point shape predictor, for Points > Detect points; empty: "
           "$FDP_DLIB_PREDICTOR, else /usr/share/dlib/shape_predictor_68_face_landmarks.dat "
           "(Debian's libdlib-data)"));
    pf->addRow(tr("Landmark predictor"), pathRow(m_predictor, tr("Default (libdlib-data)"),
                                                 tr("dlib shape predictors (*.dat);;All files (*)"), this));
    return points;
}

Preferences PreferencesDialog::preferences() const
{
    Preferences p = m_base;
    p.definedColor = m_defined->color();
    p.currentColor = m_current->color();
    p.candidateColor = m_candidate->color();
    p.attentionColor = m_attention->color();
    p.lipUpperColor = m_lipUpper->color();
    p.lipLowerColor = m_lipLower->color();
    p.lipDoubtfulColor = m_lipDoubtful->color();
    p.markerSize = m_markerSize->value();
    p.markerDepthScaling = m_depthScaling->isChecked();
    p.markerNearestPercent = m_nearest->value();
    p.markerFarthestPercent = m_farthest->value();
    p.pulseRate = m_pulseRate->value();
    p.backgroundTop = m_backgroundTop->color();
    p.backgroundBottom = m_backgroundBottom->color();
    p.pickRadius = m_pickRadius->value();
    p.trackball = m_navigation->currentIndex() == 1;
    p.guideFace = m_guideFace->text().trimmed();
    p.profile = m_profile->text().trimmed();
    p.liveReload = m_liveReload->isChecked();
    p.predictor = m_predictor->text().trimmed();
    return p;
}

}  // namespace fdp
