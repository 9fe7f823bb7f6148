#include "fap_units.h"

#include "fdp/face_frame.h"

#include <glm/geometric.hpp>

#include <map>
#include <optional>

namespace fdp::motion {

double FapUnits::of(FapUnit unit) const
{
    switch (unit) {
        case FapUnit::MNS: return mns;
        case FapUnit::MW: return mw;
        case FapUnit::ES: return es;
        case FapUnit::ENS: return ens;
        case FapUnit::IRISD: return irisd;
        case FapUnit::AU: return au;
    }
    return 0.0;
}

namespace {

struct Measure {
    std::map<FeaturePointId, glm::vec3> points;
    std::optional<FaceFrame> frame;

    std::optional<glm::vec3> at(const char* id) const
    {
        auto it = points.find(*parseFeaturePointId(id));
        return it == points.end() ? std::nullopt : std::optional(it->second);
    }
    // |a - b| along the face's up (vertical) or left (horizontal) axis; Euclidean without a frame.
    std::optional<double> along(const char* a, const char* b, bool vertical) const
    {
        auto pa = at(a), pb = at(b);
        if (!pa || !pb)
            return std::nullopt;
        const glm::vec3 d = *pa - *pb;
        double value = glm::length(d);
        if (frame && vertical)
            value = std::abs(glm::dot(d, frame->up));
        else if (frame && frame->hasLeft && !vertical)
            value = std::abs(glm::dot(d, frame->left));
        return value > 0.0 ? std::optional(value / 1024.0) : std::nullopt;
    }
};

}  // namespace

FapUnits measureFapUnits(const FdpFile& file)
{
    Measure m;
    for (const FeaturePoint& p : file.points)
        m.points[p.id()] = {p.position.x, p.position.y, p.position.z};
    m.frame = buildFaceFrame(m.points).frame;

    FapUnits units;
    auto irisd = m.along("3.1", "3.3", true);
    if (!irisd)
        irisd = m.along("3.2", "3.4", true);
    auto es = m.along("3.5", "3.6", false);
    auto ens = m.along("3.5", "9.15", true);
    if (!ens)
        ens = m.along("3.6", "9.15", true);
    auto mns = m.along("9.15", "2.2", true);
    auto mw = m.along("8.3", "8.4", false);
    if (!mw)
        mw = m.along("2.4", "2.5", false);

    // Typical neutral-face proportions (ES0 about 2 MW0, ENS0 about 1.5 MNS0, IRISD0 about ES0 / 6) estimate a
    // unit whose points are missing from the ones that are there.
    const double reference = es ? *es : mw ? *mw * 1.2 : ens ? *ens * 2.0 : mns ? *mns * 3.0 : 0.0;
    if (reference == 0.0)
        return units;
    auto fill = [&](std::optional<double> value, double estimate, const char* what) {
        if (value)
            return *value;
        units.estimated.push_back(what);
        return estimate;
    };
    units.es = fill(es, reference, "ES: 3.5 or 3.6 undefined, estimated from the other units");
    units.mw = fill(mw, units.es / 1.2, "MW: 8.3 or 8.4 undefined, estimated as ES / 1.2");
    units.ens = fill(ens, units.es / 2.0, "ENS: 3.5 or 9.15 undefined, estimated as ES / 2");
    units.mns = fill(mns, units.ens / 1.5, "MNS: 9.15 or 2.2 undefined, estimated as ENS / 1.5");
    units.irisd = fill(irisd, units.es / 6.0, "IRISD: 3.1 or 3.3 undefined, estimated as ES / 6");
    units.valid = true;
    return units;
}

}  // namespace fdp::motion
