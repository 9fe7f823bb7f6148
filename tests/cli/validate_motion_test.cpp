// fdptool validate --motion: the guide's motion cloned onto a generated face, every FAP at its full value.
#include "tool_run.h"

#include "fdp/fdp_file.h"

#include "../sys/temp_folder.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <string>

namespace {

using namespace fdp::cli_test;

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

glm::vec3 at(const fdp::Position& p) { return {p.x, p.y, p.z}; }

// The face's .fdp with its lip lists (fdptool lips), and a copy with the upper-lip vertex nearest the middle of
// the upper lip (between 8.1 and 2.2) moved into the lower lip's list.
struct Face {
    fdp::testing_support::TempFolder folder;
    std::filesystem::path wrl = folder.path() / "face.wrl";
    std::filesystem::path lips = folder.path() / "lips.fdp";
    std::filesystem::path wrong = folder.path() / "wrong.fdp";

    Face()
    {
        EXPECT_EQ(runFdptool("make-face -o " + quoted(wrl) + " --variant 3 --vertices 3000").exitCode, 0);
        EXPECT_EQ(runFdptool("lips " + quoted(wrl) + " " + quoted(folder.path() / "face.fdp") + " -o " + quoted(lips))
                      .exitCode,
                  0);
        fdp::FdpFile file = fdp::readFdpFile(lips.string()).file;
        const glm::vec3 middle = 0.5f * (at(file.find({8, 1})->position) + at(file.find({2, 2})->position));
        auto nearest = file.upperLip.begin();
        for (auto it = file.upperLip.begin(); it != file.upperLip.end(); ++it)
            if (glm::length(at(it->position) - middle) < glm::length(at(nearest->position) - middle))
                nearest = it;
        file.lowerLip.push_back(*nearest);
        file.upperLip.erase(nearest);
        std::string error;
        EXPECT_TRUE(fdp::writeFdpFile(file, wrong.string(), &error)) << error;
    }
};

TEST(FdptoolValidateMotion, RightLipsPassAnUpperLipVertexInTheLowerListTearsTheOpenJaw)
{
    Face face;
    const ToolRun right = runFdptool("validate " + quoted(face.wrl) + " " + quoted(face.lips) + " --motion");
    EXPECT_EQ(right.exitCode, 0) << right.out;
    EXPECT_NE(right.out.find("cloned 64 FAPs"), std::string::npos) << right.out;
    EXPECT_EQ(right.out.find("[motion]"), std::string::npos) << right.out;

    const ToolRun wrong = runFdptool("validate " + quoted(face.wrl) + " " + quoted(face.wrong) + " --motion");
    EXPECT_EQ(wrong.exitCode, 1) << wrong.out;
    EXPECT_NE(wrong.out.find("error [motion]: FAP 3 open_jaw tears"), std::string::npos) << wrong.out;
    // Without --motion the lists are not judged by motion.
    EXPECT_EQ(runFdptool("validate " + quoted(face.wrl) + " " + quoted(face.wrong)).exitCode, 0);
}

TEST(FdptoolValidateMotion, AMotionThatCannotBeClonedIsAWarningAndGuideNeedsMotion)
{
    Face face;
    const ToolRun noGuide = runFdptool("validate " + quoted(face.wrl) + " " + quoted(face.lips) + " --motion --guide " +
                                       quoted(face.folder.path() / "missing.wrl"));
    EXPECT_EQ(noGuide.exitCode, 0) << noGuide.out;
    EXPECT_NE(noGuide.out.find("warning [motion]: fdptool validate: "), std::string::npos) << noGuide.out;
    EXPECT_NE(noGuide.out.find("motion not checked"), std::string::npos) << noGuide.out;
    const ToolRun misuse =
        runFdptool("validate " + quoted(face.wrl) + " " + quoted(face.lips) + " --guide x.wrl", Stderr::Folded);
    EXPECT_EQ(misuse.exitCode, 2) << misuse.out;
    EXPECT_NE(misuse.out.find("--guide is for --motion"), std::string::npos) << misuse.out;
}

}  // namespace
