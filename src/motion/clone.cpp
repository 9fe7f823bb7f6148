#include "clone.h"

namespace fdp::motion {

CloneResult cloneMotion(const CloneInput&, const CloneOptions&, const std::atomic<bool>*)
{
    CloneResult result;
    result.report.warnings.push_back("cloning is being written (issue 18)");
    return result;
}

}  // namespace fdp::motion
