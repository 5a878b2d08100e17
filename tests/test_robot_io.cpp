// Loaders: one test per validation rule, each with the exact JSON Pointer in the message.

#include <doctest/doctest.h>

#include <cmath>

#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/sizing/power.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::check_input_error;
using armcap::test::ScratchDir;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A small, valid two-joint arm; each test breaks one thing in it.
json base_robot() {
  return json::parse(R"({
    "schema": "armcap.robot/1",
    "name": "two-link test arm",
    "joints": [
      {"name": "shoulder", "dh": {"a": "10 cm", "alpha": "0 deg", "d": 0},
       "limits": {"position": ["-90 deg", "90 deg"], "velocity": "5 rad/s"},
       "link": {"mass": "0.1 kg", "com": ["-5 cm", 0, 0], "inertia": [1e-5, 2e-5, 2e-5]},
       "actuator": "MG996R"},
      {"name": "elbow", "dh": {"a": "10 cm", "alpha": "0 deg", "d": 0},
       "link": {"mass": "0.1 kg", "com": ["-5 cm", 0, 0],
                "inertia": {"xx": 1e-5, "yy": 2e-5, "zz": 2e-5}}}
    ]
  })");
}

json base_task() {
  return json::parse(R"({
    "schema": "armcap.task/1",
    "name": "lift",
    "trajectory": {"waypoints": [["0 deg", "0 deg"], ["90 deg", "0 deg"]], "durations": ["2 s"]},
    "torque_limits": ["11 kgf*cm", "11 kgf*cm"]
  })");
}

const ActuatorCatalog& bundled_catalog() {
  static const ActuatorCatalog catalog = load_catalog(test::source_path("robots/actuators.json"));
  return catalog;
}

// Writes `doc` and checks loading it as a robot fails at `path` with `text`.
void check_robot_error(const json& doc, const std::string& path, const std::string& text) {
  ScratchDir dir;
  const std::string file = dir.write_json("robot.json", doc);
  check_input_error([&] { load_robot(file, &bundled_catalog()); }, path, text);
}

void check_task_error(const json& doc, const std::string& path, const std::string& text) {
  ScratchDir dir;
  const Robot robot = [&] {
    const std::string file = dir.write_json("robot.json", base_robot());
    return load_robot(file, &bundled_catalog());
  }();
  const std::string file = dir.write_json("task.json", doc);
  check_input_error([&] { load_task(file, &robot); }, path, text);
}

}  // namespace

TEST_CASE("the base test robot and task load") {
  ScratchDir dir;
  const Robot robot = load_robot(dir.write_json("r.json", base_robot()), &bundled_catalog());
  CHECK(robot.dof() == 2);
  CHECK(robot.joint(0).dh.a == doctest::Approx(0.10));
  CHECK(robot.joint(0).limits.upper == doctest::Approx(kPi / 2));
  CHECK(robot.joint(1).limits.upper == doctest::Approx(kPi));  // revolute default ±180°
  const Task task = load_task(dir.write_json("t.json", base_task()), &robot);
  CHECK(task.trajectory.waypoints.size() == 2);
  CHECK(task.torque_limits[0] == doctest::Approx(11 * 9.80665 / 100));
  CHECK(task.trajectory.samples_per_segment == 100);
}

TEST_CASE("rule: not JSON, or truncated") {
  ScratchDir dir;
  check_input_error(
      [&] { load_robot(dir.write("a.json", "{\"schema\": \"armcap.robot/1\",\n \"name\": ")); }, "",
      "not valid JSON");
  check_input_error([&] { load_robot(dir.write("b.json", "robot: yes")); }, "", "line 1");
  check_input_error([&] { load_robot(dir.path("missing.json")); }, "", "cannot open file");
  check_input_error(
      [&] { load_robot(dir.write("c.json", "{\"schema\": \"armcap.robot/1\", \"x\": 1e400}")); },
      "", "not valid JSON");
}

TEST_CASE("rule: unknown schema tag") {
  json doc = base_robot();
  doc["schema"] = "armcap.robot/2";
  check_robot_error(doc, "/schema", "unknown schema \"armcap.robot/2\"");
  doc.erase("schema");
  check_robot_error(doc, "/schema", "missing required field");
}

TEST_CASE("rule: missing required field") {
  json doc = base_robot();
  doc["joints"][0]["dh"].erase("alpha");
  check_robot_error(doc, "/joints/0/dh/alpha", "missing required field \"alpha\"");
  json no_mass = base_robot();
  no_mass["joints"][1]["link"].erase("mass");
  check_robot_error(no_mass, "/joints/1/link/mass", "missing required field");
}

TEST_CASE("rule: unknown field, with did-you-mean") {
  json doc = base_robot();
  doc["joints"][1]["link"]["mas"] = 1;
  check_robot_error(doc, "/joints/1/link/mas", "unknown field \"mas\" (did you mean \"mass\"?)");
  json top = base_robot();
  top["gravty"] = json::array({0, 0, -9.81});
  check_robot_error(top, "/gravty", "did you mean \"gravity\"");
  json far = base_robot();
  far["color"] = "red";
  check_robot_error(far, "/color", "unknown field \"color\"");
}

TEST_CASE("rule: wrong type") {
  json doc = base_robot();
  doc["joints"][0]["name"] = 5;
  check_robot_error(doc, "/joints/0/name", "must be a string, got a number");
  json joints = base_robot();
  joints["joints"] = json::object();
  check_robot_error(joints, "/joints", "must be an array, got an object");
  json mass = base_robot();
  mass["joints"][0]["link"]["mass"] = json::array({1});
  check_robot_error(mass, "/joints/0/link/mass", "must be a mass");
}

TEST_CASE("rule: unknown or wrong-dimension unit") {
  json doc = base_robot();
  doc["joints"][0]["link"]["mass"] = "1 kilo";
  check_robot_error(doc, "/joints/0/link/mass", "unknown unit \"kilo\"");
  doc["joints"][0]["link"]["mass"] = "1 N*m";
  check_robot_error(doc, "/joints/0/link/mass", "is a torque, expected a mass");
  json angle = base_robot();
  angle["joints"][0]["dh"]["alpha"] = "10 cm";
  check_robot_error(angle, "/joints/0/dh/alpha", "is a length, expected an angle");
}

TEST_CASE("rule: NaN, infinity and out-of-range numbers") {
  json doc = base_robot();
  doc["joints"][0]["link"]["mass"] = "nan kg";
  check_robot_error(doc, "/joints/0/link/mass", "not a finite number");
  json inf = base_robot();
  inf["joints"][0]["dh"]["a"] = "inf m";
  check_robot_error(inf, "/joints/0/dh/a", "not a finite number");
  json far = base_robot();
  far["joints"][0]["dh"]["a"] = "500 m";
  check_robot_error(far, "/joints/0/dh/a",
                    "500 m is outside the accepted range of a length: up to 100 m");
  json heavy = base_robot();
  heavy["joints"][0]["link"]["mass"] = "20000 kg";
  check_robot_error(heavy, "/joints/0/link/mass",
                    "20000 kg is outside the accepted range of a mass: up to 10000 kg");
  json speed = base_robot();
  speed["joints"][0]["limits"]["velocity"] = "-5 rad/s";
  check_robot_error(speed, "/joints/0/limits/velocity",
                    "must be positive: an angular velocity above zero");
}

TEST_CASE("rule: negative mass") {
  json doc = base_robot();
  doc["joints"][1]["link"]["mass"] = "-1 kg";
  check_robot_error(doc, "/joints/1/link/mass", "must be a non-negative mass, got \"-1 kg\"");
}

TEST_CASE("rule: inertia tensor symmetric positive semi-definite; triangle inequality warns") {
  json doc = base_robot();
  doc["joints"][0]["link"]["inertia"] = json::array({1e-5, 1e-5, -1e-5});
  check_robot_error(doc, "/joints/0/link/inertia", "positive semi-definite");
  json products = base_robot();
  products["joints"][1]["link"]["inertia"] = {
      {"xx", 1e-5}, {"yy", 1e-5}, {"zz", 1e-5}, {"xy", 2e-5}};
  check_robot_error(products, "/joints/1/link/inertia", "positive semi-definite");
  json asym = base_robot();
  asym["joints"][0]["link"]["inertia"] =
      json::parse("[[1e-5, 1e-6, 0], [0, 1e-5, 0], [0, 0, 1e-5]]");
  check_robot_error(asym, "/joints/0/link/inertia", "must be symmetric");

  json puma_like = base_robot();  // principal moments 1, 1, 3: not a real body, but accepted
  puma_like["joints"][0]["link"]["inertia"] = json::array({1e-5, 1e-5, 3e-5});
  ScratchDir dir;
  Warnings warnings;
  const Robot robot =
      load_robot(dir.write_json("r.json", puma_like), &bundled_catalog(), &warnings);
  CHECK(robot.joint(0).link.inertia(2, 2) == doctest::Approx(3e-5));
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("/joints/0/link/inertia") != std::string::npos);
  CHECK(warnings[0].find("triangle inequality") != std::string::npos);
}

TEST_CASE("rule: position limits out of order") {
  json doc = base_robot();
  doc["joints"][0]["limits"]["position"] = json::array({"90 deg", "-90 deg"});
  check_robot_error(doc, "/joints/0/limits/position", "limits out of order");
  doc["joints"][0]["limits"]["position"] = json::array({"10 deg", "10 deg"});
  check_robot_error(doc, "/joints/0/limits/position", "limits out of order");
}

TEST_CASE("rule: task joint count differs from the robot's") {
  json doc = base_task();
  doc["trajectory"]["waypoints"][0] = json::array({"0 deg", "0 deg", "0 deg"});
  check_task_error(doc, "/trajectory/waypoints/0",
                   "has 3 values, but robot \"two-link test arm\" has 2 joints");
  json limits = base_task();
  limits["torque_limits"] = json::array({"1 N*m"});
  check_task_error(limits, "/torque_limits", "has 1 values, but robot");
  json check = base_task();
  check["check_joints"] = json::array({3});
  check_task_error(check, "/check_joints/0", "between 1 and 2");
}

TEST_CASE("rule: actuator name not in the catalog") {
  json doc = base_robot();
  doc["joints"][0]["actuator"] = "MG996";
  check_robot_error(doc, "/joints/0/actuator", "actuator \"MG996\" is not in the catalog");
  check_robot_error(doc, "/joints/0/actuator", "did you mean \"MG996R\"");
  ScratchDir dir;  // no catalog given and none beside the robot
  const std::string file = dir.write_json("robot.json", base_robot());
  check_input_error([&] { load_robot(file); }, "/joints/0/actuator", "there is no");
}

TEST_CASE("rule: absurd sizes") {
  json doc = base_robot();
  for (int i = 0; i < 63; ++i) {
    json j = doc["joints"][1];
    j["name"] = "j" + std::to_string(i);
    doc["joints"].push_back(j);
  }
  check_robot_error(doc, "/joints", "must have 1 to 64 elements, got 65");
  json task = base_task();
  task["trajectory"]["samples_per_segment"] = 20000000;
  check_task_error(task, "/trajectory/samples_per_segment", "between 2 and 600000");
  // 600,000 joint samples: 300,000 samples for the task's 2 joints.
  json many = base_task();
  many["trajectory"]["dt"] = "1e-6 s";
  check_task_error(many, "/trajectory/dt",
                   "give 2000002 samples over 2.000 s, more than the limit of 300000 for 2 joints");
  json fine = base_task();
  fine["trajectory"]["dt"] = "1e-9 s";
  check_task_error(fine, "/trajectory/dt", "outside the accepted range of a time");
  // 90° at 1e-9 rad/s takes 1.57·10⁹ s, beyond the longest motion of 10⁶ s.
  json slow = base_task();
  slow["trajectory"].erase("durations");
  slow["trajectory"]["profile"] = "trapezoidal";
  slow["trajectory"]["max_velocity"] = "1e-9 rad/s";
  slow["trajectory"]["max_acceleration"] = "1 rad/s^2";
  check_task_error(slow, "/trajectory/max_velocity", "longer than the limit of 1000000 s");
}

TEST_CASE("further task rules") {
  json durations = base_task();
  durations["trajectory"]["durations"] = json::array({"-2 s"});
  check_task_error(durations, "/trajectory/durations/0", "must be positive: a time above zero");
  json count = base_task();
  count["trajectory"]["durations"] = json::array({"1 s", "1 s"});
  check_task_error(count, "/trajectory/durations", "must have 1 elements, got 2");
  json profile = base_task();
  profile["trajectory"]["profile"] = "quintik";
  check_task_error(profile, "/trajectory/profile", "did you mean \"quintic\"");
  json factor = base_task();
  factor["safety_factor"] = 0.5;
  check_task_error(factor, "/safety_factor", "between 1 and 100");
  json unit = base_task();
  unit["torque_limits"][1] = "11 kg";
  check_task_error(unit, "/torque_limits/1", "is a mass, expected a torque");
  json payload = base_task();
  payload["payload"] = {{"mass", "-0.5 kg"}};
  check_task_error(payload, "/payload/mass", "non-negative mass");
  json search = base_task();
  search["search"] = {{"increment", "0 kg"}};
  check_task_error(search, "/search/increment", "must be positive: a mass above zero");
}

TEST_CASE("Cartesian task rules") {
  json line = base_task();
  line["trajectory"] = {{"space", "cartesian"},
                        {"waypoints", {{"10 cm", 0, "5 cm"}, {"12 cm", 0, "5 cm"}}},
                        {"durations", {"1 s"}}};
  json spline = line;
  spline["trajectory"]["profile"] = "spline";
  check_task_error(spline, "/trajectory/profile", "a Cartesian path takes");
  json limits = line;
  limits["trajectory"]["profile"] = "trapezoidal";
  limits["trajectory"]["max_velocity"] = "0.1 m/s";
  check_task_error(limits, "/trajectory/max_velocity", "timed by \"durations\"");
  json initial = line;
  initial["trajectory"]["initial_joints"] = {"0 deg"};
  check_task_error(initial, "/trajectory/initial_joints", "has 1 values, but robot");
  json joint_space = base_task();
  joint_space["trajectory"]["wrist_pitch"] = "10 deg";
  check_task_error(joint_space, "/trajectory/wrist_pitch", "cartesian\" only");
  json pitch = line;
  pitch["trajectory"]["wrist_pitch"] = "2 kg";
  check_task_error(pitch, "/trajectory/wrist_pitch", "expected an angle");
  json blend = base_task();
  blend["trajectory"]["profile"] = "mstraj";
  blend["trajectory"]["blend_time"] = "3 s";
  check_task_error(blend, "/trajectory/blend_time", "must not exceed the shortest segment");
  blend["trajectory"].erase("blend_time");
  check_task_error(blend, "/trajectory/blend_time", "");
  json stray = base_task();
  stray["trajectory"]["blend_time"] = "0.1 s";
  check_task_error(stray, "/trajectory/blend_time", "\"mstraj\" profile only");
  json rates = base_task();
  rates["trajectory"]["velocities"] =
      json::array({json::array({"0 deg/s", "0 deg/s"}), json::array({"10 deg/s"})});
  check_task_error(rates, "/trajectory/velocities/1", "");
  rates["trajectory"]["velocities"] =
      json::array({json::array({"0 deg/s", "0 deg/s"}), json::array({"10 deg/s", "2 kg"})});
  check_task_error(rates, "/trajectory/velocities/1/1", "");
  json trapezoid_rates = base_task();
  trapezoid_rates["trajectory"]["profile"] = "trapezoidal";
  trapezoid_rates["trajectory"]["accelerations"] =
      json::array({json::array({0, 0}), json::array({0, 0})});
  check_task_error(trapezoid_rates, "/trajectory/accelerations", "\"quintic\" profiles only");
  json factor = base_task();
  factor["peak_factor"] = 0.9;
  check_task_error(factor, "/peak_factor", "between 1 and 100");
}

TEST_CASE("further robot rules") {
  json twice = base_robot();
  twice["joints"][1]["name"] = "shoulder";
  check_robot_error(twice, "/joints/1/name", "used twice");
  json prismatic = base_robot();
  prismatic["joints"][1]["type"] = "prismatic";
  prismatic["joints"][1]["limits"] = {{"velocity", "0.1 m/s"}};
  check_robot_error(prismatic, "/joints/1/limits/position", "missing required field");
  json type = base_robot();
  type["joints"][1]["type"] = "revolut";
  check_robot_error(type, "/joints/1/type", "did you mean \"revolute\"");
  json theta = base_robot();
  theta["joints"][0]["dh"]["theta"] = "10 deg";
  check_robot_error(theta, "/joints/0/dh/theta", "use \"offset\"");
}

TEST_CASE("the bundled files load with the papers' figures") {
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  REQUIRE(s5.dof() == 4);
  // Seed 001, Table 1 and Table 7.
  CHECK(s5.joint(1).dh.a == doctest::Approx(0.105));
  CHECK(s5.joint(3).dh.d == doctest::Approx(0.17));
  CHECK(s5.joint(0).dh.alpha == doctest::Approx(kPi / 2));
  CHECK(s5.joint(2).dh.alpha == doctest::Approx(kPi / 2));
  const double masses[] = {0.08266, 0.0533, 0.15858, 0.1298};
  for (int i = 0; i < 4; ++i) CHECK(s5.joint(i).link.mass == doctest::Approx(masses[i]));
  CHECK(s5.joint(3).link.inertia(1, 1) == doctest::Approx(18e-5));
  // Centers of mass at Table 7's distances l from each joint.
  CHECK(s5.joint(1).link.com.x() + s5.joint(1).dh.a == doctest::Approx(0.0515));
  CHECK(s5.joint(3).link.com.z() + s5.joint(3).dh.d == doctest::Approx(0.0956));
  // Section 3.5: DS3218 on the shoulder, 18 kgf*cm at 5 V (DSSERVO datasheet).
  REQUIRE(s5.joint(1).actuator);
  CHECK(s5.joint(1).actuator->name == "DS3218@5V");
  CHECK(s5.joint(1).actuator->stall_torque == doctest::Approx(18 * 9.80665 / 100));
  CHECK(s5.joint(0).actuator->name == "MG996R@4.8V");

  const Robot ipn = load_robot(test::source_path("robots/ipn_anthropomorphic_4dof.json"));
  REQUIRE(ipn.dof() == 4);
  // Seed 000, Appendix B, Table B.2.
  CHECK(ipn.joint(0).dh.d == doctest::Approx(0.030));
  CHECK(ipn.joint(3).dh.a == doctest::Approx(0.160));
  CHECK(ipn.joint(3).link.mass == doctest::Approx(0.203));
  CHECK(ipn.joint(3).link.inertia(1, 1) == doctest::Approx(257728e-10));
  for (int i = 0; i < 4; ++i) CHECK(ipn.joint(i).friction.viscous == doctest::Approx(0.1668));

  const Task row1 = load_task(test::source_path("robots/tasks/cardoso_table8_link2.json"));
  CHECK(row1.torque_limits[1] == doctest::Approx(1.4709975));  // 15 kgf*cm
  CHECK(row1.check_joints == std::vector<int>{2});
  CHECK(row1.search.increment == doctest::Approx(0.05));
}

TEST_CASE("the catalog holds the datasheet figures") {
  const ActuatorCatalog& c = bundled_catalog();
  for (const char* name : {"MG996R", "DS3218", "SG90", "AX-12A", "XL430-W250", "XM430-W350"}) {
    CAPTURE(name);
    CHECK(c.find(name) != nullptr);
  }
  CHECK(c.find("MG996R")->stall_torque == doctest::Approx(1.0787).epsilon(1e-4));  // 11 kgf*cm
  CHECK(c.find("AX-12A")->stall_torque == doctest::Approx(1.5));
  CHECK(c.find("AX-12A")->no_load_speed == doctest::Approx(59 * 2 * kPi / 60));
  const Actuator* sg90 = c.find("SG90");
  CHECK(sg90->peak_torque_at(0) == doctest::Approx(sg90->stall_torque));
  CHECK(sg90->peak_torque_at(sg90->no_load_speed / 2) == doctest::Approx(sg90->stall_torque / 2));
  CHECK(sg90->peak_torque_at(2 * sg90->no_load_speed) == 0.0);
}

TEST_CASE("catalog rules") {
  ScratchDir dir;
  json doc = {{"schema", "armcap.catalog/1"},
              {"actuators", json::array({{{"name", "A"},
                                          {"vendor", "V"},
                                          {"voltage", "6 V"},
                                          {"stall_torque", "10 kgf*cm"},
                                          {"no_load_speed", "0.2 s/60deg"}}})}};
  CHECK(load_catalog(dir.write_json("ok.json", doc)).actuators.size() == 1);
  CHECK(load_catalog(dir.write_json("bare.json", doc["actuators"])).actuators.size() == 1);
  json twice = doc;
  twice["actuators"].push_back(doc["actuators"][0]);
  check_input_error([&] { load_catalog(dir.write_json("twice.json", twice)); }, "/actuators/1/name",
                    "appears twice");
  json rated = doc;
  rated["actuators"][0]["rated_torque"] = "20 kgf*cm";
  check_input_error([&] { load_catalog(dir.write_json("rated.json", rated)); },
                    "/actuators/0/rated_torque", "above the stall torque");
  json speed = doc;
  speed["actuators"][0]["no_load_speed"] = "0.2 s";
  check_input_error([&] { load_catalog(dir.write_json("speed.json", speed)); },
                    "/actuators/0/no_load_speed", "is a time, expected an angular velocity");
}

TEST_CASE("round trip: load, serialize, load gives the same robot") {
  for (const char* file : {"robots/sainsmart_s5.json", "robots/ipn_anthropomorphic_4dof.json"}) {
    CAPTURE(file);
    const Robot first = load_robot(test::source_path(file), &bundled_catalog());
    ScratchDir dir;
    const json written = robot_to_json(first);
    const Robot second = load_robot(dir.write_json("again.json", written), &bundled_catalog());
    CHECK(robot_to_json(second) == written);
    REQUIRE(second.dof() == first.dof());
    for (int i = 0; i < first.dof(); ++i) {
      CHECK(second.joint(i).link.mass == first.joint(i).link.mass);
      CHECK(second.joint(i).link.com == first.joint(i).link.com);
      CHECK(second.joint(i).link.inertia == first.joint(i).link.inertia);
      CHECK(second.joint(i).dh.alpha == first.joint(i).dh.alpha);
      CHECK(second.joint(i).limits.lower == first.joint(i).limits.lower);
      CHECK(second.placement(i).after.matrix() == first.placement(i).after.matrix());
    }
  }
}

TEST_CASE("rule: a supply has a voltage, a current limit in A and a capacity in mAh or C") {
  json doc = base_robot();
  doc["supply"] =
      json::parse(R"({"voltage": "6 V", "current_limit": "5 A", "capacity": "2200 mAh"})");
  ScratchDir dir;
  const Robot robot = load_robot(dir.write_json("r.json", doc), &bundled_catalog());
  REQUIRE(robot.description().supply);
  CHECK(robot.description().supply->voltage == 6.0);
  CHECK(*robot.description().supply->current_limit == 5.0);
  CHECK(*robot.description().supply->capacity == doctest::Approx(2.2 * 3600.0));  // 2.2 Ah in C
  CHECK(!robot.description().supply->regeneration);
  doc["supply"]["current_limit"] = "5 V";
  check_robot_error(doc, "/supply/current_limit", "expected a current");
  doc["supply"] = json::parse(R"({"current_limit": "5 A"})");
  check_robot_error(doc, "/supply/voltage", "");
  // A voltage its MG996R servos are not described at (4.8 V and 6 V in the catalog): refused
  // when the robot is read, not by the first command that runs it.
  doc["supply"] = json::parse(R"({"voltage": "12 V"})");
  check_robot_error(doc, "/supply/voltage", "a 12.00 V supply is outside the voltages \"MG996R\"");
}

TEST_CASE("a hold in a trapezoid timed by its limits lasts the hold_time it states") {
  ScratchDir dir;
  const Robot robot = load_robot(dir.write_json("r.json", base_robot()), &bundled_catalog());
  // 90° out, held, 90° back, held again, at 1 rad/s and 2 rad/s²: each move π/2 rad takes
  // d/v + v/a = 1.5708 + 0.5 s (π/2 > v²/a = 0.5 rad, so the trapezoid reaches its speed).
  json task = base_task();
  task["trajectory"] = json::parse(R"({
    "profile": "trapezoidal", "max_velocity": "1 rad/s", "max_acceleration": "2 rad/s^2",
    "waypoints": [["0 deg", "0 deg"], ["90 deg", "0 deg"], ["90 deg", "0 deg"],
                  ["0 deg", "0 deg"], ["0 deg", "0 deg"]]})");
  const double move = kPi / 2 / 1.0 + 1.0 / 2.0;
  task["trajectory"]["hold_time"] = "1 s";
  CHECK(sample_trajectory(load_task(dir.write_json("t1.json", task), &robot).trajectory, &robot)
            .duration == doctest::Approx(2 * move + 2.0).epsilon(1e-12));
  task["trajectory"]["hold_time"] = json::array({"1 s", "250 ms"});
  CHECK(sample_trajectory(load_task(dir.write_json("t2.json", task), &robot).trajectory, &robot)
            .duration == doctest::Approx(2 * move + 1.25).epsilon(1e-12));
  // Without it a hold is a moment (kUnstatedHold), so the motion is the two moves.
  task["trajectory"].erase("hold_time");
  CHECK(sample_trajectory(load_task(dir.write_json("t3.json", task), &robot).trajectory, &robot)
            .duration == doctest::Approx(2 * move + 2 * kUnstatedHold).epsilon(1e-12));
  // One length a hold, or one for all; only where the limits time the motion.
  task["trajectory"]["hold_time"] = json::array({"1 s"});
  check_task_error(task, "/trajectory/hold_time", "must have 2 elements, got 1");
  json timed = base_task();
  timed["trajectory"]["hold_time"] = "1 s";
  check_task_error(timed, "/trajectory/hold_time", "with \"durations\" a hold lasts its own");
  json none = base_task();
  none["trajectory"] = task["trajectory"];
  none["trajectory"]["waypoints"] = json::parse(R"([["0 deg", "0 deg"], ["90 deg", "0 deg"]])");
  none["trajectory"]["hold_time"] = "1 s";
  check_task_error(none, "/trajectory/hold_time", "has no hold to time");
}

TEST_CASE("an inline servo's missing figure is reported against the robot file that defines it") {
  // The entry is the robot file's, not the catalog's: the message names that file and the
  // entry's JSON Pointer.
  ScratchDir dir;
  json doc = base_robot();
  doc["joints"][1]["actuator"] = json::parse(
      R"({"name": "MyServo", "vendor": "me", "voltage": "6 V", "stall_torque": "1 N*m",
          "no_load_speed": "6 rad/s"})");
  const std::string file = dir.write_json("robot.json", doc);
  const ActuatorCatalog& catalog = bundled_catalog();
  const Robot robot = load_robot(file, &catalog);
  const Task task = load_task(dir.write_json("task.json", base_task()), &robot);
  check_input_error(
      [&] { power_analysis(robot, task, sample_trajectory(task.trajectory, &robot), catalog); },
      "/joints/1/actuator", "joint 2 (elbow): actuator \"MyServo\" has no stall_current");
  try {
    power_analysis(robot, task, sample_trajectory(task.trajectory, &robot), catalog);
  } catch (const InputError& e) {
    CHECK(e.file() == file);
  }
}
