#pragma once
// For reader tests: every diagnostic, one formatted line each, to print beside a failed assertion.
#include "vrml/diagnostic.h"

#include <string>

namespace fdp::vrml {

inline std::string describe(const Diagnostics& diagnostics)
{
    std::string out;
    for (const Diagnostic& d : diagnostics)
        out += d.format() + "\n";
    return out;
}

}  // namespace fdp::vrml
