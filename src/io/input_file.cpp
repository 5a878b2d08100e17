#include "io/input_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <utility>

#include "armcap/core/error.hpp"

namespace armcap::detail {

bool path_exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

std::string line_column(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  const auto begin = text.begin(), at = text.begin() + static_cast<long>(byte);
  const auto line_start = std::find(std::make_reverse_iterator(at), text.rend(), '\n').base();
  const auto column = 1 + std::count_if(line_start, at, [](char c) {
                        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
                      });
  return "line " + std::to_string(1 + std::count(begin, at, '\n')) + ", column " +
         std::to_string(column);
}

std::string LineCursor::at(std::size_t byte) {
  byte = std::max(std::min(byte, text_.size()), byte_);
  for (; byte_ < byte; ++byte_) {
    const char c = text_[byte_];
    if (c == '\n')
      ++line_, column_ = 1;
    else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)  // a character's first byte
      ++column_;
  }
  return "line " + std::to_string(line_) + ", column " + std::to_string(column_);
}

void require_regular_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(path, "", "cannot open file: no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path, "", "is not a regular file (a directory, device or pipe)");
}

namespace {

// The inputs read so far, by (device, inode): a path can name a file in many ways (links,
// "./", "..").
struct InputFiles {
  std::mutex mutex;
  std::set<std::pair<unsigned long long, unsigned long long>> files;
};

InputFiles& input_files() {
  static InputFiles inputs;
  return inputs;
}

bool file_identity(const std::string& path, std::pair<unsigned long long, unsigned long long>& id) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  id = {static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino)};
  return true;
}

}  // namespace

void note_input_file(const std::string& path) {
  std::pair<unsigned long long, unsigned long long> id;
  if (!file_identity(path, id)) return;
  InputFiles& inputs = input_files();
  const std::lock_guard<std::mutex> lock(inputs.mutex);
  inputs.files.insert(id);
}

bool is_input_file(const std::string& path) {
  std::pair<unsigned long long, unsigned long long> id;
  if (!file_identity(path, id)) return false;
  InputFiles& inputs = input_files();
  const std::lock_guard<std::mutex> lock(inputs.mutex);
  return inputs.files.count(id) > 0;
}

std::string read_input_file(const std::string& path, const char* format) {
  require_regular_file(path);
  note_input_file(path);
  std::error_code ec;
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
    // A byte-order mark or a NUL within the first two bytes: UTF-16 (as some editors save).
    const bool utf16 = nul < 2 || text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0;
    throw InputError(path, "",
                     std::string("not valid ") + format + ": a NUL byte at " +
                         line_column(text, nul) +
                         (utf16 ? " (the file looks like UTF-16: save it as UTF-8)" : ""));
  }
  return text;
}

}  // namespace armcap::detail
