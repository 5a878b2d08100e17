// Input files are read with bounds and strictly: only regular files of a stated size, no NUL
// bytes, no repeated keys; each refusal names the file (and the key's JSON Pointer).

#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "io/input_file.hpp"
#include "io/json_reader.hpp"
#include "support.hpp"

using armcap::test::check_input_error;
using armcap::test::ScratchDir;

namespace {

std::string bundled_robot_text() {
  std::ifstream in(armcap::test::source_path("robots/sainsmart_s5.json"), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("a key given twice is refused with its JSON Pointer, not silently overwritten") {
  ScratchDir dir;
  std::string text = bundled_robot_text();
  const std::string first_mass = "\"mass\": \"0.08266 kg\"";
  REQUIRE(text.find(first_mass) != std::string::npos);
  text.replace(text.find(first_mass), first_mass.size(), "\"mass\": -1, " + first_mass);
  const std::string file = dir.write("twice.json", text);
  check_input_error([&] { armcap::load_robot(file); }, "/joints/0/link/mass", "appears twice");
  const std::string nested = dir.write("nested.json", R"({"a": [1, [2], {"b": 1, "b": 2}]})");
  check_input_error([&] { armcap::detail::read_json_file(nested); }, "/a/2/b",
                    "\"b\" appears twice");
  // The same key in two objects is no repetition.
  CHECK(armcap::detail::read_json_file(dir.write("two.json", R"([{"b": 1}, {"b": 2}])")).size() ==
        2);
}

TEST_CASE("bytes after a NUL, or after the document, are refused") {
  ScratchDir dir;
  const std::string nul = dir.write("nul.json", bundled_robot_text() + std::string(1, '\0') + "]}");
  check_input_error([&] { armcap::load_robot(nul); }, "", "a NUL byte");
  const std::string tail = dir.write("tail.json", bundled_robot_text() + " ] junk");
  check_input_error([&] { armcap::load_robot(tail); }, "", "not valid JSON");
}

TEST_CASE("only regular files of at most the stated size are read") {
  ScratchDir dir;
  check_input_error([&] { armcap::load_robot("/dev/zero"); }, "", "not a regular file");
  const std::string fifo = dir.path("fifo.json");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // A FIFO with no writer would block an open: refused before opening it.
  check_input_error([&] { armcap::load_robot(fifo); }, "", "not a regular file");
  check_input_error([&] { armcap::load_robot(dir.path("")); }, "", "not a regular file");
  check_input_error([&] { armcap::load_robot(dir.path("missing.json")); }, "", "no such file");
  const std::string big = dir.path("big.json");
  std::ofstream(big).close();
  std::filesystem::resize_file(big, armcap::detail::kMaxInputFileBytes + 1);  // sparse
  check_input_error([&] { armcap::load_robot(big); }, "", "more than the 16 MiB");
}

TEST_CASE("a path the system cannot look up is an input error, never an exception") {
  // Found by the fuzzer: a task naming a robot by a 5000-character path.
  ScratchDir dir;
  const std::string task =
      dir.write("task.json",
                R"({"schema": "armcap.task/1", "name": "t", "robot": ")" + std::string(5000, 'p') +
                    R"(", "trajectory": {"waypoints": [[0], [1]], "durations": [1]}})");
  check_input_error([&] { armcap::load_task(task); }, "/robot", "no robot file");
}

TEST_CASE("an unknown field with no near name lists the fields the object takes") {
  armcap::test::ScratchDir dir;
  const std::string robot = dir.write("r.json", R"({"schema": "armcap.robot/1", "name": "one",
    "joints": [{"name": "j1", "dh": {"a": 0.1, "alpha": 0, "d": 0, "offset": 0},
                "link": {"mass": 0.1, "colour": "red"}}]})");
  const auto r = armcap::test::run_cli("validate " + robot);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("/joints/0/link/colour: unknown field \"colour\"; the fields here are "
                      "\"mass\", \"com\", \"inertia\"") != std::string::npos);
}

TEST_CASE("an inline actuator's missing required fields are named all at once") {
  armcap::test::ScratchDir dir;
  const std::string robot = dir.write("r.json", R"({"schema": "armcap.robot/1", "name": "one",
    "joints": [{"name": "j1", "dh": {"a": 0.1, "alpha": 0, "d": 0, "offset": 0},
                "link": {"mass": 0.1},
                "actuator": {"name": "X", "stall_torque": "1 N*m", "no_load_speed": "1 rad/s"}}]})");
  const auto r = armcap::test::run_cli("validate " + robot);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("/joints/0/actuator: missing required fields \"vendor\" and \"voltage\"") !=
        std::string::npos);
}
