#pragma once

// gzip in memory, for the project's own files that may be compressed (.wrl.gz exports, .morphs.json.gz). Plain
// C++ over zlib, no Qt.

#include <string>
#include <string_view>

namespace fdp::sys {

// `text` as a gzip stream (RFC 1952) into `out`. False when zlib fails (out of memory). `level` is zlib's: 1
// fastest (about 4 times faster than the default on VRML text, 20% larger) to 9 smallest; -1 the default (6).
bool gzipText(std::string_view text, std::string& out, int level = -1);

// The whole file at `path`, inflated when it starts with the gzip magic (whatever its name). False with the
// reason in `error` (naming the file) when it cannot be opened or read or its gzip stream is damaged.
bool readMaybeGzippedFile(const std::string& path, std::string& contents, std::string* error);

}  // namespace fdp::sys
