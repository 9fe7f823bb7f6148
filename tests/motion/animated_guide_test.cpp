#include "motion/animated_guide.h"
#include "motion/motion_file.h"

#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"

#include "../sys/temp_folder.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fdp::motion {
namespace {

struct GuideFiles {
    testing_support::TempFolder folder;
    std::string wrl;
    facegen::FaceModel model;

    GuideFiles()
    {
        facegen::FaceOptions options;
        options.targetVertices = 1500;
        model = facegen::generateFace(options);
        wrl = (folder.path() / "guide.wrl").string();
        std::string error;
        EXPECT_TRUE(facegen::writeFaceFiles(model, wrl, (folder.path() / "guide.fdp").string(), &error)) << error;
    }
    MotionSet motionFor(std::size_t skinVertices) const
    {
        MotionSet m;
        m.surfaces = surfaceRecordsOf(geometryOf(model));
        m.surfaces[0].vertexCount = skinVertices;
        m.targets.push_back({3, 1024.0f, {{0, {1, 2}, {{0, -0.01f, 0}, {0, -0.01f, 0}}}}});
        return m;
    }
};

TEST(AnimatedGuide, LoadsTheModelItsPointsAndItsMotion)
{
    GuideFiles files;
    ASSERT_TRUE(writeMotionFile(files.motionFor(files.model.surfaces[0].positions.size()),
                                (files.folder.path() / "guide.morphs.json.gz").string(), nullptr));
    const AnimatedGuideResult r = loadAnimatedGuide(files.wrl);
    ASSERT_TRUE(r.guide) << r.error;
    EXPECT_EQ(r.guide->scene.surfaces.size(), files.model.surfaces.size());
    EXPECT_EQ(r.guide->points.points.size(), 84u);
    ASSERT_EQ(r.guide->motion.targets.size(), 1u);
    EXPECT_EQ(r.guide->motion.targets[0].fap, 3);
}

TEST(AnimatedGuide, SaysWhenTheMotionIsMissingOrMadeForAnotherModel)
{
    GuideFiles files;
    AnimatedGuideResult r = loadAnimatedGuide(files.wrl);
    EXPECT_FALSE(r.guide);
    EXPECT_NE(r.error.find("the guide has no motion"), std::string::npos) << r.error;

    ASSERT_TRUE(writeMotionFile(files.motionFor(7), (files.folder.path() / "guide.morphs.json").string(), nullptr));
    r = loadAnimatedGuide(files.wrl);
    EXPECT_FALSE(r.guide);
    EXPECT_NE(r.error.find("surface 0 'Skin' has"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("the motion was made for 7"), std::string::npos) << r.error;

    std::ofstream((files.folder.path() / "guide.morphs.json").string()) << "{ not json";
    r = loadAnimatedGuide(files.wrl);
    EXPECT_FALSE(r.guide);
    EXPECT_NE(r.error.find("guide.morphs.json:1:"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace fdp::motion
