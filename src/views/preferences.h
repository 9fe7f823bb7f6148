#pragma once

#include "render/render_settings.h"

#include <QColor>
#include <QString>
#include <QStringList>

namespace fdp {

// What the artist can set in Edit > Preferences, kept in QSettings between sessions.
struct Preferences {
    QColor definedColor{51, 217, 89};
    QColor currentColor{255, 204, 26};
    QColor candidateColor{51, 191, 255};
    QColor attentionColor{255, 64, 64};
    QColor lipUpperColor{64, 153, 255};
    QColor lipLowerColor{255, 115, 51};
    QColor lipDoubtfulColor{255, 38, 191};
    double markerSize = 9.0;  // device-independent pixels
    // Markers nearer or farther than those in the middle of the view are drawn larger or smaller, down to and up to
    // these percentages of markerSize (render::MarkerStyle::depthScaling).
    bool markerDepthScaling = true;
    double markerNearestPercent = 150.0;
    double markerFarthestPercent = 50.0;
    double pulseRate = 1.2;    // pulses per second of the current point
    double pickRadius = 10.0;  // device-independent pixels
    QColor backgroundTop{59, 61, 66};
    QColor backgroundBottom{31, 31, 33};
    bool trackball = false;  // false: turntable

    // The workflow.
    QString guideFace;        // a .wrl with a valid .fdp beside it; empty: the standard guide face
    QString profile;          // a point profile file (docs/point-profiles.md); empty: all 84 points
    QStringList stepOrder;    // the artist's own order of point ids; empty: the standard order
    bool autoAccept = false;  // a click defines the current point at once
    bool liveReload = true;   // read the model again when an exporter rewrites it, re-matching the points
    QString predictor;        // dlib's 68-landmark shape predictor for Detect points; empty: the default search

    static Preferences load();
    void save() const;
    render::MarkerStyle markerStyle() const;
};

}  // namespace fdp
