// Several registrations from other sample phases, averaged (SuggestOptions::registrationRuns): the runs are
// independent fits (another phase moves the points), the ensemble is their mean and comes out the same on every
// call although its runs are made on threads, and it places a face of other proportions as well as one run does.
#include "assist/suggest.h"
#include "generated_faces.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

namespace fdp::assist {
namespace {

using testing::faceOptions;
using testing::GeneratedFace;
using testing::stretchThenTurn;

const GeneratedFace& guideFace()
{
    static const GeneratedFace guide(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)));
    return guide;
}

// Variant 5 stretched 12% and turned 30 degrees about y: registered, not copied.
const GeneratedFace& target()
{
    static const GeneratedFace face(faceOptions(5, 5000, 1.0f, glm::vec3(0.0f)),
                                    stretchThenTurn({1.06f, 0.95f, 1.0f}, {0.0f, 30.0f, 0.0f}));
    return face;
}

Suggestions suggestWith(int runs, double phase = 0.5)
{
    SuggestOptions options;
    options.registrationRuns = runs;
    options.registration.samplePhase = phase;
    return suggest(GuideFace{guideFace().geometry, guideFace().truth}, target().geometry, target().only({}), options);
}

// Of every suggestion, where the registered guide put it before the snap.
std::vector<glm::vec3> predicted(const Suggestions& s)
{
    std::vector<glm::vec3> out;
    for (const Suggestion& p : s.points)
        out.push_back(p.predicted);
    return out;
}

double p90(const Suggestions& s)
{
    const float unit = glm::length(target().truePosition({3, 5}) - target().truePosition({2, 1}));
    std::vector<double> errors;
    for (const Suggestion& p : s.points)
        errors.push_back(100.0 * glm::length(p.position - target().truePosition(p.id)) / unit);
    std::sort(errors.begin(), errors.end());
    return errors[std::size_t(0.9 * double(errors.size()))];
}

TEST(RegistrationEnsemble, TwoRunsAreTheMeanOfTheirPhases)
{
    const std::vector<glm::vec3> a = predicted(suggestWith(1, 0.25)), b = predicted(suggestWith(1, 0.75));
    const std::vector<glm::vec3> both = predicted(suggestWith(2));
    ASSERT_EQ(a.size(), both.size());
    ASSERT_EQ(b.size(), both.size());
    float moved = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) {
        moved = std::max(moved, glm::length(a[i] - b[i]));
        EXPECT_LT(glm::length(0.5f * (a[i] + b[i]) - both[i]), 1e-5f) << i;
    }
    EXPECT_GT(moved, 1e-4f);  // the phases are different fits
}

TEST(RegistrationEnsemble, TheSameOnEveryCall)
{
    const std::vector<glm::vec3> first = predicted(suggestWith(3)), again = predicted(suggestWith(3));
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        EXPECT_EQ(first[i], again[i]) << i;
}

TEST(RegistrationEnsemble, PlacesAsWellAsOneRun)
{
    const double one = p90(suggestWith(1)), three = p90(suggestWith(3));
    std::printf("[ensemble] p90 one run %.2f%%, three runs %.2f%%\n", one, three);
    EXPECT_LT(three, 5.0);
    EXPECT_LE(three, one + 0.5);
}

}  // namespace
}  // namespace fdp::assist
