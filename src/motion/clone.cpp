#include "clone.h"

#include "stretch_relaxation.h"

#include "clone_mapping.h"
#include "eye_clearance.h"
#include "fap_table.h"
#include "assist/linear_algebra.h"
#include "assist/warp.h"
#include "fdp/vertex_ref.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

// The volume morph G is assist::Warp's thin-plate spline (kernel |r|, the biharmonic one in 3D) with an affine
// part, not Fratarcangeli's Hardy multiquadrics: it has no shape parameter to choose per landmark, and with the
// affine part it reproduces an affine map exactly, so a face cloned onto an affinely posed copy of itself gets
// exactly the transformed motion. A displacement d at a source point s becomes G(s + d) - G(s), which carries
// the local scale of the morph: that is the FAP-unit scaling of Pandzic's method, per region rather than per
// unit, so no further FAPU factor is applied (the morph targets keep the source's FAP values). The head's turns
// (FAPs 48-50) are the exception: Pandzic copies such "geometry transforms" apart from the vertex motion, and a
// turn moves the face by centimetres, through regions where the morph bends to fit differently placed points (the
// realistic head's outer brows sit 2 cm further back than the guide's), so G would shear a rigid turn; they are
// carried by the linear part of the least-squares affine map through the feature pairs instead (G itself when the
// pairs are affinely related). The refinement pairs (CloneOptions::refinementRounds) are unlabelled source skin
// vertices away from the points, kept where the fitted source meets the target skin within a tenth of the face's
// scale with agreeing normals.

namespace fdp::motion {
namespace {

using detail::FaceParts;
using detail::Mapping;
using detail::Part;
using detail::SurfaceLocator;
using detail::SurfacePoint;

constexpr int kThreads = 2;
constexpr std::size_t kRefinementSamples = 240;

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

struct Pairs {
    std::vector<glm::dvec3> from, to;
    std::vector<FeaturePointId> missing;
};

Pairs featurePairs(const FaceParts& source, const FaceParts& target)
{
    Pairs pairs;
    for (const auto& [id, p] : source.points) {
        auto it = target.points.find(id);
        if (it == target.points.end()) {
            pairs.missing.push_back(id);
            continue;
        }
        pairs.from.push_back(glm::dvec3(p));
        pairs.to.push_back(glm::dvec3(it->second));
    }
    for (const auto& [id, p] : target.points)
        if (!source.points.count(id))
            pairs.missing.push_back(id);
    std::sort(pairs.missing.begin(), pairs.missing.end());
    return pairs;
}

std::string tooFewPointsWarning(const FaceParts& source, const FaceParts& target, std::size_t pairs)
{
    static const FeaturePointId kCore[] = {{2, 1}, {2, 2},  {2, 3},  {2, 4}, {2, 5}, {3, 5},  {3, 6}, {3, 7},
                                           {3, 8}, {3, 11}, {3, 12}, {8, 3}, {8, 4}, {9, 15}, {4, 1}, {4, 2}};
    std::ostringstream out;
    out << "Cloning needs at least 4 feature points placed on both faces, not all in one plane (" << pairs
        << " shared now)";
    std::vector<std::string> toPlace;
    for (const FeaturePointId& id : kCore)
        if (source.points.count(id) && !target.points.count(id))
            toPlace.push_back(formatFeaturePointId(id));
    if (!toPlace.empty()) {
        out << "; place";
        for (std::size_t i = 0; i < toPlace.size(); ++i)
            out << (i ? (i + 1 == toPlace.size() ? " and " : ", ") : " ") << toPlace[i];
        out << " on the face.";
    } else {
        out << "; place points off their plane, such as 3.5, 9.15 and 2.1, on both faces.";
    }
    return out.str();
}

std::vector<std::vector<glm::dvec3>> morphed(const ModelGeometry& model, const assist::Warp& g)
{
    std::vector<std::vector<glm::dvec3>> out(model.size());
    const auto work = [&](int part) {
        for (std::size_t s = 0; s < model.size(); ++s) {
            out[s].resize(model[s].positions.size());
            for (std::size_t v = std::size_t(part); v < out[s].size(); v += kThreads)
                out[s][v] = g.apply(glm::dvec3(model[s].positions[v]));
        }
    };
    for (std::size_t s = 0; s < model.size(); ++s)
        out[s].resize(model[s].positions.size());
    std::thread other(work, 1);
    work(0);
    other.join();
    return out;
}

std::vector<std::vector<glm::vec3>> toFloat(const std::vector<std::vector<glm::dvec3>>& in)
{
    std::vector<std::vector<glm::vec3>> out(in.size());
    for (std::size_t s = 0; s < in.size(); ++s)
        out[s].assign(in[s].begin(), in[s].end());
    return out;
}

glm::vec3 vertexNormal(const FaceParts& face, const std::vector<glm::vec3>& pos, std::size_t s, std::uint32_t v)
{
    glm::vec3 n(0.0f);
    for (std::uint32_t k = face.firstTriangle[s][v]; k < face.firstTriangle[s][v + 1]; ++k) {
        const auto& t = face.triangles[s][face.aroundVertex[s][k]];
        n += glm::cross(pos[t[1]] - pos[t[0]], pos[t[2]] - pos[t[0]]);
    }
    const float len = glm::length(n);
    return len > 0.0f ? n / len : glm::vec3(0.0f);
}

// Unlabelled source skin vertices, spread out and away from the feature points (which the morph already holds).
std::vector<VertexRef> refinementCandidates(const FaceParts& source)
{
    const ModelGeometry& model = *source.model;
    std::size_t total = 0;
    for (std::size_t s = 0; s < model.size(); ++s)
        if (source.parts[s] == Part::Skin)
            total += model[s].positions.size();
    const float spacing = 0.15f * (source.openings.frame ? source.openings.frame->scale : 0.0f);
    std::vector<glm::vec3> taken;
    for (const auto& [id, p] : source.points)
        taken.push_back(p);
    std::vector<VertexRef> out;
    const std::size_t step = std::max<std::size_t>(1, total / (2 * kRefinementSamples));
    std::size_t counter = 0;
    for (std::size_t s = 0; s < model.size(); ++s) {
        if (source.parts[s] != Part::Skin)
            continue;
        for (std::size_t v = 0; v < model[s].positions.size() && out.size() < kRefinementSamples; ++v) {
            if (counter++ % step != 0 || source.labels[s][v] != 0)
                continue;
            const glm::vec3 p = model[s].positions[v];
            if (std::any_of(taken.begin(), taken.end(),
                            [&](const glm::vec3& q) { return glm::length(p - q) < spacing; }))
                continue;
            taken.push_back(p);
            out.push_back({int(s), int(v)});
        }
    }
    return out;
}

// One round: the fitted source samples projected onto the target skin, kept where the surfaces agree.
void addRefinementPairs(const FaceParts& source, const FaceParts& target, const std::vector<VertexRef>& samples,
                        const std::vector<std::vector<glm::vec3>>& fitted, const SurfaceLocator& targetSkin,
                        Pairs& pairs)
{
    const float maxDistance = 0.1f * (target.openings.frame ? target.openings.frame->scale : 0.0f);
    for (const VertexRef& r : samples) {
        const std::size_t s = std::size_t(r.surface);
        const glm::vec3 q = fitted[s][std::size_t(r.vertex)];
        const std::optional<SurfacePoint> hit = targetSkin.locate(q);
        if (!hit || hit->distance > maxDistance)
            continue;
        const glm::vec3 n = vertexNormal(source, fitted[s], s, std::uint32_t(r.vertex));
        if (glm::dot(n, hit->normal) < 0.8f)
            continue;
        pairs.from.push_back(glm::dvec3((*source.model)[s].positions[std::size_t(r.vertex)]));
        pairs.to.push_back(glm::dvec3(hit->point));
    }
}

// The linear part of the affine map that takes `from` nearest to `to` (least squares); the identity when the
// points do not span space.
glm::dmat3 affineLinear(const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to)
{
    glm::dvec3 cf(0.0), ct(0.0);
    for (std::size_t i = 0; i < from.size(); ++i) {
        cf += from[i];
        ct += to[i];
    }
    cf /= double(from.size());
    ct /= double(from.size());
    std::vector<double> normal(9, 0.0);
    std::vector<double> rhs[3] = {std::vector<double>(3, 0.0), std::vector<double>(3, 0.0),
                                  std::vector<double>(3, 0.0)};
    for (std::size_t i = 0; i < from.size(); ++i) {
        const glm::dvec3 f = from[i] - cf, t = to[i] - ct;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c)
                normal[std::size_t(r * 3 + c)] += f[r] * f[c];
            for (int axis = 0; axis < 3; ++axis)
                rhs[axis][std::size_t(r)] += f[r] * t[axis];
        }
    }
    glm::dmat3 linear(1.0);
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> row;
        if (!assist::solveLinear(normal, rhs[axis], 3, row))
            return glm::dmat3(1.0);
        for (int c = 0; c < 3; ++c)
            linear[c][axis] = row[std::size_t(c)];
    }
    return linear;
}

struct Fit {
    assist::Warp g;
    glm::dmat3 linear{1.0};  // of the affine map nearest g at the feature points
    std::vector<std::vector<glm::dvec3>> fitted;
    int correspondences = 0;
};

Fit fitSource(const FaceParts& source, const FaceParts& target, const Pairs& features, int rounds,
              const std::atomic<bool>* cancel)
{
    Fit fit;
    fit.g = assist::Warp(features.from, features.to);
    fit.linear = affineLinear(features.from, features.to);
    fit.fitted = morphed(*source.model, fit.g);
    fit.correspondences = int(features.from.size());
    std::vector<int> skin;
    for (std::size_t s = 0; s < target.parts.size(); ++s)
        if (target.parts[s] == Part::Skin)
            skin.push_back(int(s));
    if (rounds <= 0 || skin.empty() || !target.openings.frame || !source.openings.frame)
        return fit;
    std::vector<std::vector<glm::vec3>> targetPositions(target.model->size());
    for (int s : skin)
        targetPositions[std::size_t(s)].assign((*target.model)[std::size_t(s)].positions.begin(),
                                               (*target.model)[std::size_t(s)].positions.end());
    const SurfaceLocator targetSkin(target, targetPositions, skin);
    const std::vector<VertexRef> samples = refinementCandidates(source);
    for (int round = 0; round < rounds && !cancelled(cancel); ++round) {
        Pairs pairs = features;
        addRefinementPairs(source, target, samples, toFloat(fit.fitted), targetSkin, pairs);
        fit.g = assist::Warp(pairs.from, pairs.to);
        fit.fitted = morphed(*source.model, fit.g);
        fit.correspondences = int(pairs.from.size());
    }
    return fit;
}

// One morph target carried over: G(s + d) - G(s) at the source vertices it moves (A d for a head turn, A the
// linear part of the affine map nearest G), interpolated at the mapped points. `carried` and `stamp` are the calling
// thread's scratch, one entry per source vertex.
MorphTarget transferTarget(const MorphTarget& in, const Fit& fit, const ModelGeometry& sourceModel,
                           const Mapping& mapping, std::vector<std::vector<glm::vec3>>& carried,
                           std::vector<std::vector<int>>& stamp)
{
    const FapInfo* info = findFap(in.fap);
    const bool global = info && info->group == FapGroup::Head;
    for (const SurfaceDisplacement& d : in.surfaces) {
        if (d.surface < 0 || std::size_t(d.surface) >= sourceModel.size())
            continue;
        const std::size_t s = std::size_t(d.surface);
        const auto& pos = sourceModel[s].positions;
        for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i) {
            const std::uint32_t v = d.vertices[i];
            if (v >= pos.size())
                continue;
            const glm::dvec3 offset(d.offsets[i]);
            carried[s][v] = global ? glm::vec3(fit.linear * offset)
                                   : glm::vec3(fit.g.apply(glm::dvec3(pos[v]) + offset) - fit.fitted[s][v]);
            stamp[s][v] = in.fap;
        }
    }
    MorphTarget out;
    out.fap = in.fap;
    out.value = in.value;
    for (std::size_t ts = 0; ts < mapping.size(); ++ts) {
        SurfaceDisplacement d;
        d.surface = int(ts);
        for (std::size_t v = 0; v < mapping[ts].size(); ++v) {
            const SurfacePoint& m = mapping[ts][v];
            if (m.surface < 0)
                continue;
            const std::size_t s = std::size_t(m.surface);
            glm::vec3 offset(0.0f);
            bool moved = false;
            for (int k = 0; k < 3; ++k)
                if (m.w[k] != 0.0f && stamp[s][m.v[std::size_t(k)]] == in.fap) {
                    offset += m.w[k] * carried[s][m.v[std::size_t(k)]];
                    moved = true;
                }
            if (moved && offset != glm::vec3(0.0f)) {
                d.vertices.push_back(std::uint32_t(v));
                d.offsets.push_back(offset);
            }
        }
        if (!d.vertices.empty())
            out.surfaces.push_back(std::move(d));
    }
    return out;
}

std::vector<MorphTarget> transferAll(const MotionSet& motion, const Fit& fit, const ModelGeometry& sourceModel,
                                     const Mapping& mapping, const std::atomic<bool>* cancel)
{
    std::vector<MorphTarget> out(motion.targets.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        std::vector<std::vector<glm::vec3>> carried(sourceModel.size());
        std::vector<std::vector<int>> stamp(sourceModel.size());
        for (std::size_t s = 0; s < sourceModel.size(); ++s) {
            carried[s].assign(sourceModel[s].positions.size(), glm::vec3(0.0f));
            stamp[s].assign(sourceModel[s].positions.size(), -1);
        }
        for (std::size_t i = next++; i < out.size() && !cancelled(cancel); i = next++)
            out[i] = transferTarget(motion.targets[i], fit, sourceModel, mapping, carried, stamp);
    };
    std::thread other(work);
    work();
    other.join();
    return out;
}

// The stretch relaxation (stretch_relaxation.h) over every cloned target; says which FAPs it changed.
void relaxAll(std::vector<MorphTarget>& cloned, const FaceParts& target, const FdpFile& points, CloneReport& report)
{
    const OpeningMask mask(*target.model, points);
    const detail::RelaxationFace face = detail::relaxationFace(target, points, mask);
    std::string relaxed;
    for (MorphTarget& t : cloned)
        if (const int n = detail::relaxStretch(t, face); n > 0) {
            const FapInfo* info = findFap(t.fap);
            relaxed += (relaxed.empty() ? "" : ", ") + std::to_string(t.fap) + " " +
                       std::string(info ? info->name : "") + " (" + std::to_string(n) + " vertices)";
        }
    if (!relaxed.empty())
        report.warnings.push_back(
            "The face's proportions squeeze the guide's motion into less skin; it was relaxed where it would "
            "have torn the skin: " +
            relaxed + ".");
}

std::string pointList(const std::vector<std::string>& names)
{
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += (i ? ", " : "") + names[i];
    return out;
}

void reportFaps(const MotionSet& sourceMotion, const FaceParts& target, const std::vector<MorphTarget>& cloned,
                CloneResult& result)
{
    std::vector<std::string> carriedWithout;
    for (std::size_t i = 0; i < cloned.size(); ++i) {
        const int fap = sourceMotion.targets[i].fap;
        const FapInfo* info = findFap(fap);
        const std::optional<FeaturePointId> point = info ? parseFeaturePointId(info->point) : std::nullopt;
        const bool pointMissing = point && !target.points.count(*point);
        if (cloned[i].surfaces.empty()) {
            result.report.fapsSkipped.push_back(fap);
            continue;
        }
        if (pointMissing)
            carriedWithout.push_back(std::to_string(fap) + " " + std::string(info->name));
        result.motion.targets.push_back(cloned[i]);
    }
    if (!carriedWithout.empty())
        result.report.warnings.push_back(
            "FAPs cloned by the surface mapping although the face lacks the point they "
            "move: " +
            pointList(carriedWithout) + ".");
    if (!result.report.fapsSkipped.empty()) {
        std::vector<std::string> names;
        for (int fap : result.report.fapsSkipped)
            names.push_back(std::to_string(fap));
        result.report.warnings.push_back(
            "FAPs that move nothing on this face (no surface of it takes their motion): " + pointList(names) + ".");
    }
}

}  // namespace

CloneResult cloneMotion(const CloneInput& input, const CloneOptions& options, const std::atomic<bool>* cancel)
{
    CloneResult result;
    if (!input.sourceModel || !input.sourcePoints || !input.sourceMotion || !input.targetModel || !input.targetPoints) {
        result.report.warnings.push_back(
            "Cloning needs the source model, its points and motion, and the target "
            "model and its points.");
        return result;
    }
    const FaceParts source = detail::describeFace(*input.sourceModel, *input.sourcePoints);
    const FaceParts target = detail::describeFace(*input.targetModel, *input.targetPoints);
    const Pairs features = featurePairs(source, target);
    result.report.missingPoints = features.missing;
    if (!assist::spansSpace(features.from) || !assist::spansSpace(features.to)) {
        result.report.warnings.push_back(tooFewPointsWarning(source, target, features.from.size()));
        return result;
    }
    if (!target.lipNote.empty())
        result.report.warnings.push_back(
            "The face's lips could not be told apart, so both take the motion of the "
            "nearer source lip: " +
            target.lipNote);
    const Fit fit = fitSource(source, target, features, options.refinementRounds, cancel);
    result.report.correspondences = fit.correspondences;
    if (cancelled(cancel)) {
        result.report.cancelled = true;
        return result;
    }
    const Mapping mapping = detail::mapOntoSource(source, toFloat(fit.fitted), target, kThreads, cancel);
    if (cancelled(cancel)) {
        result.report.cancelled = true;
        return result;
    }
    std::vector<MorphTarget> cloned = transferAll(*input.sourceMotion, fit, *input.sourceModel, mapping, cancel);
    if (cancelled(cancel)) {
        result.report.cancelled = true;
        return result;
    }
    // The lids kept outside the eyes before the relaxation (so it smooths any stretch the push makes) and after it
    // (where its smoothing pulled a pushed vertex back in).
    const auto keepLids = [&] {
        if (options.keepLidsOutsideEyes)
            for (MorphTarget& t : cloned)
                detail::keepOutsideEyes(t, target);
    };
    keepLids();
    if (options.relaxStretch) {
        relaxAll(cloned, target, *input.targetPoints, result.report);
        keepLids();
    }
    for (const SurfaceGeometry& s : *input.targetModel)
        result.motion.surfaces.push_back({std::string(s.name), s.positions.size()});
    reportFaps(*input.sourceMotion, target, cloned, result);
    return result;
}

}  // namespace fdp::motion
