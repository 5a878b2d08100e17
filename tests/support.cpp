#include "support.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace armcap::test {

CommandResult run_cli(const std::string& arguments, const std::string& shell_setup, int seconds) {
  const std::string command = (shell_setup.empty() ? "" : shell_setup + "; ") +
                              (seconds > 0 ? "timeout " + std::to_string(seconds) + " " : "") +
                              std::string(ARMCAP_CLI_PATH) + " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  std::array<char, 4096> buffer{};
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return {code, output};
}

}  // namespace armcap::test
