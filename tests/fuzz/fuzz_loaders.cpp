// libFuzzer target over the file loaders: robot files (armcap JSON, overlays, URDF: its XML
// checks, every number, the nesting; MJCF: its includes, the edits before MuJoCo compiles it,
// MuJoCo's compiler itself and the compiled tree), task files, actuator catalogs, sweep files, the
// design lines armcap pareto reads, the heat-test logs armcap thermal --fit reads and BAM's
// parameter files (as a catalog entry names one); catalogs and robots carry heat networks and
// supplies with their wiring, which the seeds hold (tests/fuzz/seeds). Any input
// must end in a loaded object or an InputError; a crash, a leak, a sanitizer report or any other
// exception is a finding.
//
// Input starting with '<' (after blanks) is written as a .xml file (MJCF by a <mujoco> root, else
// URDF), anything else as .json (then read as a robot, a task, a catalog, a sweep, design lines,
// a log and a BAM file): the loaders read files, as the program does.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/io/thermal_log.hpp"

namespace {

template <typename Load>
void expect_loaded_or_refused(Load load) {
  try {
    load();
  } catch (const armcap::InputError&) {  // the answer to bad input
  } catch (const armcap::NoAnswerError&) {
  }
}

std::string scratch(const char* extension) {
  return "/dev/shm/armcap-fuzz-" + std::to_string(::getpid()) + extension;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool xml = first != std::string::npos && text[first] == '<';
  const std::string path = scratch(xml ? ".xml" : ".json");
  std::ofstream(path, std::ios::binary) << text;
  if (xml) {
    expect_loaded_or_refused([&] { armcap::load_robot(path); });
  } else {
    expect_loaded_or_refused([&] { armcap::load_robot(path); });
    expect_loaded_or_refused([&] { armcap::load_task(path); });
    expect_loaded_or_refused([&] { armcap::load_catalog(path); });
    expect_loaded_or_refused([&] { armcap::load_sweep(path); });
    expect_loaded_or_refused(
        [&] { armcap::read_sweep_designs({path}, [](const auto&, const auto&, std::size_t) {}); });
    expect_loaded_or_refused([&] { armcap::read_thermal_log(path); });
    // The input as a BAM parameter file, named by a catalog entry's {"bam": FILE}.
    const std::string catalog = scratch(".catalog.json");
    std::ofstream(catalog) << R"({"schema": "armcap.catalog/1", "actuators": [{"name": "servo",
        "vendor": "fuzz", "voltage": "12 V", "stall_torque": "6 N*m", "no_load_speed": "60 rpm",
        "stall_current": "5 A", "friction": {"bam": ")"
                           << path.substr(path.rfind('/') + 1) << R"("}}]})";
    expect_loaded_or_refused([&] { armcap::load_catalog(catalog); });
    ::unlink(catalog.c_str());
  }
  ::unlink(path.c_str());
  return 0;
}
