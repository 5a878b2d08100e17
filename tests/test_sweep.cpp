// Design sweeps: shards and threads agree with one whole run, the Pareto front against a brute
// force written here, each design's payload against the payload command on that design's robot.

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "support.hpp"

using armcap::test::read_file;
using armcap::test::run_cli;
using armcap::test::ScratchDir;
using armcap::test::source_path;
using nlohmann::json;

namespace {

// A small sweep of the SainSmart's pick and place: 2·3·2·2 servo sets, two time scales.
std::string small_spec(const ScratchDir& dir) {
  const json spec = {{"schema", "armcap.sweep/1"},
                     {"robot", source_path("robots/sainsmart_s5.json")},
                     {"task", source_path("robots/tasks/sainsmart_pick_place.json")},
                     {"axes",
                      {{"actuators",
                        {{"MG996R@4.8V", "SG90"},
                         {"MG996R@4.8V", "DS3218@5V", "XM430-W350"},
                         {"MG996R@4.8V", "AX-12A"},
                         {"MG996R@4.8V", "SG90"}}},
                       {"time_scale", {1, 2}},
                       {"payload", {"100 g"}}}}};
  return dir.write_json("sweep.json", spec);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("sweep: shards hold every design once, and threads give the same bytes") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir);
  REQUIRE(run_cli("sweep " + spec + " --threads 1 --out " + dir.path("one.jsonl")).exit_code == 0);
  REQUIRE(run_cli("sweep " + spec + " --threads 3 --out " + dir.path("three.jsonl")).exit_code ==
          0);
  const std::string whole = read_file(dir.path("one.jsonl"));
  CHECK(read_file(dir.path("three.jsonl")) == whole);
  const std::vector<std::string> all = lines_of(whole);
  CHECK(all.size() == 2 * 3 * 2 * 2 * 2);
  std::map<std::size_t, std::string> from_shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string file = dir.path("shard" + std::to_string(k) + ".jsonl");
    REQUIRE(
        run_cli("sweep " + spec + " --shard " + std::to_string(k) + "/3 --out " + file).exit_code ==
        0);
    for (const std::string& line : lines_of(read_file(file))) {
      const std::size_t index = json::parse(line)["index"];
      CHECK(from_shards.count(index) == 0);  // exactly once
      from_shards[index] = line;
    }
  }
  REQUIRE(from_shards.size() == all.size());
  for (std::size_t i = 0; i < all.size(); ++i) CHECK(from_shards[i] == all[i]);
}

TEST_CASE("pareto: the front equals a brute-force one over the sweep's designs") {
  const ScratchDir dir;
  REQUIRE(run_cli("sweep " + small_spec(dir) + " --out " + dir.path("d.jsonl")).exit_code == 0);
  std::vector<json> designs;
  for (const std::string& line : lines_of(read_file(dir.path("d.jsonl"))))
    designs.push_back(json::parse(line));
  // Brute force: a design is on the front unless another carries at least as much with at most
  // as much servo mass, and is better in one.
  std::vector<std::size_t> expected;
  for (const json& a : designs) {
    if (!a["payload_kg"].is_number()) continue;
    bool dominated = false;
    for (const json& b : designs) {
      if (!b["payload_kg"].is_number()) continue;
      const double pa = a["payload_kg"], pb = b["payload_kg"], ma = a["actuator_mass_kg"],
                   mb = b["actuator_mass_kg"];
      if (pb >= pa && mb <= ma && (pb > pa || mb < ma)) dominated = true;
    }
    if (!dominated) expected.push_back(a["index"]);
  }
  const auto r = run_cli("--json pareto " + dir.path("d.jsonl"));
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.output)["front"].get<std::vector<std::size_t>>() == expected);
  CHECK(!expected.empty());
}

TEST_CASE("sweep: a design's payload is the payload command's on that design's robot") {
  const ScratchDir dir;
  REQUIRE(run_cli("sweep " + small_spec(dir) + " --out " + dir.path("d.jsonl")).exit_code == 0);
  const std::vector<std::string> lines = lines_of(read_file(dir.path("d.jsonl")));
  json robot = json::parse(read_file(source_path("robots/sainsmart_s5.json")));
  for (const std::size_t index : {std::size_t{5}, std::size_t{29}}) {
    const json design = json::parse(lines[index]);
    for (std::size_t j = 0; j < 4; ++j)
      robot["joints"][j]["actuator"] = design["design"]["actuators"][j];
    const std::string robot_file = dir.write_json("robot.json", robot);
    const std::string catalog = source_path("robots/actuators.json");
    const double scale = design["design"]["time_scale"];
    const auto r = run_cli("--json payload " + robot_file + " " +
                           source_path("robots/tasks/sainsmart_pick_place.json") + " --catalog " +
                           catalog + " --time-scale " + std::to_string(scale));
    REQUIRE(r.exit_code == 0);
    CHECK(json::parse(r.output)["payload_kg"].get<double>() ==
          doctest::Approx(design["payload_kg"].get<double>()).epsilon(1e-12));
  }
}

TEST_CASE("sweep: a bad spec is exit 2 with its JSON path") {
  const ScratchDir dir;
  json spec = json::parse(read_file(small_spec(dir)));
  spec["axes"]["actuators"][1][0] = "MG996";
  CHECK(run_cli("sweep " + dir.write_json("a.json", spec))
            .output.find("/axes/actuators/1/0: no actuator \"MG996\"") != std::string::npos);
  spec = json::parse(read_file(small_spec(dir)));
  spec["axes"]["actuators"].erase(3);
  const auto three = run_cli("sweep " + dir.write_json("b.json", spec));
  CHECK(three.exit_code == 2);
  CHECK(three.output.find("/axes/actuators: has 3 candidate lists") != std::string::npos);
  spec = json::parse(read_file(small_spec(dir)));
  spec["axes"]["time_scale"] = {0};
  CHECK(run_cli("sweep " + dir.write_json("c.json", spec)).exit_code == 2);
  CHECK(run_cli("sweep " + small_spec(dir) + " --shard 4/3").exit_code == 2);
  CHECK(run_cli("sweep " + small_spec(dir) + " --shard 1-3").exit_code == 2);
}
