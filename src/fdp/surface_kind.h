#pragma once

// What a surface is, judged by its name alone: exporters keep the artist's names ("LeftEye", "eyeball_R",
// "Tongue", "UpperTeeth") but also invent names that say nothing ("polySurface12", "Shape", "surface 3").

#include <string_view>

namespace fdp {

enum class SurfaceKind {
    Skin,     // skin, face, head, body
    Eye,      // eye, eyeball, iris, pupil, cornea, sclera (not eyebrow, eyelash or eyelid)
    Tongue,   // tongue
    Teeth,    // teeth, tooth, gum, denture
    Unknown,  // anything else, including exporters' generic names
};

// Case-insensitive; words are split at blanks, punctuation, digits and lower-to-upper case changes.
SurfaceKind classifySurfaceName(std::string_view name);
// "skin", "eyeball", "tongue", "teeth", "unknown".
std::string_view surfaceKindName(SurfaceKind kind);

}  // namespace fdp
