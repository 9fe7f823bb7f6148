#pragma once

#include "render/render_settings.h"

#include <functional>
#include <vector>

namespace fdp {

class Document;

// What the main view draws for the points: every defined point (Defined, or Attention when it sits on no vertex
// of the model, drawn at its stored position), the current point where it is defined (Current, on top), and
// the candidate vertex (Candidate). Labels are the point ids.
std::vector<render::Marker> pointMarkers(const Document& document);

// Lip mode: every lip region vertex by its assignment (LipUpper, LipLower), the doubtful ones the artist has not
// decided yet as LipDoubtful, and a Selected ring on each selected vertex. Empty outside lip mode.
// `shown`, when given, leaves out the vertices it rejects (the half cut away to open the mouth). `posed`, when given
// (per surface, one position per vertex, as the view's posed positions), puts each marker where the pose took its
// vertex, and `shown` is asked there; a surface whose count differs keeps its neutral positions.
std::vector<render::Marker> lipMarkers(const Document& document,
                                       const std::function<bool(const glm::vec3&)>& shown = {},
                                       const std::vector<std::vector<glm::vec3>>* posed = nullptr);

}  // namespace fdp
