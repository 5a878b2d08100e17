// Values typed on the command line: units as in the files, warnings for joint values outside
// their limits, and library argument errors named by the option they came from.

#include <doctest/doctest.h>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "support.hpp"

using armcap::test::run_cli;
using armcap::test::ScratchDir;
using armcap::test::source_path;
using nlohmann::json;

namespace {

const std::string kS5 = source_path("robots/sainsmart_s5.json");

json dynamics_json(const std::string& options) {
  const auto r = run_cli("dynamics --json " + kS5 + " --deg --q 0,0,90,0 " + options);
  REQUIRE_MESSAGE(r.exit_code == 0, r.output);
  return json::parse(r.output);
}

}  // namespace

TEST_CASE("numeric options take the units the files take") {
  // 500 g is 0.5 kg and 126 mm is 0.126 m: the torques must be the SI numbers' torques.
  const json si = dynamics_json("--payload 0.5 --payload-com 0.126,0,0");
  const json with_units = dynamics_json("--payload \"500 g\" --payload-com \"126 mm,0,0\"");
  REQUIRE(si["tau"].size() == 4);
  for (std::size_t j = 0; j < 4; ++j)
    CHECK(with_units["tau"][j].get<double>() == doctest::Approx(si["tau"][j].get<double>()));
  // A payload carried by a horizontal arm loads the shoulder.
  CHECK(si["tau"][1].get<double>() != doctest::Approx(dynamics_json("")["tau"][1].get<double>()));

  // 30 deg/s is π/6 rad/s, whether said with a unit or as a plain number under --deg.
  const json rate = dynamics_json("--qd \"30 deg/s,0,0,0\"");
  CHECK(rate["qd"][0].get<double>() == doctest::Approx(armcap::kPi / 6).epsilon(1e-15));
  CHECK(dynamics_json("--qd 30,0,0,0")["qd"][0].get<double>() ==
        doctest::Approx(armcap::kPi / 6).epsilon(1e-15));

  // A unit of the wrong dimension is refused with the dimension's name and the option.
  const auto wrong = run_cli("dynamics " + kS5 + " --q 0,0,1,0 --payload \"5 s\"");
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.output.find("--payload") != std::string::npos);
  CHECK(wrong.output.find("expected a mass") != std::string::npos);
  CHECK(run_cli("dynamics " + kS5 + " --q 0,0,1,0 --payload-com \"1 kg,0,0\"").exit_code == 2);
  CHECK(run_cli("dynamics " + kS5 + " --q 0,0,1,0 --payload-com 0,0").exit_code == 2);

  // The same point in centimetres with units, or as plain numbers with --units cm.
  const auto plain = run_cli("ik --json " + kS5 + " --xyz 10,10,15 --units cm");
  const auto units = run_cli("ik --json " + kS5 + " --xyz \"10 cm,10 cm,15 cm\"");
  REQUIRE(plain.exit_code == 0);
  REQUIRE(units.exit_code == 0);
  CHECK(json::parse(units.output)["solutions"] == json::parse(plain.output)["solutions"]);

  // Seed 001 Example 2's torque per joint as "15 kgf*cm" is 1.471 N·m (ISO 80000-4 g).
  const auto sim = run_cli("simulate --json " + kS5 +
                           " --torque \"15 kgf*cm,0,0,0\" --duration \"20 ms\" --dt \"10 ms\"");
  REQUIRE_MESSAGE(sim.exit_code == 0, sim.output);
  CHECK(json::parse(sim.output)["t"].back().get<double>() == doctest::Approx(0.02));
}

TEST_CASE("joint values outside their limits are warned about, with --deg suggested") {
  // The S5's shoulder and elbow range over [0°, 180°]: 90 rad is far outside, 90° inside.
  const auto radians = run_cli("fk " + kS5 + " --q 0,90,90,0");
  CHECK(radians.exit_code == 0);
  CHECK(radians.output.find("warning: --q: joint 2 (shoulder)") != std::string::npos);
  CHECK(radians.output.find("add --deg") != std::string::npos);
  CHECK(run_cli("fk " + kS5 + " --deg --q 0,90,90,0").output.find("warning") == std::string::npos);
  CHECK(run_cli("jacobian " + kS5 + " --q 0,90,90,0").output.find("warning: --q") !=
        std::string::npos);
  CHECK(run_cli("dynamics " + kS5 + " --q 0,90,90,0").output.find("warning: --q") !=
        std::string::npos);
  // -1 rad is outside [0°, 180°] but -1° is too: no --deg suggestion for it.
  const auto negative = run_cli("fk " + kS5 + " --q 0,-1,1,0");
  CHECK(negative.output.find("warning: --q: joint 2") != std::string::npos);
  CHECK(negative.output.find("add --deg") == std::string::npos);
}

TEST_CASE("task waypoints outside the robot's limits: refused, or allowed and warned about") {
  ScratchDir dir;
  json task = json::parse(std::ifstream(source_path("robots/tasks/cardoso_table8_link2.json")));
  task["robot"] = kS5;
  task["trajectory"]["waypoints"] = {{0, 0, 90, 0}, {0, 90, 90, 0}};  // degrees meant, unitless
  const std::string refused = dir.write_json("refused.json", task);
  // Every analysis refuses the motion (exit 2), naming the first value and the likely slip.
  for (const std::string& command : {std::string("validate"), "payload " + kS5, "timing " + kS5}) {
    const auto r = run_cli(command + " " + refused);
    CAPTURE(r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("refused.json: /trajectory/waypoints/0/2: joint 3 (elbow) at 90 rad") !=
          std::string::npos);
    CHECK(r.output.find("were degrees meant (\"90 deg\")?; and 2 more") != std::string::npos);
  }
  task["allow_outside_limits"] = true;
  const std::string file = dir.write_json("task.json", task);
  const auto r = run_cli("validate --json " + file);
  REQUIRE(r.exit_code == 0);
  // stdout's JSON object, then stderr's warning lines
  const json warnings =
      json::parse(r.output.substr(0, r.output.rfind("\n}") + 2))["files"][0]["warnings"];
  CHECK(r.output.find("warning: ") != std::string::npos);
  REQUIRE(warnings.size() == 3);  // the elbow twice, the shoulder once
  CHECK(warnings[0].get<std::string>().find("/trajectory/waypoints/0/2") != std::string::npos);
  CHECK(warnings[0].get<std::string>().find("\"90 deg\"") != std::string::npos);

  task["trajectory"]["waypoints"] = {{0, 0, "90 deg", 0}, {0, "90 deg", "90 deg", 0}};
  const auto fixed = run_cli("validate --json " + dir.write_json("fixed.json", task));
  CHECK(json::parse(fixed.output)["files"][0]["warnings"].empty());
}

TEST_CASE("library argument errors name the parameter; the program names its option") {
  const armcap::Robot robot = armcap::load_robot(kS5);
  const armcap::Task task =
      armcap::load_task(source_path("robots/tasks/cardoso_table8_link2.json"), &robot);
  try {
    armcap::sample_trajectory(task.trajectory, &robot, 0.0);
    FAIL("a zero time scale was accepted");
  } catch (const armcap::ArgumentError& e) {
    CHECK(e.argument() == "time_scale");
    CHECK(e.file().empty());
  }
  const auto r = run_cli("simulate " + kS5 + " --torque 0,0,0,0 --duration \"0 s\"");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("error: --duration: must be a positive time") != std::string::npos);
}
