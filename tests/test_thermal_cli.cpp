// armcap thermal on the lever bench of SO-ARM100 issue #134 (robots/sts3215_bench.json): a
// servo holding a still load takes a constant heat, so its temperatures and its thermal payload
// have closed forms; and --fit on a generated log (tests/data/thermal).

#include <cmath>
#include <filesystem>

#include "armcap/core/number_text.hpp"

#include "support.hpp"

using namespace armcap;
using armcap::test::run_cli;
using armcap::test::source_path;

namespace {

// The STS3215-C018 at 12 V (robots/actuators.json): stall 30 kgf·cm at 2.7 A, no load 0.18 A.
constexpr double kStall = 30.0 * 9.80665 * 0.01, kStallCurrent = 2.7, kNoLoad = 0.18;
constexpr double kResistance = 12.0 / kStallCurrent,
                 kTorqueConstant = kStall / (kStallCurrent - kNoLoad);
// Its gearbox's Coulomb friction, which helps a still hold (BAM's rule: the motor gives the
// smallest torque that holds): friction_base of robots/bam/feetech_sts3215_12V/m1.json.
constexpr double kHoldFriction = 0.1958711784097532;
// Its estimated network: the total resistance from winding to air.
constexpr double kTotal = 0.84 + 2.1, kAlpha = 0.0039, kLever = 0.15, kG = 9.80665;

double hold_heat(double kg) {
  const double i = kNoLoad + (kg * kG * kLever - kHoldFriction) / kTorqueConstant;
  return i * i * kResistance;
}

nlohmann::json thermal(const std::string& extra) {
  const auto r = run_cli("--json thermal " + source_path("robots/sts3215_bench.json") + " " +
                         source_path("robots/tasks/sts3215_hold_1kg.json") + " " + extra);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.output);
}

}  // namespace

TEST_CASE("thermal: a still hold's heat, steady state and thermal payload in closed form") {
  const nlohmann::json j = thermal("");
  const nlohmann::json& joint = j["joints"][0];
  for (const char* key :
       {"temperature_peak_C", "steady_state_peak_C", "time_to_limit_s", "limit_C"})
    CHECK(joint.contains(key));
  CHECK(j.contains("thermal_payload_kg"));
  // 1 kg on 15 cm: I = 0.18 A + (1.471 N·m − the friction's 0.196 N·m) / k_t, the heat I²·R.
  const double p = hold_heat(1.0);
  CHECK(joint["heat_mean_W"].get<double>() == doctest::Approx(p).epsilon(1e-9));
  // Constant heat at 25 °C air: θ = P·R_t·(1 + α·θ), so θ = P·R_t / (1 − α·P·R_t); issue #134
  // saw 48 °C.
  const double rise = p * kTotal / (1.0 - kAlpha * p * kTotal);
  CHECK(joint["steady_state_peak_C"].get<double>() == doctest::Approx(25.0 + rise).epsilon(1e-9));
  CHECK(joint["steady_state_peak_C"].get<double>() == doctest::Approx(48.0).epsilon(0.01));
  CHECK(joint["time_to_limit_s"].is_null());
  CHECK(joint["limit_C"].get<double>() == 70.0);
  CHECK(joint["estimated"].get<bool>());
  // The thermal payload holds the winding at 70 °C: a rise of 45 K takes P = 45 / (R_t·(1 + 45α)),
  // the current √(P/R), the mass ((I − I₀)·k_t + the friction) / (g·L).
  const double heat = 45.0 / (kTotal * (1.0 + 45.0 * kAlpha));
  const double kg =
      ((std::sqrt(heat / kResistance) - kNoLoad) * kTorqueConstant + kHoldFriction) / (kG * kLever);
  CHECK(j["thermal_payload_kg"].get<double>() == doctest::Approx(kg).epsilon(1e-5));
}

TEST_CASE("thermal: issue #134's ten minutes, and the time to the limit of a heavier hold") {
  // The estimate was made so that 15 kgf·cm warms it by 15 K in 10 minutes (its source).
  const nlohmann::json ten = thermal("--duration '10 min'");
  CHECK(ten["duration_s"].get<double>() == 600.0);
  CHECK(ten["joints"][0]["temperature_peak_C"].get<double>() ==
        doctest::Approx(40.0).epsilon(0.005));
  // 1.5 kg passes the limit: a time, and the steady state above it.
  const nlohmann::json heavy = thermal("--payload 1.5kg --cycles 100");
  CHECK(heavy["cycles"].get<long long>() == 100);
  const nlohmann::json& joint = heavy["joints"][0];
  CHECK(joint["steady_state_peak_C"].get<double>() > 70.0);
  const double t = joint["time_to_limit_s"].get<double>();
  CHECK(t > 600.0);  // after the 10 minutes that warm 1 kg by 15 K
  CHECK(t < 3600.0);
  // Run until then, the peak is the limit.
  const nlohmann::json until = thermal("--payload 1.5kg --duration " + std::to_string(t) + "s");
  CHECK(until["joints"][0]["temperature_peak_C"].get<double>() ==
        doctest::Approx(70.0).epsilon(1e-6));
}

TEST_CASE("thermal --fit recovers the network a log was generated from") {
  const auto r =
      run_cli("--json thermal --fit " + source_path("tests/data/thermal/sts3215_hold.csv") +
              " --actuator STS3215-C018 --catalog " + source_path("robots/actuators.json"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  // tests/data/thermal/README.md: the parameters it was generated from.
  const std::pair<const char*, double> truth[] = {{"r_winding_housing", 0.65},
                                                  {"r_housing_ambient", 1.64},
                                                  {"tau_winding", 15.0},
                                                  {"tau_housing", 680.0}};
  for (const auto& [key, value] : truth) {
    CAPTURE(key);
    CHECK(std::abs(j["thermal"][key].get<double>() - value) <= j["uncertainty"][key].get<double>());
    CHECK(j["uncertainty"][key].get<double>() < 0.15 * value);
  }
}

TEST_CASE("thermal: what it refuses") {
  const std::string bench = source_path("robots/sts3215_bench.json"),
                    hold = source_path("robots/tasks/sts3215_hold_1kg.json");
  const auto none = run_cli("thermal " + source_path("robots/sainsmart_s5.json") + " " +
                            source_path("robots/tasks/sainsmart_pick_place.json"));
  CHECK(none.exit_code == 2);
  CHECK(none.output.find("no servo of SainSmart S5 (BRCD) gives \"thermal\" data") !=
        std::string::npos);
  const auto both = run_cli("thermal " + bench + " " + hold + " --cycles 3 --duration 1s");
  CHECK(both.exit_code == 2);
  const auto fit_and_robot = run_cli("thermal " + bench + " --fit x.csv --actuator STS3215-C018");
  CHECK(fit_and_robot.exit_code == 2);
  CHECK(fit_and_robot.output.find("give no ROBOT or TASK with it") != std::string::npos);
  const auto no_actuator =
      run_cli("thermal --fit " + source_path("tests/data/thermal/sts3215_hold.csv"));
  CHECK(no_actuator.exit_code == 2);
  CHECK(no_actuator.output.find("--actuator") != std::string::npos);
  const auto nothing = run_cli("thermal");
  CHECK(nothing.exit_code == 2);
  CHECK(nothing.output.find("give ROBOT and TASK, or --fit LOG.csv --actuator NAME") !=
        std::string::npos);
}

namespace {

// The largest load on the bench's lever whose steady state holds the winding at 70 °C, the
// motor's torque times `factor` (the task's continuous factor): closed form, as above.
double closed_form_thermal_payload(double factor) {
  const double heat = 45.0 / (kTotal * (1.0 + 45.0 * kAlpha));
  const double motor = (std::sqrt(heat / kResistance) - kNoLoad) * kTorqueConstant / factor;
  return (motor + kHoldFriction) / (kG * kLever);
}

}  // namespace

TEST_CASE("payload and size: the continuous limit from the heat where the servo has thermal data") {
  const std::string bench = source_path("robots/sts3215_bench.json");
  const std::string hold = source_path("robots/tasks/sts3215_hold_1kg.json");
  const auto payload = run_cli("--json payload " + bench + " " + hold);
  REQUIRE(payload.exit_code == 0);
  const nlohmann::json p = nlohmann::json::parse(payload.output);
  CHECK(p["continuous"]["basis"] == "thermal");
  CHECK(p["continuous"]["payload_kg"].get<double>() ==
        doctest::Approx(closed_form_thermal_payload(1.0)).epsilon(1e-5));
  // A continuous factor of 2: the heat of twice the torque.
  test::ScratchDir dir;
  nlohmann::json task = nlohmann::json::parse(test::read_file(hold));
  task["robot"] = bench;
  task["continuous_factor"] = 2;
  const auto doubled = run_cli("--json payload " + bench + " " + dir.write_json("task.json", task));
  REQUIRE(doubled.exit_code == 0);
  CHECK(nlohmann::json::parse(doubled.output)["continuous"]["payload_kg"].get<double>() ==
        doctest::Approx(closed_form_thermal_payload(2.0)).epsilon(1e-5));
  // Without thermal data, the RMS against the rating as before.
  const auto rated = run_cli("--json payload " + source_path("robots/sainsmart_s5.json") + " " +
                             source_path("robots/tasks/sainsmart_pick_place.json"));
  REQUIRE(rated.exit_code == 0);
  CHECK(nlohmann::json::parse(rated.output)["continuous"]["basis"] == "rms_rating");
  // size judges the servo by its heat: the steady state's rise against the limit's, 23 K of 45.
  const auto size = run_cli("--json size " + bench + " " + hold + " --catalog " +
                            source_path("robots/actuators.json"));
  REQUIRE(size.exit_code == 0);
  const nlohmann::json s = nlohmann::json::parse(size.output);
  const nlohmann::json& joint = s["joints"][0];
  CHECK(joint["given_actuator"] == "STS3215-C018");
  const double rise = hold_heat(1.0) * kTotal / (1.0 - kAlpha * hold_heat(1.0) * kTotal);
  CHECK(joint["given_rms_utilization"].get<double>() == doctest::Approx(rise / 45.0).epsilon(1e-9));
}

TEST_CASE("thermal: a runaway past its limit is said so, never an unbounded temperature") {
  test::ScratchDir dir;
  // The bench's servo shedding its heat through 60 K/W instead of 2.1 K/W: the hold's copper
  // loss, 7.19 W at 25 °C rising 0.39 %/K, gains k = 0.028 W/K against the network's 1/60.84 K/W
  // (k·R = 1.7 ≥ 1), so nothing bounds the winding; with its limit at 300 °C it passes it.
  const std::string hot = test::edited_catalog(dir, [](nlohmann::json& a) {
    if (a["name"] != "STS3215-C018") return;
    a["thermal"]["r_housing_ambient"] = "60 K/W";
    a["thermal"]["limit"] = "300 degC";
  });
  const std::string args = source_path("robots/sts3215_bench.json") + " " +
                           source_path("robots/tasks/sts3215_hold_1kg.json") + " --catalog " + hot +
                           " --duration \"100 h\" --out " + dir.path("trace.csv");
  const auto r = run_cli("--json thermal " + args);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output)["joints"][0];
  CHECK(j["runaway"] == true);
  CHECK(j["temperature_peak_C"].is_null());
  CHECK(j["end_winding_C"].is_null());
  const double when = j["time_to_limit_s"];
  CHECK(when > 0.0);
  CHECK(j["temperature_peak_reason"] ==
        "runs away: passes 300.0 °C " + armcap::fixed(when, 1) + " s from cold");
  // The trace stops at the limit: no cycle after it has a temperature.
  const std::string trace = test::read_file(dir.path("trace.csv"));
  CHECK(trace.find("e+") == std::string::npos);
  CHECK(trace.substr(trace.rfind('\n', trace.size() - 2) + 1).find(",,,") != std::string::npos);
  // Values no servo has are refused where they are read.
  test::edited_catalog(dir, [](nlohmann::json& a) {
    if (a["name"] == "STS3215-C018") a["thermal"]["r_housing_ambient"] = "1e-300 K/W";
  });
  const auto absurd = run_cli("thermal " + args);
  CHECK(absurd.exit_code == 2);
  CHECK(absurd.output.find("thermal/r_housing_ambient: a servo's thermal resistance is 0.001 to "
                           "1000 K/W, got \"1e-300 K/W\"") != std::string::npos);
}
