// The armcap program: exit codes, messages with file and JSON Pointer, never a signal.

#include <doctest/doctest.h>

#include "support.hpp"

using armcap::test::run_cli;
using armcap::test::ScratchDir;
using armcap::test::source_path;
using nlohmann::json;

namespace {
const std::string kRobots = source_path("robots");
}

TEST_CASE("armcap --help and --version") {
  const auto help = run_cli("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.output.find("validate") != std::string::npos);
  CHECK(help.output.find("Exit codes") != std::string::npos);
  const auto version = run_cli("--version");
  CHECK(version.exit_code == 0);
  CHECK(version.output.find("armcap 0.") != std::string::npos);
}

TEST_CASE("usage errors exit 2") {
  CHECK(run_cli("").exit_code == 2);
  CHECK(run_cli("frobnicate").exit_code == 2);
  CHECK(run_cli("validate").exit_code == 2);
  CHECK(run_cli("validate --bogus x.json").exit_code == 2);
}

TEST_CASE("validate accepts every bundled file") {
  const auto r = run_cli("validate " + kRobots + "/*.json " + kRobots + "/tasks/*.json");
  CHECK_MESSAGE(r.exit_code == 0, r.output);
  CHECK(r.output.find("error") == std::string::npos);
  const auto j =
      run_cli("validate --json " + kRobots + "/sainsmart_s5.json " + kRobots + "/actuators.json");
  REQUIRE(j.exit_code == 0);
  const json doc = json::parse(j.output);
  REQUIRE(doc["files"].size() == 2);
  CHECK(doc["files"][0]["kind"] == "robot");
  CHECK(doc["files"][0]["ok"] == true);
  CHECK(doc["files"][1]["kind"] == "catalog");
  CHECK(doc["files"][1]["errors"].empty());
}

TEST_CASE("malformed files exit 2 with the file and the JSON path, never a signal") {
  ScratchDir dir;
  json robot = json::parse(R"({"schema": "armcap.robot/1", "name": "arm", "joints": [
      {"name": "j1", "dh": {"a": 0.1, "alpha": 0, "d": 0}, "link": {"mass": "-1 kg"}}]})");
  const std::string bad_mass = dir.write_json("arm.json", robot);
  const auto r = run_cli("validate " + bad_mass);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error: " + bad_mass +
                      ": /joints/0/link/mass: must be a non-negative mass, got \"-1 kg\"") !=
        std::string::npos);

  const std::string cases[] = {
      dir.write("truncated.json", "{\"schema\": \"armcap.robot/1\", \"joints\": ["),
      dir.write("empty.json", ""),
      dir.write("binary.json", std::string("\x00\xff\xfe{", 4)),
      dir.write("number.json", "42"),
      dir.write("schema.json", R"({"schema": "armcap.robbot/1"})"),
      dir.write("deep.json", std::string(100000, '[') + std::string(100000, ']')),
      dir.path("does-not-exist.json"),
  };
  for (const auto& file : cases) {
    CAPTURE(file);
    const auto out = run_cli("validate " + file);
    CHECK(out.exit_code == 2);
    CHECK(out.output.find("error: " + file) != std::string::npos);
  }
  const auto json_out = run_cli("validate --json " + bad_mass);
  CHECK(json_out.exit_code == 2);
  const auto doc = json::parse(json_out.output.substr(0, json_out.output.find("\nerror:")));
  CHECK(doc["files"][0]["ok"] == false);
  CHECK(doc["files"][0]["errors"][0].get<std::string>().find("/joints/0/link/mass") !=
        std::string::npos);
}

TEST_CASE("validate --robot checks a task's joint count") {
  ScratchDir dir;
  json task = {{"schema", "armcap.task/1"},
               {"name", "three values"},
               {"trajectory", {{"waypoints", {{0, 0, 0}, {1, 1, 1}}}, {"durations", {"1 s"}}}}};
  const std::string file = dir.write_json("task.json", task);
  CHECK(run_cli("validate " + file).exit_code == 0);  // alone it is consistent
  const auto r = run_cli("validate --robot " + kRobots + "/sainsmart_s5.json " + file);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("/trajectory/waypoints/0: has 3 values, but robot \"SainSmart S5 (BRCD)\" "
                      "has 4 joints") != std::string::npos);
}
