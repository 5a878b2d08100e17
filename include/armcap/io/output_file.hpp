#pragma once
// Writing output files whole or not at all, and never through a name someone else prepared.

#include <memory>
#include <ostream>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

namespace armcap {

/// An output file written through a temporary file of its own beside it and renamed into place
/// by commit(): a failure at any point (a full disk, a file-size limit, a path that is a
/// directory, an exception while the content is produced) leaves neither a partial file nor the
/// temporary. The temporary gets a fresh random name (`.NAME.XXXXXXXXXXXX.partial`) and is
/// created exclusively, never following a link (O_CREAT | O_EXCL | O_NOFOLLOW): a file or link
/// already at some name is never opened, truncated or removed. After the rename the path must
/// be the very file written. A path naming a file this process has read as input (a robot,
/// task, catalog, URDF, sweep or design file) is refused. What the path is once links are
/// followed decides: nothing or a regular file is replaced as above (a link at the path is
/// replaced, not followed); a character device (`/dev/null`), a FIFO or this process's standard
/// output (`/dev/stdout`) is written through in place at commit(), never replaced (a FIFO with
/// no reader is refused at once, not waited for); a directory, a block device or another
/// process's socket is refused. Errors are InputErrors naming the output file.
class OutputFile {
 public:
  /// Creates the temporary; refuses a path that is an existing directory or an input file.
  explicit OutputFile(std::string path);
  /// Removes the temporary unless commit() succeeded.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return stream_; }
  const std::string& path() const { return path_; }
  /// Flushes and closes the temporary, checks every write, then renames it into place.
  void commit();

 private:
  friend void commit_all(const std::vector<OutputFile*>& files);
  void finish();
  void write_in_place();

  std::string path_, temporary_;
  int fd_ = -1;
  bool in_place_ = false;  // a device, FIFO or standard output: held in memory, then written
  unsigned long long inode_ = 0, device_ = 0;
  std::unique_ptr<std::streambuf> buffer_;
  std::ostream stream_;
  bool committed_ = false;
};

/// Commits every file or none: each is finished first (a write error leaves every target as it
/// was), then renamed into place, an existing target kept under a hard link until all renames
/// have succeeded, so that a rename that fails (an immutable or read-only target) puts the
/// earlier targets back as they were.
void commit_all(const std::vector<OutputFile*>& files);

/// An output that grows a whole line at a time, in place (sweep --resume): opened without
/// following a link (a regular file, created where there is none), cut to its first `keep`
/// bytes, and each line then written by one write(2) with its line break, so that a process
/// killed between two lines leaves whole lines only, and one killed inside a write leaves at
/// most one torn line at the end. Errors are InputErrors naming the file.
class LineAppender {
 public:
  LineAppender(const std::string& path, unsigned long long keep);
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  /// Writes `line` and a line break.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
  std::string buffer_;
};

/// Writes `content` to `path` whole or not at all (an OutputFile). Throws InputError naming the
/// file.
void write_file_atomically(const std::string& path, const std::string& content);

/// Writes every (path, content) pair or none of them (commit_all).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace armcap
