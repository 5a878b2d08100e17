// Design sweeps: shards and threads agree with one whole run, the Pareto front against a brute
// force written here, each design's payload against the payload command on that design's robot.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "armcap/sizing/sweep.hpp"
#include "planar_arm.hpp"
#include "support.hpp"

// Last: <sys/wait.h> brings <signal.h>, whose si_value macro would rename a field of units.hpp.
#include <sys/wait.h>

using armcap::test::read_file;
using armcap::test::run_cli;
using armcap::test::ScratchDir;
using armcap::test::source_path;
using nlohmann::json;

namespace {

// A small sweep of the SainSmart's pick and place (or `robot`): 2·3·2·2 servo sets, two time
// scales.
// Servos of the hobby and the smart kind on one arm: the designs that mix voltages are swept
// as well (allow_mixed_voltages), so that the engine is tried on both kinds at once.
std::string small_spec(const ScratchDir& dir,
                       const std::string& robot = source_path("robots/sainsmart_s5.json")) {
  const json spec = {{"schema", "armcap.sweep/1"},
                     {"allow_mixed_voltages", true},
                     {"robot", robot},
                     {"catalog", source_path("robots/actuators.json")},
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

// The front by brute force over the designs `counts` keeps (a payload among them): a design is
// on it unless another kept one carries at least as much with at most as much servo mass, and is
// better in one. Their indices, in the designs' order.
std::vector<std::size_t> brute_force_front(const std::vector<json>& designs,
                                           const std::function<bool(const json&)>& counts) {
  std::vector<std::size_t> expected;
  for (const json& a : designs) {
    if (!counts(a)) continue;
    bool dominated = false;
    for (const json& b : designs) {
      if (!counts(b)) continue;
      const double pa = a["payload_kg"], pb = b["payload_kg"], ma = a["actuator_mass_kg"],
                   mb = b["actuator_mass_kg"];
      if (pb >= pa && mb <= ma && (pb > pa || mb < ma)) dominated = true;
    }
    if (!dominated) expected.push_back(a["index"]);
  }
  return expected;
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
  // The small sweep at 100 g and at 600 g, which some designs cannot carry.
  json spec = json::parse(read_file(small_spec(dir)));
  spec["axes"]["payload"] = {"100 g", "600 g"};
  REQUIRE(run_cli("sweep " + dir.write_json("s.json", spec) + " --out " + dir.path("d.jsonl"))
              .exit_code == 0);
  std::vector<json> designs;
  for (const std::string& line : lines_of(read_file(dir.path("d.jsonl"))))
    designs.push_back(json::parse(line));
  // Brute force: a design is on the front unless another carries at least as much with at most
  // as much servo mass, and is better in one; by default among the feasible designs only.
  const auto brute_force = [&](bool all) {
    return brute_force_front(designs, [&](const json& d) {
      return d["payload_kg"].is_number() && (all || d["feasible"].get<bool>());
    });
  };
  const auto feasible = run_cli("--json pareto " + dir.path("d.jsonl"));
  const auto all = run_cli("--json pareto --all " + dir.path("d.jsonl"));
  REQUIRE(feasible.exit_code == 0);
  REQUIRE(all.exit_code == 0);
  CHECK(json::parse(feasible.output)["front"].get<std::vector<std::size_t>>() ==
        brute_force(false));
  CHECK(json::parse(all.output)["front"].get<std::vector<std::size_t>>() == brute_force(true));
  // The fronts differ: an infeasible design at 600 g is on the front of all of them.
  CHECK(brute_force(false) != brute_force(true));
  CHECK(!brute_force(false).empty());
}

TEST_CASE("pareto: designs equal in every objective are ties, one row, the objectives' columns") {
  // Designs that differ only in the design payload (50, 100, 200 g) have the same payload limit
  // and servo mass: the servos only set the limits of an arm whose links include them.
  const ScratchDir dir;
  json spec = json::parse(read_file(source_path("robots/sweeps/sainsmart_servos.json")));
  spec["robot"] = source_path("robots/sainsmart_s5.json");
  spec["task"] = source_path("robots/tasks/sainsmart_pick_place.json");
  spec["catalog"] = source_path("robots/actuators.json");
  spec["axes"]["actuators"] = {
      {"AX-12A"}, {"XL430-W250@12V", "XM430-W350"}, {"AX-12A"}, {"AX-12A"}};
  spec["axes"].erase("links");
  spec["axes"]["time_scale"] = {2};
  REQUIRE(run_cli("sweep " + dir.write_json("s.json", spec) + " --out " + dir.path("d.jsonl"))
              .exit_code == 0);
  const auto j = run_cli("--json pareto " + dir.path("d.jsonl"));
  REQUIRE(j.exit_code == 0);
  const json front = json::parse(j.output);
  std::vector<json> designs;
  for (const std::string& line : lines_of(read_file(dir.path("d.jsonl"))))
    designs.push_back(json::parse(line));
  REQUIRE(!front["ties"].empty());
  for (const json& group : front["ties"]) {
    REQUIRE(group.size() >= 2);
    const json& first = designs[group[0].get<std::size_t>()];
    for (const json& index : group) {
      const json& d = designs[index.get<std::size_t>()];
      CHECK(d["payload_kg"] == first["payload_kg"]);
      CHECK(d["actuator_mass_kg"] == first["actuator_mass_kg"]);
      CHECK(d["feasible"].get<bool>());
    }
    CHECK(designs[group[1].get<std::size_t>()]["design"]["payload_kg"] !=
          first["design"]["payload_kg"]);
  }
  // The text: one row a group, its ties named, the design payload shown; duration's column when
  // it is an objective.
  const auto text = run_cli("pareto " + dir.path("d.jsonl"));
  const std::string& t0 = std::to_string(front["ties"][0][0].get<int>());
  CHECK(text.output.find("design payload") != std::string::npos);
  CHECK(text.output.find(std::to_string(front["ties"][0][1].get<int>()) + ", " +
                         std::to_string(front["ties"][0][2].get<int>())) != std::string::npos);
  // What was read and left out, the front's size, a blank line, the header, then a row a group.
  CHECK(lines_of(text.output).size() == 4 + front["ties"].size());
  CHECK(t0 == std::to_string(front["front"][0].get<int>()));
  const auto with_duration =
      run_cli("pareto " + dir.path("d.jsonl") + " --objectives payload,mass,duration");
  CHECK(with_duration.output.find("duration") != std::string::npos);
  // 2.8 s of motion at time scale 2 and the 1 s hold at the end, which keeps its length.
  CHECK(with_duration.output.find("6.600 s") != std::string::npos);
}

TEST_CASE("sweep: a design's payload is the payload command's on that design's robot") {
  // Both ways a design is evaluated: with the torques shared (the SainSmart's link masses
  // include its servos) and with its own (the same arm, its servos' masses added to the links).
  const ScratchDir dir;
  json robot = json::parse(read_file(source_path("robots/sainsmart_s5.json")));
  for (const bool include : {true, false}) {
    CAPTURE(include);
    robot["link_masses_include_actuators"] = include;
    const std::string base = dir.write_json("base.json", robot);
    REQUIRE(run_cli("sweep " + small_spec(dir, base) + " --out " + dir.path("d.jsonl")).exit_code ==
            0);
    const std::vector<std::string> lines = lines_of(read_file(dir.path("d.jsonl")));
    for (const std::size_t index : {std::size_t{5}, std::size_t{29}}) {
      const json design = json::parse(lines[index]);
      json own = robot;
      for (std::size_t j = 0; j < 4; ++j)
        own["joints"][j]["actuator"] = design["design"]["actuators"][j];
      const std::string robot_file = dir.write_json("robot.json", own);
      const double scale = design["design"]["time_scale"];
      const auto r =
          run_cli("--json payload " + robot_file + " " +
                  source_path("robots/tasks/sainsmart_pick_place.json") + " --catalog " +
                  source_path("robots/actuators.json") + " --time-scale " + std::to_string(scale));
      REQUIRE(r.exit_code == 0);
      CHECK(json::parse(r.output)["payload_kg"].get<double>() ==
            doctest::Approx(design["payload_kg"].get<double>()).epsilon(1e-12));
    }
  }
}

TEST_CASE("sweep: servos of several voltages on one arm, with a supply and without") {
  const ScratchDir dir;
  const std::string omx = source_path("robots/open_manipulator_x.json");
  const std::string battery = source_path("robots/tasks/open_manipulator_x_battery.json");
  json spec = {
      {"schema", "armcap.sweep/1"},
      {"robot", omx},
      {"catalog", source_path("robots/actuators.json")},
      {"task", battery},
      {"axes",
       {{"actuators",
         {{"XM430-W350", "STS3215-C001"}, {"XM430-W350"}, {"XM430-W350"}, {"XM430-W350"}}}}}};
  // The battery's 11.1 V is beyond the STS3215's one catalog entry (7.4 V): refused, as power
  // refuses it, naming the candidate.
  auto r = run_cli("sweep " + dir.write_json("a.json", spec));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("a.json: /axes/actuators/0/1: a 11.10 V supply is outside the voltages "
                      "\"STS3215-C001\" is described at") != std::string::npos);
  // With the robot's own servos only, the design is the robot at 11.1 V: payload's answer.
  spec["axes"]["actuators"][0] = {"XM430-W350"};
  r = run_cli("sweep " + dir.write_json("b.json", spec) + " --out " + dir.path("b.jsonl"));
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("warning") == std::string::npos);
  const json design = json::parse(read_file(dir.path("b.jsonl")));
  const auto p = run_cli("--json payload " + omx + " " + battery);
  REQUIRE(p.exit_code == 0);
  CHECK(design["payload_kg"].get<double>() ==
        doctest::Approx(json::parse(p.output)["peak"]["payload_kg"].get<double>()).epsilon(1e-12));
  CHECK(design["continuous_payload_kg"].get<double>() ==
        doctest::Approx(json::parse(p.output)["continuous"]["payload_kg"].get<double>())
            .epsilon(1e-12));
  // The OpenManipulator-X's own 12 V supply holds too: the STS3215 is refused at it.
  spec["task"] = source_path("robots/tasks/open_manipulator_x_pick_place.json");
  spec["axes"]["actuators"][0] = {"XM430-W350", "STS3215-C001"};
  r = run_cli("sweep " + dir.write_json("c.json", spec));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("a 12.00 V supply is outside") != std::string::npos);
  // Without a supply (the SainSmart's) each servo is taken at its own voltage, and one bus feeds
  // an arm's servos: a design of 4.8 V and 12 V servos is infeasible, saying why, and a sweep of
  // only such designs is refused.
  spec["robot"] = source_path("robots/sainsmart_s5.json");
  spec["task"] = source_path("robots/tasks/sainsmart_pick_place.json");
  spec["axes"]["actuators"] = {
      {"MG996R@4.8V", "XM430-W350"}, {"MG996R@4.8V"}, {"MG996R@4.8V"}, {"MG996R@4.8V"}};
  r = run_cli("sweep " + dir.write_json("d.json", spec) + " --out " + dir.path("d.jsonl"));
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("warning") == std::string::npos);
  const std::vector<std::string> lines = lines_of(read_file(dir.path("d.jsonl")));
  REQUIRE(lines.size() == 2);
  const json one = json::parse(lines[0]), mixed = json::parse(lines[1]);
  CHECK(one["feasible"] == true);
  CHECK(mixed["feasible"] == false);
  CHECK(mixed["reason"] ==
        "its servos are described at 4.80 V, 12.00 V: one bus feeds an arm's servos (the spec's "
        "\"allow_mixed_voltages\" sweeps such designs)");
  // Its limits are still given: the servos at their own voltages.
  CHECK(mixed["payload_kg"].is_number());
  spec["axes"]["actuators"][1] = {"DS3218@5V"};
  r = run_cli("sweep " + dir.write_json("e.json", spec));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find(dir.path("e.json") +
                      ": /axes/actuators: every design mixes servos described at different "
                      "voltages (4.80 V, 5.00 V, 12.00 V)") != std::string::npos);
  // Allowed, every design is swept, with a warning that names the voltages.
  spec["allow_mixed_voltages"] = true;
  r = run_cli("sweep " + dir.write_json("f.json", spec) + " --out " + dir.path("f.jsonl"));
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("warning: " + dir.path("f.json") +
                      ": /allow_mixed_voltages: the candidates are described at 4.80 V, 5.00 V, "
                      "12.00 V") != std::string::npos);
  for (const std::string& line : lines_of(read_file(dir.path("f.jsonl"))))
    CHECK(json::parse(line).value("reason", std::string()).find("one bus") == std::string::npos);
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

namespace {

// Runs a shell command line; its exit code.
int shell(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The lines of every file, by design index.
std::map<std::size_t, std::string> by_index(const std::vector<std::string>& files) {
  std::map<std::size_t, std::string> out;
  for (const std::string& f : files)
    for (const std::string& line : lines_of(read_file(f)))
      out.emplace(json::parse(line)["index"].get<std::size_t>(), line);
  return out;
}

}  // namespace

TEST_CASE("sweep on existing engines: a Slurm job array and GNU parallel hold the whole run") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir);
  REQUIRE(run_cli("sweep " + spec + " --out " + dir.path("whole.jsonl")).exit_code == 0);
  const std::vector<std::string> whole = lines_of(read_file(dir.path("whole.jsonl")));

  // The job array's script, run as Slurm runs it: once per task, with the task's variables.
  std::vector<std::string> array_files;
  for (int id = 0; id < 3; ++id) {  // --array=0-2
    REQUIRE(shell("SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                  " SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 ARMCAP=" +
                  ARMCAP_CLI_PATH + " bash " + source_path("scripts/slurm/sweep.sbatch") + " " +
                  spec + " " + dir.path("array")) == 0);
    array_files.push_back(dir.path("array/shard-" + std::to_string(id + 1) + "-of-3.jsonl"));
  }
  const auto from_array = by_index(array_files);
  REQUIRE(from_array.size() == whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) CHECK(from_array.at(i) == whole[i]);
  CHECK(shell("bash " + source_path("scripts/slurm/sweep.sbatch") + " " + spec + " " +
              dir.path("array")) != 0);  // outside a job array it says so
  // An array with a step (--array=1-15:2): its 8 ids are shards 1..8 in order.
  std::vector<std::string> stepped;
  for (int id = 1; id <= 15; id += 2) {
    REQUIRE(shell("SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                  " SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=15 SLURM_ARRAY_TASK_STEP=2 "
                  "SLURM_ARRAY_TASK_COUNT=8 ARMCAP=" +
                  ARMCAP_CLI_PATH + " bash " + source_path("scripts/slurm/sweep.sbatch") + " " +
                  spec + " " + dir.path("stepped")) == 0);
    stepped.push_back(dir.path("stepped/shard-" + std::to_string((id + 1) / 2) + "-of-8.jsonl"));
  }
  const auto from_steps = by_index(stepped);
  REQUIRE(from_steps.size() == whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) CHECK(from_steps.at(i) == whole[i]);
  // A list of ids (--array=1,4,9) maps onto no range of shards: refused.
  CHECK(shell("SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=9 "
              "SLURM_ARRAY_TASK_COUNT=3 ARMCAP=" +
              std::string(ARMCAP_CLI_PATH) + " bash " + source_path("scripts/slurm/sweep.sbatch") +
              " " + spec + " " + dir.path("list")) == 2);

  // GNU parallel, four shards at once.
  REQUIRE(shell("parallel " + std::string(ARMCAP_CLI_PATH) + " sweep " + spec +
                " --threads 1 --shard {}/4 --out " + dir.path("p{}.jsonl") + " ::: 1 2 3 4") == 0);
  const auto from_parallel = by_index(
      {dir.path("p1.jsonl"), dir.path("p2.jsonl"), dir.path("p3.jsonl"), dir.path("p4.jsonl")});
  REQUIRE(from_parallel.size() == whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) CHECK(from_parallel.at(i) == whole[i]);
}

TEST_CASE("sweep --budget: a Latin hypercube sample, the same in every shard") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir);
  REQUIRE(run_cli("sweep " + spec + " --out " + dir.path("whole.jsonl")).exit_code == 0);
  const auto whole = by_index({dir.path("whole.jsonl")});
  const auto r = run_cli("sweep " + spec + " --budget 12 --out " + dir.path("b.jsonl"));
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("sampled by a Latin hypercube of 12") != std::string::npos);
  const auto sampled = by_index({dir.path("b.jsonl")});
  CHECK(sampled.size() >= 6);
  CHECK(sampled.size() <= 12);
  // Each sampled line is the whole run's line for that design.
  for (const auto& [index, line] : sampled) CHECK(whole.at(index) == line);
  // Every axis value with at least as many strata as values is sampled: both time scales.
  std::set<double> scales;
  for (const auto& [index, line] : sampled)
    scales.insert(json::parse(line)["design"]["time_scale"].get<double>());
  CHECK(scales.size() == 2);
  // Two shards of the same budget hold the same sample.
  REQUIRE(run_cli("sweep " + spec + " --budget 12 --shard 1/2 --out " + dir.path("s1.jsonl"))
              .exit_code == 0);
  REQUIRE(run_cli("sweep " + spec + " --budget 12 --shard 2/2 --out " + dir.path("s2.jsonl"))
              .exit_code == 0);
  CHECK(by_index({dir.path("s1.jsonl"), dir.path("s2.jsonl")}) == sampled);
  // A budget of the design count or more (48 here), up to the largest taken, is every design,
  // with no memory by the budget (10^8 once took 3.9 GB on a 4-design space).
  for (const char* budget : {"48", "1000000"}) {
    CAPTURE(budget);
    const std::string file = dir.path(std::string("all") + budget + ".jsonl");
    REQUIRE(run_cli("sweep " + spec + " --budget " + budget + " --out " + file).exit_code == 0);
    CHECK(read_file(file) == read_file(dir.path("whole.jsonl")));
  }
  CHECK(run_cli("sweep " + spec + " --budget 1000001").exit_code == 2);
}

TEST_CASE("sweep: feasible follows the task's checks, and an infeasible line says why") {
  const ScratchDir dir;
  json task = json::parse(read_file(source_path("robots/tasks/sainsmart_pick_place.json")));
  task.erase("robot");
  for (const bool check_rms : {false, true}) {
    CAPTURE(check_rms);
    task["check_rms"] = check_rms;
    json spec = json::parse(read_file(small_spec(dir)));
    spec["task"] = dir.write_json("task.json", task);
    spec["axes"]["payload"] = {"100 g", "1.5 kg"};  // within some servos' peak limits, and beyond
    const std::string file = dir.path("designs.jsonl");
    REQUIRE(run_cli("sweep " + dir.write_json("spec.json", spec) + " --out " + file).exit_code ==
            0);
    int feasible = 0, infeasible = 0;
    for (const std::string& line : lines_of(read_file(file))) {
      const json d = json::parse(line);
      const double m = d["design"]["payload_kg"];
      // A null limit is unbounded, unless the arm cannot hold even zero payload (no answer).
      const bool no_answer =
          d.value("reason", std::string()).find("cannot hold even zero payload") !=
          std::string::npos;
      const auto within = [&](const char* key) {
        return d[key].is_null() ? !no_answer : d[key].get<double>() >= m;
      };
      const bool peak = within("payload_kg");
      const bool continuous = !check_rms || within("continuous_payload_kg");
      CHECK(d["feasible"] == (peak && continuous));
      if (!d["feasible"].get<bool>()) CHECK(!d.value("reason", std::string()).empty());
      (d["feasible"].get<bool>() ? feasible : infeasible)++;
    }
    CHECK(feasible > 0);
    CHECK(infeasible > 0);
  }
}

TEST_CASE("pareto: its lines get the checks sweep files get, and one sweep's designs once each") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir);
  const std::string whole = dir.path("whole.jsonl");
  REQUIRE(run_cli("sweep " + spec + " --out " + whole).exit_code == 0);
  const std::string first = lines_of(read_file(whole)).front();
  const auto changed = [&](const std::string& name, const std::function<void(json&)>& change) {
    json d = json::parse(first);
    change(d);
    return dir.write(name, d.dump() + "\n");
  };
  struct Case {
    std::string file, message;
  };
  const std::vector<Case> cases = {
      {changed("huge.jsonl", [](json& d) { d["payload_kg"] = 1e308; }),
       "huge.jsonl: line 1: /payload_kg: 1e+308 kg is outside the accepted range of a mass"},
      {changed("negative.jsonl", [](json& d) { d["actuator_mass_kg"] = -5; }),
       "negative.jsonl: line 1: /actuator_mass_kg: must be non-negative"},
      {changed("minus.jsonl", [](json& d) { d["payload_kg"] = -1; }),
       "minus.jsonl: line 1: /payload_kg: must be non-negative"},
      {changed("string_index.jsonl", [](json& d) { d["index"] = "7"; }),
       "string_index.jsonl: line 1: /index: must be a whole number, got a string"},
      {changed("unknown.jsonl", [](json& d) { d["colour"] = "red"; }),
       "unknown.jsonl: line 1: /colour: unknown field \"colour\""},
      {dir.write("twice.jsonl", first.substr(0, first.size() - 1) + ",\"feasible\":true}\n"),
       "twice.jsonl: line 1: the key \"feasible\" appears twice"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const auto r = run_cli("pareto " + c.file);
    CHECK(r.exit_code == 2);
    CHECK_MESSAGE(r.output.find(c.message) != std::string::npos, r.output);
  }
  // The same file twice would put every design on the front twice.
  const auto same = run_cli("pareto " + whole + " " + whole);
  CHECK(same.exit_code == 2);
  CHECK(same.output.find("line 1: index 0 was read already, at line 1 of " + whole) !=
        std::string::npos);
  // A design of another sweep (three servos) among this one's.
  const std::string other = changed("other.jsonl", [](json& d) {
    d["index"] = 100000;
    d["design"]["actuators"].erase(0);
  });
  const auto mixed = run_cli("pareto " + whole + " " + other);
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.output.find("other.jsonl: line 1: is a design of another sweep") !=
        std::string::npos);
  // Past the size pareto reads: refused by the file's size before a byte is read (a sparse file).
  const std::string big = dir.path("big.jsonl");
  std::filesystem::resize_file(dir.write("big.jsonl", ""), 600ull * 1024 * 1024);
  const auto too_big = run_cli("pareto " + big);
  CHECK(too_big.exit_code == 2);
  CHECK(too_big.output.find("more than the 512 MiB armcap pareto reads") != std::string::npos);
}

TEST_CASE("sweep: a link scaled by s carries what its closed form says") {
  // One link held level: a link of the same cross-section scaled by s has mass m·s, its center
  // at lc·s and its tip at l·s, so the payload at the tip is (τ_stall − m·g·lc·s²) / (g·l·s).
  const double l = 0.3, lc = 0.15, m = 0.5, I = 0.002, g = 9.81, stall = 3.0;
  armcap::RobotDescription d = armcap::test::planar_arm(1, &l, &lc, &m, &I);
  armcap::Actuator servo;
  servo.name = "servo";
  servo.stall_torque = stall;
  servo.no_load_speed = 5.0;
  servo.mass = 0.05;
  d.joints[0].actuator = servo;
  const armcap::Robot robot(d);
  armcap::Task task;
  task.name = "hold level";
  task.trajectory.waypoints = {{0.0}, {0.0}};
  task.trajectory.durations = {1.0};
  task.trajectory.samples_per_segment = 20;
  task.payload.body.mass = 0.1;
  armcap::ActuatorCatalog catalog;
  catalog.actuators = {servo};
  armcap::SweepSpec spec;
  spec.file = "sweep";
  spec.actuators = {{"servo"}};
  spec.time_scales = {1.0};
  spec.payloads = {0.1};
  spec.links = {{"j1", {0.5, 1.0, 2.0}}};
  const armcap::SweepEvaluator sweep(spec, robot, task, catalog);
  REQUIRE(sweep.count() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    const armcap::DesignResult r = sweep.evaluate(i);
    const double s = r.link_factors[0];
    CAPTURE(s);
    REQUIRE(r.payload_kg);
    CHECK(*r.payload_kg ==
          doctest::Approx((stall - m * g * lc * s * s) / (g * l * s)).epsilon(1e-9));
  }
}

TEST_CASE("sweep --resume: a shard killed anywhere continues to the uninterrupted output") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir), file = dir.path("shard.jsonl");
  REQUIRE(run_cli("sweep " + spec + " --shard 2/3 --out " + dir.path("whole.jsonl")).exit_code ==
          0);
  const std::string whole = read_file(dir.path("whole.jsonl"));
  // What a kill leaves: whole lines, and perhaps a torn one; every cut of the file resumes to the
  // same bytes (the first byte, inside the first line, on a line break, inside the last line).
  std::vector<std::size_t> cuts = {0,
                                   1,
                                   whole.find('\n'),
                                   whole.find('\n') + 1,
                                   whole.size() / 2,
                                   whole.size() - 2,
                                   whole.size() - 1,
                                   whole.size()};
  std::mt19937 rng(47);
  for (int i = 0; i < 12; ++i)
    cuts.push_back(std::uniform_int_distribution<std::size_t>(0, whole.size())(rng));
  for (const std::size_t cut : cuts) {
    CAPTURE(cut);
    dir.write("shard.jsonl", whole.substr(0, cut));
    const auto r = run_cli("sweep " + spec + " --shard 2/3 --resume --out " + file);
    REQUIRE_MESSAGE(r.exit_code == 0, r.output);
    CHECK(read_file(file) == whole);
    const bool torn = cut > 0 && whole[cut - 1] != '\n';
    CHECK((r.output.find("its torn last line redone") != std::string::npos) == torn);
  }
  // Resuming a whole file evaluates nothing more; no file at all is a fresh start.
  std::filesystem::remove(file);
  REQUIRE(run_cli("sweep " + spec + " --shard 2/3 --resume --out " + file).exit_code == 0);
  CHECK(read_file(file) == whole);
  const auto again = run_cli("sweep " + spec + " --shard 2/3 --resume --out " + file);
  CHECK(again.exit_code == 0);
  CHECK(again.output.find("resumed after " + std::to_string(lines_of(whole).size())) !=
        std::string::npos);
  CHECK(read_file(file) == whole);
}

TEST_CASE("sweep --resume: killed by SIGKILL while it writes, run again until it is done") {
  const ScratchDir dir;
  // The bundled sweep (3,888 designs) on one thread, killed after a random few milliseconds
  // each time, then resumed: the output is the uninterrupted run's, byte for byte.
  json spec = json::parse(read_file(source_path("robots/sweeps/sainsmart_servos.json")));
  spec["robot"] = source_path("robots/sainsmart_s5.json");
  spec["task"] = source_path("robots/tasks/sainsmart_pick_place.json");
  spec["catalog"] = source_path("robots/actuators.json");
  const std::string s = dir.write_json("s.json", spec), file = dir.path("killed.jsonl");
  REQUIRE(run_cli("sweep " + s + " --threads 1 --out " + dir.path("whole.jsonl")).exit_code == 0);
  const std::string whole = read_file(dir.path("whole.jsonl"));
  std::mt19937 rng(9);
  int kills = 0;
  for (int run = 0; run < 60; ++run) {
    const int ms = std::uniform_int_distribution<int>(5, 60)(rng);
    const int status = std::system((std::string("timeout -s KILL ") + std::to_string(ms / 1000.0) +
                                    " " + ARMCAP_CLI_PATH + " sweep " + s +
                                    " --threads 1 --resume --out " + file + " >/dev/null 2>&1")
                                       .c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
    ++kills;
  }
  CHECK(kills > 0);  // it was killed at least once along the way
  REQUIRE(run_cli("sweep " + s + " --threads 1 --resume --out " + file).exit_code == 0);
  CHECK(read_file(file) == whole);
}

TEST_CASE("sweep --resume: the file of another sweep or another shard is refused, unchanged") {
  const ScratchDir dir;
  const std::string spec = small_spec(dir);
  REQUIRE(run_cli("sweep " + spec + " --shard 1/3 --out " + dir.path("one.jsonl")).exit_code == 0);
  const std::string one = read_file(dir.path("one.jsonl"));
  // Shard 1's lines resumed as shard 2's.
  auto r = run_cli("sweep " + spec + " --shard 2/3 --resume --out " + dir.path("one.jsonl"));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("first line: holds design 0, which the shard does not have") !=
        std::string::npos);
  CHECK(read_file(dir.path("one.jsonl")) == one);
  // The same shard of another sweep (another payload axis): the same indices, other designs.
  json other = json::parse(read_file(spec));
  other["axes"]["payload"] = {"150 g"};
  r = run_cli("sweep " + dir.write_json("other.json", other) + " --shard 1/3 --resume --out " +
              dir.path("one.jsonl"));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("with other axes than the spec's") != std::string::npos);
  CHECK(read_file(dir.path("one.jsonl")) == one);
  // Not a sweep's output at all, and --resume without --out.
  dir.write("text.jsonl", "hello\nworld\n");
  r = run_cli("sweep " + spec + " --resume --out " + dir.path("text.jsonl"));
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("is not a design line") != std::string::npos);
  CHECK(run_cli("sweep " + spec + " --resume").exit_code == 2);
}

TEST_CASE("pareto --where and --group-by: the fronts of the designs with those axes fixed") {
  const ScratchDir dir;
  json spec = json::parse(read_file(small_spec(dir)));
  spec["axes"]["payload"] = {"100 g", "300 g"};
  spec["axes"]["links"] = {{"shoulder", {0.8, 1.2}}};
  REQUIRE(run_cli("sweep " + dir.write_json("s.json", spec) + " --out " + dir.path("d.jsonl"))
              .exit_code == 0);
  std::vector<json> designs;
  for (const std::string& line : lines_of(read_file(dir.path("d.jsonl"))))
    designs.push_back(json::parse(line));
  // Brute force over the designs a predicate keeps: feasible, and not dominated in payload up and
  // servo mass down by another kept one.
  const auto front_of = [&](const std::function<bool(const json&)>& keep) {
    return brute_force_front(designs, [&](const json& d) {
      return keep(d) && d["payload_kg"].is_number() && d["feasible"].get<bool>();
    });
  };
  const auto pareto = [&](const std::string& options) {
    const auto r = run_cli("--json pareto " + dir.path("d.jsonl") + " " + options);
    REQUIRE_MESSAGE(r.exit_code == 0, r.output);
    return json::parse(r.output);
  };
  const auto at = [](const json& d, double scale, double shoulder) {
    return std::abs(d["design"]["time_scale"].get<double>() - scale) < 1e-12 &&
           std::abs(d["design"]["links"]["shoulder"].get<double>() - shoulder) < 1e-12;
  };
  const json fixed = pareto("--where 'time_scale=1,links.shoulder=1.2'");
  CHECK(fixed["front"].get<std::vector<std::size_t>>() ==
        front_of([&](const json& d) { return at(d, 1, 1.2); }));
  // Each filter says how many it removed of those the filters before it kept: half each here.
  CHECK(fixed["filters"][0]["removed"] == designs.size() / 2);
  CHECK(fixed["filters"][1]["removed"] == designs.size() / 4);
  // A range with units, and a servo on a joint.
  const json range = pareto("--where 'payload=50g..0.2 kg,actuators.2=XM430-W350'");
  CHECK(range["front"].get<std::vector<std::size_t>>() == front_of([](const json& d) {
          return d["design"]["payload_kg"].get<double>() < 0.2 &&
                 d["design"]["actuators"][1] == "XM430-W350";
        }));
  // One front per time scale.
  const json grouped = pareto("--where links.shoulder=0.8 --group-by time_scale");
  REQUIRE(grouped["groups"].size() == 2);
  for (const json& g : grouped["groups"]) {
    const double scale = g["value"];
    CHECK(g["front"].get<std::vector<std::size_t>>() ==
          front_of([&](const json& d) { return at(d, scale, 0.8); }));
  }
  // The text lists each front's designs with their servos joint by joint.
  const auto text = run_cli("pareto " + dir.path("d.jsonl") + " --group-by time_scale");
  CHECK(text.output.find("time_scale = 1.000: ") != std::string::npos);
  CHECK(text.output.find("time_scale = 2.000: ") != std::string::npos);
  CHECK(text.output.find("joint 1  joint 2") != std::string::npos);
  // Filters that are none.
  for (const char* bad : {"'time_scale'", "'speed=1'", "'payload=1 m'", "'time_scale=2..1'"}) {
    CAPTURE(bad);
    const auto r = run_cli("pareto " + dir.path("d.jsonl") + " --where " + bad);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("--where") != std::string::npos);
  }
  CHECK(run_cli("pareto " + dir.path("d.jsonl") + " --group-by links.elbow").exit_code == 2);
}
