#include "armcap/core/error.hpp"

namespace armcap {

namespace {
std::string compose(const std::string& file, const std::string& path, const std::string& msg) {
  std::string out = file;
  if (!path.empty()) {
    if (!out.empty()) out.append(": ");
    out.append(path);
  }
  if (!out.empty()) out.append(": ");
  out.append(msg);
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string path, std::string message)
    : std::runtime_error(compose(file, path, message)),
      file_(std::move(file)),
      path_(std::move(path)),
      message_(std::move(message)) {}

ArgumentError::ArgumentError(std::string argument, std::string message)
    : InputError("", std::move(argument), std::move(message)) {}

}  // namespace armcap
