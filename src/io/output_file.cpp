#include "armcap/io/output_file.hpp"

#include <filesystem>
#include <fstream>

#include "armcap/core/error.hpp"

namespace armcap {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw InputError(path, "", "cannot write file");
    out << content;
    out.close();
    if (!out) {
      std::filesystem::remove(temporary);
      throw InputError(path, "", "writing failed");
    }
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace armcap
