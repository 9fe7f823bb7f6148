#include "parser.h"

#include "file_parser.h"

namespace fdp::vrml {

bool parseVrml(Input& input, const std::string& path, const ParseOptions& options, ParsedFile& out,
               Diagnostics& diagnostics)
{
    parsing::FileParser parser(input, path, options, diagnostics);
    return parser.run(out);
}

}  // namespace fdp::vrml
