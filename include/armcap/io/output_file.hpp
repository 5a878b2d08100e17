#pragma once
// Writing output files whole or not at all.

#include <fstream>
#include <string>

namespace armcap {

/// An output file written through a temporary file beside it (`PATH.partial`) and renamed into
/// place by commit(): a failure at any point (a full disk, a path that is a directory, an
/// exception while the content is produced) leaves neither a partial file nor the temporary.
/// Errors are InputErrors naming the output file.
class OutputFile {
 public:
  /// Opens the temporary file; refuses a path that is an existing directory.
  explicit OutputFile(std::string path);
  /// Removes the temporary file unless commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flushes, closes and checks the stream, then renames the temporary file into place.
  void commit();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `path` whole or not at all (an OutputFile). Throws InputError naming the
/// file.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace armcap
