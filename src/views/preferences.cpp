#include "preferences.h"

#include <QSettings>

namespace fdp {

namespace {

glm::vec4 toVec4(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF()), 1.0f}; }

QColor readColor(const QSettings& s, const char* key, const QColor& fallback)
{
    const QColor c(s.value(key, fallback.name()).toString());
    return c.isValid() ? c : fallback;
}

}  // namespace

Preferences Preferences::load()
{
    const QSettings s;
    Preferences p;
    p.definedColor = readColor(s, "markers/defined", p.definedColor);
    p.currentColor = readColor(s, "markers/current", p.currentColor);
    p.candidateColor = readColor(s, "markers/candidate", p.candidateColor);
    p.attentionColor = readColor(s, "markers/attention", p.attentionColor);
    p.lipUpperColor = readColor(s, "markers/lipUpper", p.lipUpperColor);
    p.lipLowerColor = readColor(s, "markers/lipLower", p.lipLowerColor);
    p.lipDoubtfulColor = readColor(s, "markers/lipDoubtful", p.lipDoubtfulColor);
    p.markerSize = std::clamp(s.value("markers/size", p.markerSize).toDouble(), 3.0, 40.0);
    p.markerDepthScaling = s.value("markers/depthScaling", p.markerDepthScaling).toBool();
    p.markerNearestPercent =
        std::clamp(s.value("markers/nearestPercent", p.markerNearestPercent).toDouble(), 100.0, 300.0);
    p.markerFarthestPercent =
        std::clamp(s.value("markers/farthestPercent", p.markerFarthestPercent).toDouble(), 20.0, 100.0);
    p.pulseRate = std::clamp(s.value("markers/pulseRate", p.pulseRate).toDouble(), 0.0, 5.0);
    p.pickRadius = std::clamp(s.value("view/pickRadius", p.pickRadius).toDouble(), 2.0, 50.0);
    p.backgroundTop = readColor(s, "view/backgroundTop", p.backgroundTop);
    p.backgroundBottom = readColor(s, "view/backgroundBottom", p.backgroundBottom);
    p.trackball = s.value("view/navigation", "turntable").toString() == "trackball";
    p.guideFace = s.value("points/guideFace").toString();
    p.profile = s.value("points/profile").toString();
    p.stepOrder = s.value("points/stepOrder").toStringList();
    p.autoAccept = s.value("points/autoAccept", false).toBool();
    p.liveReload = s.value("files/liveReload", true).toBool();
    p.predictor = s.value("detect/predictor").toString();
    return p;
}

void Preferences::save() const
{
    QSettings s;
    s.setValue("markers/defined", definedColor.name());
    s.setValue("markers/current", currentColor.name());
    s.setValue("markers/candidate", candidateColor.name());
    s.setValue("markers/attention", attentionColor.name());
    s.setValue("markers/lipUpper", lipUpperColor.name());
    s.setValue("markers/lipLower", lipLowerColor.name());
    s.setValue("markers/lipDoubtful", lipDoubtfulColor.name());
    s.setValue("markers/size", markerSize);
    s.setValue("markers/depthScaling", markerDepthScaling);
    s.setValue("markers/nearestPercent", markerNearestPercent);
    s.setValue("markers/farthestPercent", markerFarthestPercent);
    s.setValue("markers/pulseRate", pulseRate);
    s.setValue("view/pickRadius", pickRadius);
    s.setValue("view/backgroundTop", backgroundTop.name());
    s.setValue("view/backgroundBottom", backgroundBottom.name());
    s.setValue("view/navigation", trackball ? "trackball" : "turntable");
    s.setValue("points/guideFace", guideFace);
    s.setValue("points/profile", profile);
    s.setValue("points/stepOrder", stepOrder);
    s.setValue("points/autoAccept", autoAccept);
    s.setValue("files/liveReload", liveReload);
    s.setValue("detect/predictor", predictor);
}

render::MarkerStyle Preferences::markerStyle() const
{
    render::MarkerStyle style;
    style.defined = toVec4(definedColor);
    style.current = toVec4(currentColor);
    style.candidate = toVec4(candidateColor);
    style.attention = toVec4(attentionColor);
    style.lipUpper = toVec4(lipUpperColor);
    style.lipLower = toVec4(lipLowerColor);
    style.lipDoubtful = toVec4(lipDoubtfulColor);
    style.size = float(markerSize);
    style.depthScaling = markerDepthScaling;
    style.nearestScale = float(markerNearestPercent / 100.0);
    style.farthestScale = float(markerFarthestPercent / 100.0);
    return style;
}

}  // namespace fdp
