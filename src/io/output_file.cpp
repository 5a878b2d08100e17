#include "armcap/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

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

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)), stream_(nullptr) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))
    throw InputError(path_, "", "is a directory; give the output a file name");
  if (detail::is_input_file(path_))
    throw InputError(path_, "",
                     "is one of this command's input files; write the output to another file");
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
  if (!committed_) ::unlink(temporary_.c_str());
}

void OutputFile::finish() {
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!written || !closed)
    throw InputError(path_, "",
                     "writing failed (is the disk full, or a file-size limit reached?); nothing "
                     "was written");
}

void OutputFile::commit() {
  commit_all({this});
}

void commit_all(const std::vector<OutputFile*>& files) {
  for (OutputFile* f : files) f->finish();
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
