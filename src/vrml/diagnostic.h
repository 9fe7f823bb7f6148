#pragma once

#include <string>
#include <vector>

namespace fdp::vrml {

// A place in a source file. Lines and columns count from 1; 0 means "unknown".
struct SourcePos {
    int line = 0;
    int column = 0;
};

enum class Severity { Warning, Error };

// One message about an input file. `file` is the path as it was opened (an Inline names its own file).
struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;
    SourcePos pos;
    std::string message;

    // "file:line:column: error: message", the form compilers and editors understand.
    std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace fdp::vrml
