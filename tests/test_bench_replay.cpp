// armcap replay against BAM's own simulator: the reference rollouts in tests/data/bam/replay/
// were made by scripts/bam-reference with Rhoban/bam at commit 1b5a1ce (its
// Simulator.rollout_log(log, simulate_control=True)) on XL330 logs recorded on BAM's bench
// (bam/data.bak/processed/ at commit af22604) and on a synthetic raw STS3215 log resampled by
// BAM's bam/process.py.

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "armcap/io/bench_log_file.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/model/position_controller.hpp"
#include "armcap/report/replay_answer.hpp"
#include "support.hpp"

using armcap::test::read_file;
using armcap::test::run_cli;
using armcap::test::source_path;
using nlohmann::json;

namespace {

const armcap::ActuatorCatalog& bundled_catalog() {
  static const armcap::ActuatorCatalog catalog =
      armcap::load_catalog(source_path("robots/actuators.json"));
  return catalog;
}

// The replay of `reference`'s log under each of its models equals BAM's rollout sample by
// sample and in its MAE.
void check_against_bam(const std::string& reference_file, const std::string& actuator) {
  const json reference = json::parse(read_file(source_path(reference_file)));
  for (const auto& [model, expected] : reference["models"].items()) {
    CAPTURE(reference_file);
    CAPTURE(model);
    armcap::ReplayQuery q;
    q.logs = {source_path(reference["log"])};
    q.actuator = actuator;
    q.model = source_path(expected["params"]);
    const armcap::ReplayAnswer a = armcap::replay_answer(q, bundled_catalog());
    REQUIRE(a.logs.size() == 1);
    const std::vector<double>& simulated = a.logs[0].rollout.position;
    const auto& bam = expected["positions_rad"];
    REQUIRE(simulated.size() == bam.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < simulated.size(); ++k)
      worst = std::max(worst, std::abs(simulated[k] - bam[k].get<double>()));
    CHECK(worst <= 1e-9);
    CHECK(a.logs[0].rollout.mae ==
          doctest::Approx(expected["mae_rad"].get<double>()).epsilon(1e-12));
  }
}

}  // namespace

TEST_CASE("replay: every XL330 bench log under BAM's m1-m6 is BAM's rollout, sample by sample") {
  for (const char* log :
       {"2026-01-15_10h28m17", "2026-01-15_10h29m04", "2026-01-15_10h29m29", "2026-01-15_10h29m47"})
    check_against_bam(std::string("tests/data/bam/replay/") + log + ".json", "XL330-M288");
}

TEST_CASE("replay: a raw STS3215 log is resampled as BAM's process.py and rolled out as BAM's") {
  // The 12 V fit refines the controller (error_gain_ratio 0.975) and its goal's rate limit
  // (14.6 rad/s); the log has an arm mass, a hold, a swing and a drop with the torque off.
  check_against_bam("tests/data/bam/replay/synthetic_sts3215.json", "STS3215-C018");
  const json reference =
      json::parse(read_file(source_path("tests/data/bam/replay/synthetic_sts3215.json")));
  armcap::ReplayQuery q;
  q.logs = {source_path(reference["log"])};
  q.actuator = "STS3215-C018";
  const armcap::ReplayAnswer a = armcap::replay_answer(q, bundled_catalog());
  const auto& timestamps = reference["processed_timestamps_s"];
  REQUIRE(a.logs[0].log.entries.size() == timestamps.size());
  for (std::size_t k = 0; k < timestamps.size(); ++k)
    CHECK(a.logs[0].log.entries[k].timestamp == timestamps[k].get<double>());
  CHECK(a.logs[0].resampled);
}

TEST_CASE("replay: the hold at the end of the goal's rest, within the sag worked by hand") {
  // The synthetic log rests its goal at -90° from 0.3 s to 2 s, the torque on, under the 12 V
  // STS3215's BAM fit (robots/bam/feetech_sts3215_12V/m1.json): kt 1.44399 N·m/A, R 2.02956 Ω,
  // Coulomb friction 0.195871 N·m, error_gain_ratio 0.975452, q_offset 0.0945256 rad; BAM's
  // STS3215 error gain 0.166 duty/rad per kp; the log's kp 32 and vin 12 V. At rest the motor's
  // torque kt·V/R·duty, duty = kp·0.166·ratio·(goal − q), balances gravity on the pendulum,
  // (0.3 + 0.05/2) kg · 9.80665 m/s² · 0.15 m · sin(q + q_offset), within the Coulomb band.
  const json reference =
      json::parse(read_file(source_path("tests/data/bam/replay/synthetic_sts3215.json")));
  armcap::ReplayQuery q;
  q.logs = {source_path(reference["log"])};
  q.actuator = "STS3215-C018";
  q.model = source_path("robots/bam/feetech_sts3215_12V/m1.json");
  const armcap::ReplayAnswer a = armcap::replay_answer(q, bundled_catalog());
  const armcap::ReplayedLog& r = a.logs[0];
  REQUIRE(r.rollout.hold_simulated);
  // The rest's last entry: the last whose goal is still -90°.
  std::size_t last = 0;
  for (std::size_t k = 0; k < r.log.entries.size(); ++k)
    if (std::abs(r.log.entries[k].goal_position + M_PI / 2) < 1e-12) last = k;
  const double bam_q = reference["models"]["m1"]["positions_rad"][last].get<double>();
  const double goal = r.log.entries[last].goal_position;
  CHECK(*r.rollout.hold_simulated == doctest::Approx(goal - bam_q).epsilon(1e-9));
  CHECK(*r.rollout.hold_measured == doctest::Approx(goal - r.log.entries[last].position));
  const double stiffness = 1.443985897804671 * 12.0 / 2.0295624974250366 * 32 * 0.166 *
                           0.9754522802666795;  // N·m per radian of error
  const double gravity =
      (0.3 + 0.05 / 2) * 9.80665 * 0.15 * std::abs(std::sin(bam_q + 0.09452559263254567));
  const double coulomb = 0.1958711784097532;
  // Gravity pulls the pendulum down toward 0, so it rests above the goal: goal − q < 0.
  CHECK(*r.rollout.hold_simulated <= -(gravity - coulomb) / stiffness);
  CHECK(*r.rollout.hold_simulated >= -(gravity + coulomb) / stiffness);
}

TEST_CASE("replay: a bad log is exit 2 naming the file and the entry, and nothing is written") {
  armcap::test::ScratchDir dir;
  const json good =
      json::parse(read_file(source_path("robots/bench_logs/xl330/2026-01-15_10h28m17.json")));
  const std::string catalog =
      " --actuator XL330-M288 --catalog " + source_path("robots/actuators.json");
  const auto check = [&](const std::string& name, const std::function<void(json&)>& edit,
                         const std::string& expected) {
    json log = good;
    edit(log);
    const std::string file = dir.write_json(name, log);
    const std::string out = dir.path(name + ".csv");
    const auto r = run_cli("replay " + file + catalog + " --out " + out);
    CAPTURE(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(file + ": " + expected) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  };
  check(
      "no_kp.json", [](json& l) { l.erase("kp"); }, "/kp: missing required field \"kp\"");
  check(
      "no_goal.json", [](json& l) { l["entries"][7].erase("goal_position"); },
      "/entries/7/goal_position: missing required field");
  check(
      "backwards.json", [](json& l) { l["entries"][5]["timestamp"] = 0.001; },
      "/entries/5/timestamp: runs backwards");
  check(
      "no_entries.json", [](json& l) { l["entries"] = json::array(); }, "/entries: must have");
  check(
      "text.json", [](json& l) { l["entries"][3]["position"] = "x"; },
      "/entries/3/position: must be a number");
  check(
      "no_length.json", [](json& l) { l["length"] = 0; }, "/length: must be positive");
  check(
      "typo.json", [](json& l) { l["entries"][2]["goal"] = 0.1; }, "/entries/2/goal");
  // A raw log (no dt) needs two entries to be resampled between.
  check(
      "one_raw.json",
      [](json& l) {
        l.erase("dt");
        l["entries"] = json::array({l["entries"][0]});
      },
      "/entries: must have 2 to");
  const std::string file = dir.write_json("ok.json", good);
  const auto unknown = run_cli("replay " + file + " --actuator STS3215 --catalog " +
                               source_path("robots/actuators.json"));
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.output.find("did you mean \"STS3215-C001\" or \"STS3215-C018\"?") !=
        std::string::npos);
  const auto hobby = run_cli("replay " + file + " --actuator MG996R --catalog " +
                             source_path("robots/actuators.json"));
  CHECK(hobby.exit_code == 2);
  CHECK(hobby.output.find("MG996R has no position controller") != std::string::npos);
  const auto no_volts = run_cli("replay " + file + catalog + " --vin logged --model " +
                                source_path("robots/bam/xl330/m6.json"));
  CHECK(no_volts.exit_code == 0);  // every entry logs input_volts
}
