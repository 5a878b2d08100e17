#include "armcap/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <sstream>

#include "armcap/core/error.hpp"
#include "io/input_file.hpp"

namespace armcap {

namespace {

// A stream buffer over a file descriptor: std::ofstream cannot open with O_EXCL | O_NOFOLLOW.
class FileDescriptorBuffer : public std::streambuf {
 public:
  explicit FileDescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return true;
  }

  int fd_;
  char buffer_[1 << 16];
};

// A name beside `path` that nobody can have guessed: `.NAME.<48 random bits>.partial`.
std::string temporary_name(const std::string& path) {
  static thread_local std::mt19937_64 random{std::random_device{}()};
  const std::filesystem::path p(path);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".%012llx.partial",
                static_cast<unsigned long long>(random() & 0xFFFFFFFFFFFFull));
  return (p.parent_path() / ("." + p.filename().string() + suffix)).string();
}

// Creates `path` for writing, exclusively and without following a link; -1 with errno set when
// something is already there.
int create_exclusively(const std::string& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
}

std::string system_message(int error) {
  return std::strerror(error);
}

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// The descriptor of this process's standard output or error that `target` (the path's file, links
// followed) is, or -1: `--out /dev/stdout` writes where the output goes, be it a pipe, a socket,
// a terminal or a file the shell opened.
int standard_stream_of(const struct stat& target) {
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && same_file(st, target)) return fd;
  }
  return -1;
}

// Opens a character device, FIFO or socket to be written through, in place. A FIFO is opened
// without waiting: with no reader that fails at once (ENXIO) instead of blocking forever.
int open_in_place(const std::string& path, const struct stat& target, bool link) {
  const int standard = standard_stream_of(target);
  // Through a link only (/dev/stdout, /proc/self/fd/1): a regular file named as itself is
  // replaced as any other, even where it is also where the standard output goes.
  if (standard >= 0 && (link || !S_ISREG(target.st_mode)))
    return ::fcntl(standard, F_DUPFD_CLOEXEC, 0);
  if (S_ISSOCK(target.st_mode))
    throw InputError(path, "",
                     "is a socket, which cannot be opened as a file; connect it to the standard "
                     "output and give --out /dev/stdout");
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0 && errno == ENXIO && S_ISFIFO(target.st_mode))
    throw InputError(path, "",
                     "is a FIFO (named pipe) with no reader; start its reader first (nothing was "
                     "written)");
  if (fd < 0) throw InputError(path, "", "cannot write to it: " + system_message(errno));
  // Written to with blocking writes from here: a full pipe waits for its reader.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

// Writes every byte to `fd`. SIGPIPE is held back while it does (a reader that went away is an
// error to report, EPIPE, not a signal that ends the program) and a SIGPIPE this write raised is
// taken back before the mask is restored.
bool write_all(int fd, const std::string& bytes) {
  sigset_t pipe_signal, before;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &before);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  bool ok = true;
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (!ok && !was_pending) {
    const timespec now{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &now);
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  return ok;
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)), stream_(nullptr) {
  if (path_.empty()) throw InputError("", "", "an output file needs a name (got an empty one)");
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))
    throw InputError(path_, "", "is a directory; give the output a file name");
  if (detail::is_input_file(path_))
    throw InputError(path_, "",
                     "is one of this command's input files; write the output to another file");
  // What the path is once links are followed decides how it is written: nothing or a regular
  // file is replaced whole (below); a character device (/dev/null), a FIFO or this process's
  // standard output is written through in place, never replaced, once everything is ready.
  struct stat target {
  }, entry{};
  if (::stat(path_.c_str(), &target) == 0) {
    if (S_ISBLK(target.st_mode))
      throw InputError(path_, "",
                       "is a block device; armcap writes files, character devices (/dev/null), "
                       "FIFOs and its standard output (/dev/stdout)");
    const bool link = ::lstat(path_.c_str(), &entry) == 0 && S_ISLNK(entry.st_mode);
    if (!S_ISREG(target.st_mode) || (link && standard_stream_of(target) >= 0)) {
      fd_ = open_in_place(path_, target, link);
      if (fd_ < 0) throw InputError(path_, "", "cannot write to it: " + system_message(errno));
      in_place_ = true;
      buffer_ = std::make_unique<std::stringbuf>(std::ios::out);
      stream_.rdbuf(buffer_.get());
      return;
    }
  }
  // A name taken by someone else is skipped, never opened: a few tries find a free one.
  for (int attempt = 0; attempt < 16 && fd_ < 0; ++attempt) {
    temporary_ = temporary_name(path_);
    fd_ = create_exclusively(temporary_);
    if (fd_ < 0 && errno != EEXIST)
      throw InputError(path_, "", "cannot write file: " + system_message(errno));
  }
  if (fd_ < 0) throw InputError(path_, "", "cannot write file (no free temporary name beside it)");
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int error = errno;
    ::close(fd_);
    ::unlink(temporary_.c_str());
    throw InputError(path_, "", "cannot write file: " + system_message(error));
  }
  inode_ = st.st_ino;
  device_ = st.st_dev;
  buffer_ = std::make_unique<FileDescriptorBuffer>(fd_);
  stream_.rdbuf(buffer_.get());
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  // Ours, created exclusively above (once renamed into place, the name is free again).
  if (!committed_ && !in_place_) ::unlink(temporary_.c_str());
}

void OutputFile::finish() {
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  if (in_place_) {
    if (!written) throw InputError(path_, "", "writing failed; nothing was written");
    return;
  }
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!written || !closed)
    throw InputError(path_, "",
                     "writing failed (is the disk full, or a file-size limit reached?); nothing "
                     "was written");
}

void OutputFile::write_in_place() {
  const std::string bytes = static_cast<std::stringbuf&>(*buffer_).str();
  const bool written = write_all(fd_, bytes);
  const int error = errno;
  ::close(fd_);
  fd_ = -1;
  committed_ = true;
  if (!written)
    throw InputError(path_, "",
                     "writing failed: " + (error == EPIPE ? std::string("its reader went away")
                                                          : system_message(error)));
}

void OutputFile::commit() {
  commit_all({this});
}

void commit_all(const std::vector<OutputFile*>& files) {
  // Two outputs at one path (thermal --out X --svg X) would leave only the last: refused before
  // either is written.
  // A file replaced is named by its folder (links followed) and its own name (a link there is
  // replaced, not followed); a file written in place by where its links lead.
  const auto where = [](const OutputFile* f) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path p = fs::absolute(f->path(), ec).lexically_normal();
    const fs::path resolved = f->in_place_
                                  ? fs::weakly_canonical(p, ec)
                                  : fs::weakly_canonical(p.parent_path(), ec) / p.filename();
    return ec ? p : resolved;
  };
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (where(files[i]) == where(files[j]))
        throw InputError(files[i]->path(), "",
                         "is given for two outputs of this command; give each its own file "
                         "(nothing was written)");
  for (OutputFile* f : files) f->finish();
  // What is written in place goes first: a device or a reader that fails then leaves every file
  // as it was.
  for (OutputFile* f : files)
    if (f->in_place_) f->write_in_place();
  // An existing target is kept under a hard link (which never follows a link either) until every
  // rename has succeeded; each step that fails undoes the ones before it.
  struct Replaced {
    OutputFile* file;
    std::string backup;  // empty: there was no target
  };
  std::vector<Replaced> done;
  const auto undo = [&] {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      if (it->backup.empty())
        ::unlink(it->file->path_.c_str());
      else
        ::rename(it->backup.c_str(), it->file->path_.c_str());
    }
  };
  for (OutputFile* f : files) {
    if (f->in_place_) continue;
    Replaced r{f, ""};
    struct stat st {};
    if (::lstat(f->path_.c_str(), &st) == 0) {
      r.backup = temporary_name(f->path_);
      if (::link(f->path_.c_str(), r.backup.c_str()) != 0) {
        const int error = errno;
        undo();
        throw InputError(f->path_, "",
                         "cannot replace file: " + system_message(error) + "; nothing was written");
      }
    }
    if (::rename(f->temporary_.c_str(), f->path_.c_str()) != 0) {
      const int error = errno;
      if (!r.backup.empty()) ::unlink(r.backup.c_str());
      undo();
      throw InputError(f->path_, "",
                       "cannot write file: " + system_message(error) + "; nothing was written");
    }
    f->committed_ = true;
    done.push_back(r);
    // The path must now be the file written: a regular file with the temporary's identity.
    if (::lstat(f->path_.c_str(), &st) != 0 || !S_ISREG(st.st_mode) ||
        static_cast<unsigned long long>(st.st_ino) != f->inode_ ||
        static_cast<unsigned long long>(st.st_dev) != f->device_) {
      done.pop_back();  // what is at the path now is not ours to remove
      if (!r.backup.empty()) ::unlink(r.backup.c_str());
      undo();
      throw InputError(f->path_, "", "was replaced while armcap wrote it; nothing was written");
    }
  }
  for (const Replaced& r : done)
    if (!r.backup.empty()) ::unlink(r.backup.c_str());
}

LineAppender::LineAppender(const std::string& path, unsigned long long keep) : path_(path) {
  if (path_.empty()) throw InputError("", "", "an output file needs a name (got an empty one)");
  if (detail::is_input_file(path_))
    throw InputError(path_, "",
                     "is one of this command's input files; write the output to another file");
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw InputError(path_, "",
                     errno == ELOOP ? "is a link; give the output itself"
                                    : "cannot write file: " + system_message(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path_, "", "is not a regular file; a resumed output is a file");
  }
  if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(keep), SEEK_SET) < 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(path_, "", "cannot write file: " + system_message(error));
  }
}

LineAppender::~LineAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LineAppender::append(const std::string& line) {
  buffer_.assign(line);
  buffer_.push_back('\n');
  if (!write_all(fd_, buffer_))
    throw InputError(path_, "",
                     "writing failed (is the disk full?); the lines before this one are kept");
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_files_atomically({{path, content}});
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<OutputFile>> outputs;
  std::vector<OutputFile*> all;
  for (const auto& [path, content] : files) {
    outputs.push_back(std::make_unique<OutputFile>(path));
    outputs.back()->stream() << content;
    all.push_back(outputs.back().get());
  }
  commit_all(all);
}

}  // namespace armcap
