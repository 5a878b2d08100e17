#include "io/input_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "armcap/core/error.hpp"

namespace armcap::detail {

bool path_exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

std::string read_input_file(const std::string& path, const char* format) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(path, "", "cannot open file: no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path, "", "is not a regular file (a directory, device or pipe)");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read file");
  if (size > kMaxInputFileBytes)
    throw InputError(path, "",
                     "is " + std::to_string(size / (1024 * 1024)) + " MiB, more than the " +
                         std::to_string(kMaxInputFileBytes / (1024 * 1024)) +
                         " MiB an input file may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size)
    throw InputError(path, "", "cannot read file");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw InputError(path, "",
                     std::string("not valid ") + format + ": a NUL byte at line " +
                         std::to_string(line) + " (byte " + std::to_string(nul + 1) + ")");
  }
  return text;
}

}  // namespace armcap::detail
