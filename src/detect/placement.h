#pragma once

// Every feature point of a face from a detection (face_search.h) and the guide face: the landmark points are
// snapped to the target surface their guide surface matches (pupils onto the eyeball behind the lids), then they
// steer, as weighted anchors, the guide's registration to the face (assist::SuggestionEngine), which places every
// point, those no detector sees too (ears, skull, tongue, teeth, cheeks). Points the artist gave are kept as
// they are and anchor exactly. No Qt.

#include "assist/suggest.h"
#include "detect/face_search.h"
#include "fdp/fdp_file.h"

#include <string>
#include <vector>

namespace fdp::detect {

enum class PointSource {
    Given,     // the artist's (--fdp, or accepted in the editor)
    Landmark,  // a detected landmark
    Guide,     // the registered guide face
    // the model's own geometry: the pupil on the eyeball, the tongue from its tip (placement.cpp), under a brow
    // mesh, on the chin's profile (feature_refinement.h)
    Geometry,
};

struct PlacedPoint {
    FeaturePoint point;
    PointSource source = PointSource::Guide;
    float confidence = 0.0f;  // 0..1
    bool lowConfidence = true;
    std::string reason;  // why the confidence is what it is, for the artist ("landmark on the silhouette")
};

struct AbsentPoint {
    FeaturePointId id;
    std::string reason;
};

struct Placement {
    std::vector<PlacedPoint> points;  // catalogue order, the given ones included
    std::vector<AbsentPoint> absent;  // points whose place the model does not have
    assist::Suggestions suggestions;  // what the guide said, for the caller's details

    // The placed points (all sources) as a .fdp body.
    FdpFile toFdpFile() const;
    const PlacedPoint* find(FeaturePointId id) const;
};

struct PlacementOptions {
    float lowConfidenceBelow = 0.5f;
    // Landmarks are anchors of the guide's warp from this weight (ibug_points.h tagWeight) up; weaker ones (the
    // jaw line but the chin) are placed by the guide, which the registration fits to the head's own shape.
    float anchorWeight = 0.5f;
    // A landmark's pull on the registration (times its tag's weight and the detector's clarity); 1 would hold
    // the registration at it. Measured on the 5 upright generated faces, no point given: 0.01 median 1.9% / p90
    // 5.6%, 0.03 2.2% / 5.6%, 0.1 2.4% / 7.4%, 0.5 3.6% / 11%, 1 5.6% / 21% (landmarks held exactly: 5.0% /
    // 18%); with none at all the realistic head is not found (63%). 0.03: the realistic head at its best (3.5%).
    double landmarkWeight = 0.03;
    // Vertices of each model in the registration (assist::RegistrationOptions::samples, 1500 for Suggest). On the
    // 20 generated faces, none given: 1500 median 1.89% / p90 4.80%, 3000 0.61% / 4.13%; the realistic head
    // 3.5% / 16% either way. Costs about 0.15 s more at 100k vertices, once per detection.
    std::size_t registrationSamples = 3000;
    // Registrations averaged (assist::SuggestOptions::registrationRuns), run in parallel. On the 5 upright
    // generated faces, none given: 1 run p90 4.15%, 3 runs 3.78%; the realistic head's median 3.56% -> 3.44%.
    int registrationRuns = 3;
    // After the registration, the points the model's own geometry shows (feature_refinement.h): the brows under
    // a brow mesh, the chin's bottom and boss on its midline profile.
    bool refineFromGeometry = true;
};

Placement placePoints(const assist::SuggestionEngine& engine, const FaceSearch& search, const FdpFile& given,
                      const PlacementOptions& options = {});

}  // namespace fdp::detect
