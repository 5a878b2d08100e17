#pragma once
// Writing output files whole or not at all.

#include <string>

namespace armcap {

/// Writes `content` to `path` through a temporary file beside it and a rename, so a failure
/// never leaves a partial file. Throws InputError naming the file.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace armcap
