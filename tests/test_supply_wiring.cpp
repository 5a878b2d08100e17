// The supply's wiring (SO-ARM100 issue #132): a daisy chain's segment currents and the voltage
// each servo gets, worked by hand for servos that draw a constant current (their idle current)
// and, for one that draws a constant power, by the quadratic of P = I·(V − R·I).

#include <Eigen/LU>
#include <cmath>

#include "support.hpp"

using namespace armcap;
using armcap::test::run_cli;
using armcap::test::ScratchDir;

namespace {

// Three joints without gravity or motion: each servo holds zero torque, so it draws its motor's
// no-load loss I₀²·R and its idle current.
nlohmann::json arm(double no_load, double idle) {
  nlohmann::json actuator = {{"name", "bench servo"},      {"vendor", "test"},
                             {"voltage", "12 V"},          {"stall_torque", "2 N*m"},
                             {"no_load_speed", "5 rad/s"}, {"stall_current", "2 A"},
                             {"no_load_current", no_load}, {"idle_current", idle}};
  nlohmann::json joints = nlohmann::json::array();
  for (const char* name : {"a", "b", "c"})
    joints.push_back(
        {{"name", name},
         {"dh", {{"a", 0.1}, {"alpha", 0}, {"d", 0}, {"offset", 0}}},
         {"link", {{"mass", 0.1}, {"com", {0, 0, 0}}, {"inertia", {1e-5, 1e-5, 1e-5}}}},
         {"actuator", actuator}});
  return {{"schema", "armcap.robot/1"},
          {"name", "three servos"},
          {"gravity", {0, 0, 0}},
          {"joints", joints}};
}

nlohmann::json still_task(const nlohmann::json& supply) {
  return {{"schema", "armcap.task/1"},
          {"name", "hold still"},
          {"trajectory",
           {{"space", "joint"},
            {"profile", "quintic"},
            {"waypoints", {{0, 0, 0}, {0, 0, 0}}},
            {"durations", {"1 s"}},
            {"samples_per_segment", 4}}},
          {"supply", supply}};
}

nlohmann::json power(const nlohmann::json& robot, const nlohmann::json& supply) {
  ScratchDir dir;
  const auto r = run_cli("--json power " + dir.write_json("arm.json", robot) + " " +
                         dir.write_json("task.json", still_task(supply)));
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.output);
}

}  // namespace

TEST_CASE("a three-servo chain drawing constant currents, by hand") {
  // Chain order c, a, b (not the joints' order); b not the last joint by number.
  const nlohmann::json supply = {{"voltage", "12 V"},
                                 {"output_resistance", "0.1 ohm"},
                                 {"chain",
                                  {{{"joint", "c"}, {"resistance", "0.05 ohm"}, {"rating", "1 A"}},
                                   {{"joint", 1}, {"resistance", "100 mohm"}, {"rating", "3 A"}},
                                   {{"joint", "b"}, {"resistance", "0.2 Ω"}}}}};
  const nlohmann::json j = power(arm(0.0, 0.5), supply);
  // 0.5 A each: the supply gives 1.5 A, the segment to c carries all of it, to a 1 A, to b 0.5 A.
  const nlohmann::json& seg = j["bus"]["segments"];
  REQUIRE(seg.size() == 3);
  CHECK(seg[0]["to_joint"] == 3);
  CHECK(seg[1]["to_joint"] == 1);
  CHECK(seg[2]["to_joint"] == 2);
  CHECK(seg[0]["current_peak_A"].get<double>() == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(seg[1]["current_rms_A"].get<double>() == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(seg[2]["current_rms_A"].get<double>() == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(seg[0]["over_rating"].get<bool>());  // 1.5 A through a 1 A segment
  CHECK_FALSE(seg[1]["over_rating"].get<bool>());
  CHECK(seg[2]["rating_A"].is_null());
  // 12 V − 0.1·1.5 at the terminals, then 0.05·1.5, 0.1·1.0 and 0.2·0.5 down the chain.
  const double terminals = 12.0 - 0.15, vc = terminals - 0.075, va = vc - 0.1, vb = va - 0.1;
  CHECK(j["joints"][2]["voltage_min_V"].get<double>() == doctest::Approx(vc).epsilon(1e-12));
  CHECK(j["joints"][0]["voltage_min_V"].get<double>() == doctest::Approx(va).epsilon(1e-12));
  CHECK(j["joints"][1]["voltage_min_V"].get<double>() == doctest::Approx(vb).epsilon(1e-12));
  CHECK(j["bus"]["current_peak_A"].get<double>() == doctest::Approx(1.5).epsilon(1e-12));
  // Every servo stalled: its motor R = 12 V / 2 A = 6 ohm at 100 % duty, I = V/6 + 0.5 A. The
  // linear circuit by nodal analysis, unknowns (V_c, V_a, V_b): V_c = 12 − 0.15·ΣI,
  // V_a = V_c − 0.1·(I_a + I_b), V_b = V_a − 0.2·I_b.
  Eigen::Matrix3d a;
  Eigen::Vector3d rhs;
  const double g = 1.0 / 6.0, idle = 0.5;
  a << 1.0 + 0.15 * g, 0.15 * g, 0.15 * g,  // V_c + 0.15·(g·ΣV) = 12 − 0.15·3·idle
      -1.0, 1.0 + 0.1 * g, 0.1 * g,         // V_a − V_c + 0.1·g·(V_a + V_b) = −0.1·2·idle
      0.0, -1.0, 1.0 + 0.2 * g;             // V_b − V_a + 0.2·g·V_b = −0.2·idle
  rhs << 12.0 - 0.15 * 3.0 * idle, -0.1 * 2.0 * idle, -0.2 * idle;
  const Eigen::Vector3d v = a.lu().solve(rhs);
  const double total = g * v.sum() + 3.0 * idle;
  CHECK(j["bus"]["all_stalled_wired_A"].get<double>() == doctest::Approx(total).epsilon(1e-10));
  CHECK(seg[0]["all_stalled_A"].get<double>() == doctest::Approx(total).epsilon(1e-10));
  CHECK(seg[2]["all_stalled_A"].get<double>() == doctest::Approx(g * v(2) + idle).epsilon(1e-10));
  CHECK(j["bus"]["all_stalled_A"].get<double>() == doctest::Approx(3.0 * 2.5).epsilon(1e-12));
}

TEST_CASE("a servo drawing a constant power: its current solves P = I·(V − R·I)") {
  // No-load current 0.2 A in R = 12 V / 2 A = 6 ohm: P = 0.24 W, no idle current. Only joint 2
  // on the chain; the others at the supply's terminals.
  const nlohmann::json supply = {{"voltage", "12 V"},
                                 {"output_resistance", "0 ohm"},
                                 {"chain", {{{"joint", "b"}, {"resistance", "50 ohm"}}}}};
  const nlohmann::json j = power(arm(0.2, 0.0), supply);
  const double p = 0.2 * 0.2 * 6.0, r = 50.0, v = 12.0;
  const double i = (v - std::sqrt(v * v - 4.0 * r * p)) / (2.0 * r);
  CHECK(j["bus"]["segments"][0]["current_peak_A"].get<double>() ==
        doctest::Approx(i).epsilon(1e-10));
  CHECK(j["joints"][1]["voltage_min_V"].get<double>() == doctest::Approx(v - r * i).epsilon(1e-10));
  CHECK(j["joints"][1]["current_peak_A"].get<double>() == doctest::Approx(i).epsilon(1e-10));
  // The others draw P at the full 12 V.
  CHECK(j["joints"][0]["current_peak_A"].get<double>() == doctest::Approx(p / v).epsilon(1e-12));
  CHECK(j["joints"][0]["voltage_min_V"].get<double>() == 12.0);
}

TEST_CASE("wiring that cannot carry the servos: the bus collapses, exit 3") {
  const nlohmann::json supply = {{"voltage", "12 V"},
                                 {"chain", {{{"joint", "b"}, {"resistance", "1000 ohm"}}}}};
  ScratchDir dir;
  const auto r = run_cli("power " + dir.write_json("arm.json", arm(0.2, 0.0)) + " " +
                         dir.write_json("task.json", still_task(supply)));
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("the bus collapses") != std::string::npos);
  nlohmann::json bad = supply;
  bad["chain"][0]["joint"] = "d";
  const auto unknown = run_cli("power " + dir.write_json("arm2.json", arm(0.2, 0.0)) + " " +
                               dir.write_json("task2.json", still_task(bad)));
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.output.find("task2.json: /supply/chain/0/joint: no joint \"d\"") !=
        std::string::npos);
}

TEST_CASE("payload at the voltage the wiring leaves: the lever bench's stall torque, by hand") {
  // robots/sts3215_bench.json on a 0.5 ohm lead: holding 1 kg on 15 cm the STS3215-C018 (12 V,
  // 30 kgf·cm at 2.7 A, 0.18 A no load) draws I_m²·R over its own voltage, which the lead lowers
  // (what power reports for the task's 1 kg); its gearbox's Coulomb friction f helps the hold
  // (friction_base of robots/bam/feetech_sts3215_12V/m1.json), so the motor gives τ − f.
  const double stall = 30.0 * 9.80665 * 0.01, r = 12.0 / 2.7, i0 = 0.18, f = 0.1958711784097532;
  const double kt = stall / (2.7 - i0), lever = 0.15, g = 9.80665, lead = 0.5;
  const double im = i0 + (1.0 * g * lever - f) / kt, p = im * im * r;
  const double drawn = (12.0 - std::sqrt(144.0 - 4.0 * lead * p)) / (2.0 * lead);
  const double v = 12.0 - lead * drawn;
  // The payload limit is the payload held at the voltage that payload leaves (the fixed point):
  // the motor then stalls at full duty, drawing from the lead what it passes, v/R, so
  // v* = 12 − lead·v*/R, and holds τ_stall = k_t·(v*/R − I₀) with the friction's f beside it.
  const double v_limit = 12.0 / (1.0 + lead / r);
  const double kg = (kt * (v_limit / r - i0) + f) / (g * lever);
  ScratchDir dir;
  nlohmann::json robot =
      nlohmann::json::parse(test::read_file(test::source_path("robots/sts3215_bench.json")));
  robot["supply"] = {{"voltage", "12 V"}, {"output_resistance", lead}};
  nlohmann::json task = nlohmann::json::parse(
      test::read_file(test::source_path("robots/tasks/sts3215_hold_1kg.json")));
  const std::string robot_file = dir.write_json("bench.json", robot);
  task["robot"] = robot_file;
  const std::string catalog = test::source_path("robots/actuators.json");
  const auto power = run_cli("--json power " + robot_file + " " +
                             dir.write_json("hold.json", task) + " --catalog " + catalog);
  REQUIRE(power.exit_code == 0);
  CHECK(nlohmann::json::parse(power.output)["joints"][0]["voltage_min_V"].get<double>() ==
        doctest::Approx(v).epsilon(1e-12));
  const auto payload = run_cli("--json payload " + robot_file + " " + dir.path("hold.json") +
                               " --catalog " + catalog);
  REQUIRE(payload.exit_code == 0);
  CHECK(nlohmann::json::parse(payload.output)["peak"]["payload_kg"].get<double>() ==
        doctest::Approx(kg).epsilon(1e-9));
}
