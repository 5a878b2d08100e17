#include "armcap/io/output_file.hpp"

#include <filesystem>

#include "armcap/core/error.hpp"

namespace armcap {

OutputFile::OutputFile(std::string path) : path_(std::move(path)), temporary_(path_ + ".partial") {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))
    throw InputError(path_, "", "is a directory; give the output a file name");
  out_.open(temporary_, std::ios::binary);
  if (!out_) throw InputError(path_, "", "cannot write file (cannot create " + temporary_ + ")");
}

OutputFile::~OutputFile() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);  // nothing to report from a destructor
}

void OutputFile::commit() {
  out_.flush();
  out_.close();
  if (!out_) throw InputError(path_, "", "writing failed (is the disk full?); nothing was written");
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw InputError(path_, "", "cannot write file: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  OutputFile file(path);
  file.stream() << content;
  file.commit();
}

}  // namespace armcap
