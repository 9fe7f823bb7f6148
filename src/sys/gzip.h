#pragma once

// gzip in memory, for the project's own files that may be compressed (.wrl.gz exports, .morphs.json.gz). Plain
// C++ over zlib, no Qt.

#include <string>
#include <string_view>

namespace fdp::sys {

// `text` as a gzip stream (RFC 1952) into `out`. False when zlib fails (out of memory).
bool gzipText(std::string_view text, std::string& out);

// The whole file at `path`, inflated when it starts with the gzip magic (whatever its name). False with the
// reason in `error` (naming the file) when it cannot be opened or read or its gzip stream is damaged.
bool readMaybeGzippedFile(const std::string& path, std::string& contents, std::string* error);

}  // namespace fdp::sys
