#include "fdp/surface_kind.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace fdp {
namespace {

TEST(SurfaceKind, NamesOfArtistsAndExporters)
{
    using K = SurfaceKind;
    const std::vector<std::pair<const char*, K>> cases = {
        {"Skin", K::Skin},
        {"head_geo", K::Skin},
        {"FaceMesh", K::Skin},
        {"LeftEye", K::Eye},
        {"eye_L", K::Eye},
        {"EYEBALL_R", K::Eye},
        {"Iris01", K::Eye},
        {"r_cornea", K::Eye},
        {"pupilLeft", K::Eye},
        {"EyeBrow", K::Unknown},
        {"eyelashes", K::Unknown},
        {"Eyelid_L", K::Unknown},
        {"Tongue", K::Tongue},
        {"tongue-mesh", K::Tongue},
        {"UpperTeeth", K::Teeth},
        {"lower_tooth", K::Teeth},
        {"Gums", K::Teeth},
        {"denture01", K::Teeth},
        {"polySurface12", K::Unknown},
        {"Shape", K::Unknown},
        {"surface 3", K::Unknown},
        {"", K::Unknown},
        {"Object01", K::Unknown},
        {"eyeL", K::Eye},
    };
    for (const auto& [name, kind] : cases)
        EXPECT_EQ(surfaceKindName(classifySurfaceName(name)), surfaceKindName(kind)) << name;
}

}  // namespace
}  // namespace fdp
