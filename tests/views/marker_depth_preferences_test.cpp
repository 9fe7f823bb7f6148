// The markers' depth limits in Preferences: saved and read back, clamped when the stored values are wild, passed
// to the renderer as fractions, and edited in the dialog.
#include "views/preferences.h"
#include "views/preferences_dialog.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QVariantMap>

#include <gtest/gtest.h>

namespace fdp {
namespace {

// The tests' QSettings (QStandardPaths test mode, shared by the suite's processes): the marker keys start empty,
// and every key is put back as it was afterwards.
class MarkerDepthPreferencesTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        QSettings s;
        for (const QString& key : s.allKeys())
            m_saved.insert(key, s.value(key));
        s.remove("markers");
    }
    void TearDown() override
    {
        QSettings s;
        for (const QString& key : s.allKeys())
            if (!m_saved.contains(key))
                s.remove(key);
        for (auto it = m_saved.cbegin(); it != m_saved.cend(); ++it)
            s.setValue(it.key(), it.value());
    }

private:
    QVariantMap m_saved;
};

TEST_F(MarkerDepthPreferencesTest, DefaultsShrinkFarMarkersToHalfAndGrowNearOnesByHalf)
{
    const Preferences p = Preferences::load();
    EXPECT_TRUE(p.markerDepthScaling);
    EXPECT_DOUBLE_EQ(p.markerNearestPercent, 150.0);
    EXPECT_DOUBLE_EQ(p.markerFarthestPercent, 50.0);
    const render::MarkerStyle style = p.markerStyle();
    EXPECT_TRUE(style.depthScaling);
    EXPECT_FLOAT_EQ(style.nearestScale, render::MarkerStyle{}.nearestScale);
    EXPECT_FLOAT_EQ(style.farthestScale, render::MarkerStyle{}.farthestScale);
}

TEST_F(MarkerDepthPreferencesTest, RoundTripsThroughTheSettings)
{
    Preferences p;
    p.markerSize = 12.0;
    p.markerDepthScaling = false;
    p.markerNearestPercent = 220.0;
    p.markerFarthestPercent = 35.0;
    p.save();
    const Preferences back = Preferences::load();
    EXPECT_DOUBLE_EQ(back.markerSize, 12.0);
    EXPECT_FALSE(back.markerDepthScaling);
    EXPECT_DOUBLE_EQ(back.markerNearestPercent, 220.0);
    EXPECT_DOUBLE_EQ(back.markerFarthestPercent, 35.0);
    const render::MarkerStyle style = back.markerStyle();
    EXPECT_FALSE(style.depthScaling);
    EXPECT_FLOAT_EQ(style.nearestScale, 2.2f);
    EXPECT_FLOAT_EQ(style.farthestScale, 0.35f);
}

TEST_F(MarkerDepthPreferencesTest, WildStoredLimitsAreClamped)
{
    {
        QSettings s;
        s.setValue("markers/nearestPercent", 5000.0);
        s.setValue("markers/farthestPercent", -3.0);
    }
    const Preferences p = Preferences::load();
    EXPECT_DOUBLE_EQ(p.markerNearestPercent, 300.0);
    EXPECT_DOUBLE_EQ(p.markerFarthestPercent, 20.0);
}

TEST_F(MarkerDepthPreferencesTest, TheDialogEditsTheLimits)
{
    Preferences p;
    p.markerNearestPercent = 180.0;
    p.markerFarthestPercent = 40.0;
    PreferencesDialog dialog(p);
    auto* scaling = dialog.findChild<QCheckBox*>("markerDepthScaling");
    auto* nearest = dialog.findChild<QDoubleSpinBox*>("markerNearest");
    auto* farthest = dialog.findChild<QDoubleSpinBox*>("markerFarthest");
    ASSERT_TRUE(scaling && nearest && farthest);
    EXPECT_TRUE(scaling->isChecked());
    EXPECT_DOUBLE_EQ(nearest->value(), 180.0);
    EXPECT_DOUBLE_EQ(farthest->value(), 40.0);
    EXPECT_TRUE(nearest->isEnabled());
    nearest->setValue(130.0);
    farthest->setValue(70.0);
    EXPECT_DOUBLE_EQ(dialog.preferences().markerNearestPercent, 130.0);
    EXPECT_DOUBLE_EQ(dialog.preferences().markerFarthestPercent, 70.0);
    scaling->setChecked(false);
    EXPECT_FALSE(nearest->isEnabled());
    EXPECT_FALSE(farthest->isEnabled());
    EXPECT_FALSE(dialog.preferences().markerDepthScaling);
    EXPECT_DOUBLE_EQ(dialog.preferences().markerNearestPercent, 130.0) << "the limits are kept for later";
}

}  // namespace
}  // namespace fdp
