#pragma once

#include <string>
#include <string_view>

namespace fdp::vrml {

// Where a url of a VRML file points on this machine. fdpedit never fetches anything: a url with a scheme
// other than file: is `remote` and not resolved.
struct ResolvedUrl {
    std::string path;     // an existing local file, or empty
    bool remote = false;  // http:, https:, ftp:, urn:, data:, ...
    std::string scheme;   // for messages about remote urls
};

// Resolves `url` as written in the file `baseFile`: file: urls and plain paths, relative to the folder of
// `baseFile`, with %-escapes and Windows backslashes undone. An absolute path that does not exist here (an
// exporter's `C:\maps\skin.jpg`) and a relative path that does not exist fall back to the file name in the
// model's folder. `path` is empty when nothing exists.
ResolvedUrl resolveUrl(std::string_view url, const std::string& baseFile);

}  // namespace fdp::vrml
