#include "motion_check.h"

namespace fdp::motion {

struct OpeningMask::Impl {};

OpeningMask::OpeningMask(const ModelGeometry&, const FdpFile&) : m_impl(std::make_shared<Impl>()) {}

bool OpeningMask::acrossOpening(int, std::uint32_t, std::uint32_t, std::uint32_t) const { return false; }

MotionCheckResult checkMotion(const ModelGeometry&, const FdpFile&, const MotionSet&, const MotionCheckOptions&)
{
    return {};
}

}  // namespace fdp::motion
