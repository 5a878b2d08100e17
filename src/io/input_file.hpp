#pragma once
// Reading an input file (robot, task, catalog, URDF) whole, within bounds.

#include <cstddef>
#include <cstdint>
#include <string>

namespace armcap::detail {

/// The largest input file read: far above any real description, small enough that a wrong
/// file is refused at once instead of read whole.
inline constexpr std::uintmax_t kMaxInputFileBytes = 16 * 1024 * 1024;

/// Whether something exists at `path`; false, never an exception, for a path the system cannot
/// look up (too long, a component not a directory).
bool path_exists(const std::string& path);

/// "line L, column C" of the byte at 0-based offset `byte` of `text`, columns counted in
/// characters (UTF-8), as editors count them.
std::string line_column(const std::string& text, std::size_t byte);

/// line_column for offsets of one text taken in increasing order, each in time proportional to
/// the bytes since the one before (line_column itself counts from the text's start): the places
/// of every element of a large file in linear time.
class LineCursor {
 public:
  explicit LineCursor(const std::string& text) : text_(text) {}
  /// "line L, column C" of `byte`, at or after the offset asked before.
  std::string at(std::size_t byte);

 private:
  const std::string& text_;
  std::size_t byte_ = 0, line_ = 1, column_ = 1;
};

/// Throws InputError naming the file when it does not exist or is not a regular file (checked
/// before opening: a FIFO would block the open, a device or a directory has no end).
void require_regular_file(const std::string& path);

/// Notes that this process reads `path` as input, so that no output replaces it (OutputFile).
void note_input_file(const std::string& path);

/// Whether `path` names a file (the same file, by device and inode) noted as input.
bool is_input_file(const std::string& path);

/// The file's bytes (noted as input). Throws InputError naming the file when it does not exist, is
/// not a regular file (checked before opening: a FIFO would block the open, a device or a directory
/// has no end), is larger than kMaxInputFileBytes or holds a NUL byte (which a parser would take
/// for the end): "not valid <format>: a NUL byte at line L, column C", saying when the file looks
/// like UTF-16.
std::string read_input_file(const std::string& path, const char* format);

}  // namespace armcap::detail
