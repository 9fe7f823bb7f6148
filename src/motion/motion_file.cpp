#include "motion_file.h"

namespace fdp::motion {

MotionReadResult readMotion(std::string_view, const std::string& path)
{
    return {{}, false, path + ": not yet readable"};
}
MotionReadResult readMotionFile(const std::string& path) { return readMotion({}, path); }
std::string writeMotion(const MotionSet&) { return {}; }
bool writeMotionFile(const MotionSet&, const std::string&, std::string* error)
{
    if (error)
        *error = "not yet";
    return false;
}
std::string motionFileBeside(const std::string&) { return {}; }

}  // namespace fdp::motion
