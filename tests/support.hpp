#pragma once
// Helpers shared by the test files: scratch files, expected errors, running the CLI.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "armcap/core/error.hpp"

namespace armcap::test {

inline std::string source_path(const std::string& relative) {
  return std::string(ARMCAP_SOURCE_DIR) + "/" + relative;
}

/// A text file's contents.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A directory of scratch files, removed when the test ends.
class ScratchDir {
 public:
  ScratchDir() {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("armcap-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() { std::filesystem::remove_all(dir_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string write_json(const std::string& name, const nlohmann::json& doc) const {
    return write(name, doc.dump(2));
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

/// A copy of the bundled catalog in `dir` (with the BAM files it names), each entry passed to
/// `edit` first; returns its path, for `--catalog`.
inline std::string edited_catalog(const ScratchDir& dir,
                                  const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json catalog =
      nlohmann::json::parse(read_file(source_path("robots/actuators.json")), nullptr, true, true);
  for (auto& a : catalog["actuators"]) edit(a);
  if (!std::filesystem::exists(dir.path("bam")))
    std::filesystem::copy(source_path("robots/bam"), dir.path("bam"),
                          std::filesystem::copy_options::recursive);
  return dir.write_json("actuators.json", catalog);
}

/// The bundled catalog with the STS3215-C001 as its maker describes it, judged over a cycle by
/// its rated 5 kgf·cm: without the heat network the catalog estimates for it.
inline std::string catalog_without_c001_heat(const ScratchDir& dir) {
  return edited_catalog(dir, [](nlohmann::json& a) {
    if (a["name"] == "STS3215-C001") a.erase("thermal");
  });
}

/// Runs `load` and checks it throws an InputError at `path` whose message contains `text`.
inline void check_input_error(const std::function<void()>& load, const std::string& path,
                              const std::string& text) {
  try {
    load();
    FAIL("expected an InputError at " << path);
  } catch (const InputError& e) {
    CHECK_MESSAGE(e.path() == path, e.what());
    CHECK_MESSAGE(e.message().find(text) != std::string::npos, e.what());
  }
}

struct CommandResult {
  int exit_code;       // -1 when the program died from a signal
  std::string output;  // stdout and stderr together
};

/// Runs the armcap program with `arguments` (a shell-quoted string), after `shell_setup` (shell
/// commands such as a ulimit) when given, and stopped after `seconds` when given (exit 124, as
/// timeout(1) says).
CommandResult run_cli(const std::string& arguments, const std::string& shell_setup = "",
                      int seconds = 0);

}  // namespace armcap::test
