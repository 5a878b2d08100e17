// The armcap program: exit codes, messages with file and JSON Pointer, never a signal.

#include <doctest/doctest.h>

#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "armcap/core/units.hpp"
#include "support.hpp"

using armcap::test::read_file;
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

TEST_CASE("what a new user trips on: typos, a task where the robot goes, --json on failure") {
  const std::string s5 = kRobots + "/sainsmart_s5.json";
  const std::string task = kRobots + "/tasks/sainsmart_pick_place.json";
  const auto typo = run_cli("payloud " + s5 + " " + task);
  CHECK(typo.exit_code == 2);
  CHECK(typo.output.find("error: unknown command \"payloud\" (did you mean \"payload\"?)") !=
        std::string::npos);
  const auto option = run_cli("payload " + s5 + " " + task + " --methd exact");
  CHECK(option.exit_code == 2);
  CHECK(
      option.output.find("\"--methd\" is not an option of payload (did you mean \"--method\"?)") !=
      std::string::npos);
  const auto swapped = run_cli("payload " + task + " " + s5);
  CHECK(swapped.exit_code == 2);
  CHECK(swapped.output.find("/schema: this is a task file (\"armcap.task/1\"), where a robot "
                            "file (\"armcap.robot/1\") was expected") != std::string::npos);
  // Every --json command prints one JSON object on stdout whatever its exit code.
  for (const auto& [args, code] :
       std::vector<std::pair<std::string, int>>{{"ik " + s5 + " --xyz 40,0,0 --units cm", 3},
                                                {"fk " + s5 + " --q 0,0", 2},
                                                {"fk " + s5 + " --qq 0", 2}}) {
    CAPTURE(args);
    CHECK(run_cli("--json " + args).exit_code == code);
    const auto stdout_only = run_cli("--json " + args + " 2>/dev/null | cat");
    const json j = json::parse(stdout_only.output);
    CHECK(j["exit_code"] == code);
    CHECK(j["error"].get<std::string>().find(code == 3 ? "no answer: " : "error: ") == 0);
  }
}

TEST_CASE("power warns of a stall beyond the supply, and of a no-load current taken as 0 A") {
  ScratchDir dir;
  json task = json::parse(read_file(kRobots + "/tasks/open_manipulator_x_battery.json"));
  task["robot"] = kRobots + "/open_manipulator_x.json";
  task["supply"]["current_limit"] = "5 A";  // four XM430-W350 at 11.1 V, 2.1 A each at stall
  const auto r = run_cli("--json power " + kRobots + "/open_manipulator_x.json " +
                         dir.write_json("t.json", task));
  REQUIRE(r.exit_code == 0);
  const json w = json::parse(r.output)["warnings"];
  REQUIRE(w.size() == 2);
  CHECK(w[0].get<std::string>().find("XM430-W350@11.1V (joints 1, 2, 3, 4) gives no no-load "
                                     "current; taken as 0 A") == 0);
  CHECK(w[1].get<std::string>().find("every servo stalled at once draws 8.400 A, beyond the "
                                     "supply's limit of 5.000 A") == 0);
}

TEST_CASE("payload's peak |τ| is the peak torque, as size finds it, beside |τ| where it limits") {
  // The SO-101's shoulder lift at its payload limit: its peak torque (1.4439 N·m at 0.4523 s)
  // is not where the speed-derated envelope binds (1.3737 N·m at 0.3528 s). The STS3215-C001
  // judged over the cycle by its rated torque, not the heat network the catalog estimates.
  const std::string robot = kRobots + "/so101.json";
  ScratchDir dir;
  const std::string catalog = armcap::test::catalog_without_c001_heat(dir);
  const auto r = run_cli("--json payload " + robot + " " + kRobots +
                         "/tasks/so101_pick_place.json --catalog " + catalog);
  REQUIRE(r.exit_code == 0);
  const json p = json::parse(r.output);
  // size at that payload: the requirements' peak torque, an independent pass over the motion.
  json task = json::parse(read_file(kRobots + "/tasks/so101_pick_place.json"));
  task["robot"] = robot;
  task["payload"]["mass"] = p["payload_kg"];
  const auto s = run_cli("--json size " + robot + " " + dir.write_json("t.json", task) +
                         " --catalog " + catalog);
  REQUIRE(s.exit_code == 0);
  const json z = json::parse(s.output);
  for (std::size_t j = 0; j < 5; ++j) {
    CAPTURE(j);
    CHECK(p["joints"][j]["peak_torque_Nm"].get<double>() ==
          doctest::Approx(z["joints"][j]["peak_torque_Nm"].get<double>()).epsilon(1e-9));
    CHECK(p["joints"][j]["torque_at_peak_utilization_Nm"].get<double>() <=
          p["joints"][j]["peak_torque_Nm"].get<double>());
    // The RMS over the cycle beside the peak, against the STS3215's rated 5 kgf·cm (Feetech):
    // the same RMS as size's pass.
    CHECK(p["joints"][j]["rms_torque_Nm"].get<double>() ==
          doctest::Approx(z["joints"][j]["rms_torque_Nm"].get<double>()).epsilon(1e-9));
    CHECK(p["joints"][j]["rms_utilization"].get<double>() ==
          doctest::Approx(p["joints"][j]["rms_torque_Nm"].get<double>() / (5 * 0.0980665))
              .epsilon(1e-12));
  }
  CHECK(p["joints"][1]["torque_at_peak_utilization_Nm"].get<double>() <
        p["joints"][1]["peak_torque_Nm"].get<double>() - 0.05);
}

TEST_CASE("a servo over its continuous rating is marked in every table, whatever the task checks") {
  // The SO-101's own servos on its pick and place with 200 g, what its maker says the 7.4 V arm
  // lifts, a task that checks peaks only: the shoulder and the still elbow run above their rated
  // 5 kgf·cm over the cycle; size showed their peak utilizations only. The STS3215-C001 judged
  // by that rating, not the heat network the catalog estimates.
  ScratchDir scratch;
  json task = json::parse(read_file(kRobots + "/tasks/so101_pick_place.json"));
  task["payload"]["mass"] = "200 g";
  const std::string args = kRobots + "/so101.json " +
                           scratch.write_json("so101_pick_place_200g.json", task) + " --catalog " +
                           armcap::test::catalog_without_c001_heat(scratch);
  const auto text = run_cli("size " + args);
  REQUIRE(text.exit_code == 0);
  const json z = json::parse(run_cli("--json size " + args).output);
  for (const std::size_t j : {1, 2}) {
    CAPTURE(j);
    const double rms = z["joints"][j]["rms_torque_Nm"].get<double>();
    CHECK(z["joints"][j]["given_rms_utilization"].get<double>() ==
          doctest::Approx(rms / (5 * 0.0980665)).epsilon(1e-12));
    CHECK(z["joints"][j]["given_rms_utilization"].get<double>() > 1.0);
    CHECK(z["joints"][j]["given_over_a_rating"].get<bool>());
  }
  const auto row = [](const std::string& text, const std::string& start) {
    const auto at = text.find("\n" + start);
    return at == std::string::npos ? std::string()
                                   : text.substr(at + 1, text.find('\n', at + 1) - at);
  };
  const std::string shoulder = row(text.output, "2 shoulder_lift");
  CHECK(shoulder.find("STS3215-C001 ") != std::string::npos);
  CHECK(shoulder.substr(shoulder.find("STS3215-C001 ")).find(" %* ! / 30.0 %") !=
        std::string::npos);
  const std::string elbow = row(text.output, "3 elbow_flex");
  CHECK(elbow.substr(elbow.find("STS3215-C001 ")).find(" %* ! / 0.0 %") != std::string::npos);
  CHECK(text.output.find("! above 100 %: beyond the servo's rating") != std::string::npos);
  // payload's table: the RMS at the payload found, marked where above the rating.
  const auto payload = run_cli("payload " + args);
  CHECK(payload.output.find("RMS / rating") != std::string::npos);
  CHECK(payload.output.find("% !") != std::string::npos);
  // The report: both utilizations of the chosen and the robot's own servos.
  ScratchDir dir;
  REQUIRE(run_cli("report " + args + " --out " + dir.path("r")).exit_code == 0);
  const std::string md = read_file(dir.path("r/report.md"));
  const std::string md_elbow =
      row(md.substr(md.find("## Requirements and actuators")), "| 3 elbow_flex");
  CHECK(md_elbow.find("% ! / 0.0 % |") != std::string::npos);
  const std::string md_shoulder =
      row(md.substr(md.find("## Requirements and actuators")), "| 2 shoulder_lift");
  CHECK(md_shoulder.find("% ! / 30.0 % |") != std::string::npos);
  CHECK(md.find("! above 100 %") != std::string::npos);
  // The report says the STS3215's armature counts (BAM's 0.02840 kg·m²).
  CHECK(md.find("armature (their rotor and gears as the joint sees them), counted in every "
                "torque: joint 1 0.0284 kg·m²") != std::string::npos);
  // The torque plot: the continuous rating's lines beside the RMS, the RMS on the torque's side,
  // the payload in the title; the operating points' continuous lines dotted, apart from the
  // dashed envelope of the robot's own servo.
  const std::string torques = read_file(dir.path("r/torques.svg"));
  CHECK(torques.find("SO-101 follower arm with 0.2000 kg") != std::string::npos);
  CHECK(torques.find(">continuous rating</text>") != std::string::npos);
  const std::string points = read_file(dir.path("r/operating_points.svg"));
  CHECK(points.find("stroke-dasharray=\"1.5,3\"") != std::string::npos);
  CHECK(points.find("stroke-dasharray=\"6,4\"") != std::string::npos);
}

TEST_CASE("the report's plots draw what its tables judge") {
  // The 12 V SO-101: size chooses other servos than its STS3215-C018s, each judged on its own
  // torques (its armature and friction), and every C018 is judged by its heat, not an RMS rating.
  ScratchDir dir;
  const std::string args = kRobots + "/so101_12v.json " + kRobots + "/tasks/so101_pick_place.json";
  REQUIRE(run_cli("report " + args + " --out " + dir.path("r")).exit_code == 0);
  const json size = json::parse(run_cli("--json size " + args).output);
  REQUIRE(size["joints"][0]["actuator"] != size["joints"][0]["given_actuator"]);
  const std::string points = read_file(dir.path("r/operating_points.svg"));
  CHECK(points.find(">given: operating points</text>") != std::string::npos);
  CHECK(points.find(">chosen: operating points</text>") != std::string::npos);
  const std::string torques = read_file(dir.path("r/torques.svg"));
  CHECK(torques.find(">±RMS over the cycle</text>") != std::string::npos);
  CHECK(torques.find(">continuous rating</text>") == std::string::npos);
}

TEST_CASE("size: when nothing fits one joint, every joint's requirement, then which one") {
  ScratchDir dir;
  json task = json::parse(read_file(kRobots + "/tasks/sainsmart_pick_place.json"));
  task["robot"] = kRobots + "/sainsmart_s5.json";
  task["payload"]["mass"] = "8 kg";  // 16 N·m at the shoulder: beyond every bundled servo
  const auto r =
      run_cli("size " + kRobots + "/sainsmart_s5.json " + dir.write_json("heavy.json", task));
  CHECK(r.exit_code == 3);
  const auto table = r.output.find("what the task asks of each joint:");
  REQUIRE(table != std::string::npos);
  for (const char* joint : {"1 waist", "2 shoulder", "3 elbow", "4 wrist"})
    CHECK(r.output.find(joint, table) != std::string::npos);
  const auto shoulder = r.output.find("2 shoulder", table);
  CHECK(r.output.find("NONE FITS", shoulder) < r.output.find("3 elbow", table));
  CHECK(r.output.find("no answer: joint 2 (shoulder): no actuator in") != std::string::npos);
}

TEST_CASE("optimize: an arm held to effort limits has no continuous rating, and says so") {
  const auto r =
      run_cli("payload " + kRobots + "/urdf/open_manipulator_x.urdf --tip end_effector_link " +
              kRobots + "/tasks/open_manipulator_x_pick_place.json --method optimize");
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("against the continuous ratings (holding still is a continuous load): "
                      "unbounded: no continuous rating: the file's effort limits are peak "
                      "torques") != std::string::npos);
}

TEST_CASE("validate accepts every bundled file") {
  const auto r = run_cli("validate " + kRobots + "/*.json " + kRobots + "/tasks/*.json");
  CHECK_MESSAGE(r.exit_code == 0, r.output);
  CHECK(r.output.find("error") == std::string::npos);
  const auto j =
      run_cli("validate --json " + kRobots + "/sainsmart_s5.json " + kRobots + "/actuators.json");
  REQUIRE(j.exit_code == 0);
  // stdout's JSON object, then stderr's warning lines (the S5's servos give no armature)
  const json doc = json::parse(j.output.substr(0, j.output.rfind("\n}") + 2));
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

TEST_CASE("kinematics commands: answers, bad input exit 2, out of reach exit 3") {
  const std::string s5 = kRobots + "/sainsmart_s5.json";
  const auto fk = run_cli("fk --json " + s5 + " --deg --q 30,45,150,0");
  REQUIRE(fk.exit_code == 0);
  const json pose = json::parse(fk.output);
  CHECK(pose["position"][0].get<double>() == doctest::Approx(0.026195).epsilon(1e-4));
  CHECK(pose["transform"].size() == 4);
  CHECK(run_cli("fk " + s5 + " --q 1,2,3").output.find("--q: needs 4 values") != std::string::npos);
  CHECK(run_cli("fk " + s5 + " --q 1,2,3").exit_code == 2);
  CHECK(run_cli("fk " + s5 + " --q 1,nan,3,0").exit_code == 2);
  CHECK(run_cli("fk " + s5 + " --q 1,x,3,0").exit_code == 2);
  CHECK(run_cli("fk " + s5 + " --q \"1,30 kg,3,0\"").exit_code == 2);
  CHECK(run_cli("fk " + s5 + " --q \"0,30 deg,90 deg,0\"").exit_code == 0);

  const auto ik = run_cli("ik --json " + s5 + " --xyz 10,10,15 --units cm");
  REQUIRE(ik.exit_code == 0);
  CHECK(json::parse(ik.output)["solutions"].size() == 4);
  const auto far = run_cli("ik " + s5 + " --xyz 1,0,0");
  CHECK(far.exit_code == 3);
  CHECK(far.output.find("misses the reachable set by 0.725") != std::string::npos);

  const auto jac = run_cli("jacobian --json " + s5 + " --deg --q 0,30,90,0");
  REQUIRE(jac.exit_code == 0);
  const json j = json::parse(jac.output);
  CHECK(j["singular"] == true);
  CHECK(j["jacobian"].size() == 6);
  CHECK(run_cli("jacobian " + s5 + " --q 0,0,1,0 --twist 1,2").exit_code == 2);

  const auto acc =
      run_cli("accuracy --json " + s5 + " --deg --q 60,30,135,0 --resolution \"1 deg\"");
  REQUIRE(acc.exit_code == 0);
  CHECK(json::parse(acc.output)["worst"]["norm"].get<double>() ==
        doctest::Approx(0.007739).epsilon(1e-4));
  CHECK(run_cli("accuracy " + s5 + " --q 0,0,0,0 --resolution \"1 kg\"").exit_code == 2);
}

TEST_CASE(
    "workspace's default runs on every bundled arm, a random sample where the grid is too large") {
  // 50 values per joint: 50⁴ = 6.25·10⁶ poses for the 4-joint arms, within the 10⁷ limit; 50⁵ =
  // 3.1·10⁸ for the SO-101, so a million random poses, said so, and what to give instead.
  for (const char* robot : {"sainsmart_s5.json", "ipn_anthropomorphic_4dof.json", "so101.json",
                            "so101_12v.json", "open_manipulator_x.json", "puma560.json"}) {
    CAPTURE(robot);
    const auto r = run_cli("workspace " + kRobots + "/" + robot);
    CHECK(r.exit_code == 0);
  }
  const auto so101 = run_cli("workspace " + kRobots + "/so101.json");
  CHECK(so101.output.find("note: the default grid of 50 values per joint has 3.12e+08 poses") !=
        std::string::npos);
  CHECK(so101.output.find("1000000 poses (uniform random in the joint-limit box)") !=
        std::string::npos);
  // Asked for, the grid is refused with what to change.
  const auto asked = run_cli("workspace " + kRobots + "/so101.json --samples 50");
  CHECK(asked.exit_code == 2);
  CHECK(asked.output.find("give fewer values per joint, or --random M") != std::string::npos);
}

TEST_CASE("workspace: files written whole, or not at all") {
  ScratchDir dir;
  const std::string s5 = kRobots + "/sainsmart_s5.json";
  const std::string csv = dir.path("ws.csv"), svg = dir.path("ws.svg");
  const auto ok = run_cli("workspace " + s5 + " --samples 6 --out " + csv + " --out " + svg);
  REQUIRE(ok.exit_code == 0);
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  CHECK(lines == 1 + 6 * 6 * 6 * 6);
  CHECK(std::filesystem::exists(svg));
  const std::string huge = dir.path("huge.csv");
  const auto too_many = run_cli("workspace " + s5 + " --samples 5000 --out " + huge);
  CHECK(too_many.exit_code == 2);
  CHECK(!std::filesystem::exists(huge));
  CHECK(!std::filesystem::exists(huge + ".partial"));
  CHECK(run_cli("workspace " + s5 + " --out " + dir.path("ws.txt")).exit_code == 2);
  // A full disk, as a file-size limit (its signal ignored, so writes fail with EFBIG): exit 2,
  // and neither the file nor the temporary is left.
  const std::string full = dir.path("full.csv");
  const auto disk_full =
      run_cli("workspace " + s5 + " --samples 6 --out " + full, "trap '' XFSZ; ulimit -f 8");
  CHECK(disk_full.exit_code == 2);
  CHECK(disk_full.output.find("writing failed") != std::string::npos);
  CHECK(!std::filesystem::exists(full));
  CHECK(!std::filesystem::exists(full + ".partial"));
  // An existing directory as the output: exit 2 naming it, nothing left beside it.
  const std::string taken = dir.path("taken.csv");
  std::filesystem::create_directory(taken);
  for (const std::string& command :
       {"workspace " + s5 + " --samples 6 --out " + taken,
        "trajectory " + kRobots + "/tasks/sainsmart_pick_place.json --out " + taken}) {
    const auto r = run_cli(command);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(taken + ": is a directory") != std::string::npos);
    CHECK(!std::filesystem::exists(taken + ".partial"));
  }
}

TEST_CASE(
    "trajectory: samples, time scaling, and malformed trajectory objects exit 2 with the path") {
  const std::string task = kRobots + "/tasks/cardoso_table8_link2.json";
  const auto ok = run_cli("trajectory --json " + task);
  REQUIRE(ok.exit_code == 0);
  const json t = json::parse(ok.output);
  CHECK(t["samples"] == 200);
  CHECK(t["duration"].get<double>() == doctest::Approx(2.0));
  CHECK(t["first_violation"].is_null());
  const auto slow = json::parse(run_cli("trajectory --json " + task + " --time-scale 2").output);
  CHECK(slow["duration"].get<double>() == doctest::Approx(4.0));
  CHECK(slow["peak_speed"][1].get<double>() ==
        doctest::Approx(t["peak_speed"][1].get<double>() / 2).epsilon(1e-12));

  ScratchDir dir;
  const json good = json::parse(R"({"schema": "armcap.task/1", "name": "t", "robot": ")" + kRobots +
                                R"(/sainsmart_s5.json",
    "trajectory": {"waypoints": [[0, 0, 1.57, 0], [0, 1, 1.57, 0]], "durations": ["1 s"]}})");
  struct Case {
    const char* pointer;
    json value;
    const char* path;
    const char* text;
  };
  const Case cases[] = {
      {"/trajectory/waypoints/1", json::array({0, 1, 1.57}), "/trajectory/waypoints/1",
       "has 3 values"},
      {"/trajectory/durations/0", "-1 s", "/trajectory/durations/0", "positive"},
      {"/trajectory/durations/0", "0 s", "/trajectory/durations/0", "positive"},
      {"/trajectory/profile", "septic", "/trajectory/profile", "must be one of"},
      {"/trajectory/samples_per_segment", 100000000, "/trajectory/samples_per_segment",
       "between 2 and 600000"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.path);
    json doc = good;
    doc[json::json_pointer(c.pointer)] = c.value;
    const std::string file = dir.write_json("task.json", doc);
    const auto r = run_cli("trajectory " + file);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(std::string(c.path) + ": ") != std::string::npos);
    CHECK(r.output.find(c.text) != std::string::npos);
  }
}

TEST_CASE("convert --to urdf reads back, by default, to the same answers for every bundled arm") {
  // The issue's case: the S5 written as URDF gave fk (0.064299, 0.037123, 0.074246) m at
  // (30, 45, 150, 0) deg, the tip link4 instead of the tool, and 1.4813 kg (0.7073 kg with
  // --tip tool_link: the servos' envelopes lost) instead of 0.6321 kg on its pick and place.
  struct Arm {
    std::string name;
    int dof;
    std::vector<std::string> tasks;
  };
  const std::vector<Arm> arms = {{"sainsmart_s5",
                                  4,
                                  {"sainsmart_pick_place", "sainsmart_straight_line",
                                   "cardoso_table8_link2", "cardoso_table8_link3"}},
                                 {"open_manipulator_x", 4, {"open_manipulator_x_pick_place"}},
                                 {"so101", 5, {"so101_pick_place", "so101_fast_transfer"}},
                                 {"ipn_anthropomorphic_4dof", 4, {"ipn_reach_hold"}},
                                 {"puma560", 6, {}}};
  for (const auto& [arm, dof, tasks] : arms) {
    CAPTURE(arm);
    ScratchDir dir;
    const std::string original = kRobots + "/" + arm + ".json", urdf = dir.path(arm + ".urdf");
    REQUIRE(run_cli("convert " + original + " --to urdf --out " + urdf).exit_code == 0);
    const auto validated = run_cli("validate " + urdf);
    CHECK(validated.exit_code == 0);
    CHECK(validated.output.find("-> tool_link") != std::string::npos);
    std::string q;
    for (int i = 0; i < dof; ++i) q += (i ? "," : "") + std::to_string(0.3 + 0.1 * i);
    const json a = json::parse(run_cli("fk " + original + " --q " + q + " --json").output);
    const json b = json::parse(run_cli("fk " + urdf + " --q " + q + " --json").output);
    // To a nanometre: the URDF's roll-pitch-yaw text near pitch = 90 deg (the SO-101's
    // joints) loses digits that the rotation matrices kept.
    for (int k = 0; k < 3; ++k)
      CHECK(std::abs(b["position"][k].get<double>() - a["position"][k].get<double>()) < 1e-9);
    for (const std::string& task : tasks) {
      CAPTURE(task);
      const std::string t = " " + kRobots + "/tasks/" + task + ".json --json";
      const auto pa = run_cli("payload " + original + t), pb = run_cli("payload " + urdf + t);
      REQUIRE(pa.exit_code == pb.exit_code);
      if (pa.exit_code == 0)
        CHECK(json::parse(pb.output)["payload_kg"].get<double>() ==
              doctest::Approx(json::parse(pa.output)["payload_kg"].get<double>()).epsilon(1e-9));
      else  // the same reason (so101_fast_transfer at its own timing is too fast)
        CHECK(pb.output == pa.output);
    }
  }
  // The 11.1 V battery task takes the XM430-W350 between its 12 V catalog entry and another: the
  // URDF carries each servo at its own voltage, so the catalog is given.
  ScratchDir dir;
  const std::string omx = dir.path("omx.urdf"),
                    task = " " + kRobots + "/tasks/open_manipulator_x_battery.json --json";
  REQUIRE(
      run_cli("convert " + kRobots + "/open_manipulator_x.json --to urdf --out " + omx).exit_code ==
      0);
  const auto alone = run_cli("payload " + omx + task);
  CHECK(alone.exit_code == 2);
  CHECK(alone.output.find("goes in --catalog") != std::string::npos);
  const auto pa = run_cli("payload " + kRobots + "/open_manipulator_x.json" + task);
  const auto pb = run_cli("payload " + omx + task + " --catalog " + kRobots + "/actuators.json");
  REQUIRE(pb.exit_code == pa.exit_code);
  CHECK(json::parse(pb.output)["payload_kg"].get<double>() ==
        doctest::Approx(json::parse(pa.output)["payload_kg"].get<double>()).epsilon(1e-9));
}

TEST_CASE("URDF robots on the command line: --tip, convert, validate --strict, ik --pitch") {
  const std::string omx = kRobots + "/urdf/open_manipulator_x.urdf";
  // Without --tip the chain runs to the last moving link: the left finger (the right one is a
  // mimic joint, held), so five joints.
  auto r = run_cli("fk " + omx + " --q 0,0,0,0");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("needs 5 values") != std::string::npos);
  // The awkward test arm branches: the candidates are named.
  r = run_cli("fk " + armcap::test::source_path("tests/data/awkward_arm.urdf") + " --q 0,0,0,0");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("candidate tips are side_link, link4") != std::string::npos);
  // The tip at the gripper's center: x = 12 + 24 + 124 + 126 mm, z = 59.5 + 128 mm (the URDF's
  // joint origins).
  r = run_cli("fk " + omx + " --tip end_effector_link --q 0,0,0,0 --json");
  REQUIRE(r.exit_code == 0);
  const json fk = json::parse(r.output);
  CHECK(fk["position"][0].get<double>() == doctest::Approx(0.286).epsilon(1e-12));
  CHECK(fk["position"][2].get<double>() == doctest::Approx(0.1875).epsilon(1e-12));
  CHECK(run_cli("fk " + omx + " --tip no_such_link --q 0,0,0,0").exit_code == 2);
  // Placeholder efforts warn; --strict makes them errors.
  r = run_cli("validate " + omx);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("every joint has the effort limit 1000.000 N·m") != std::string::npos);
  CHECK(run_cli("validate --strict " + omx).exit_code == 2);
  CHECK(run_cli("convert " + kRobots + "/sainsmart_s5.json --to yaml").exit_code == 2);
  // --pitch: the closed form on the OpenManipulator-X, refused on the S5's rolling wrist.
  r = run_cli("ik " + kRobots + "/open_manipulator_x.json --xyz 0.2,0.05,0.1 --deg --pitch -30");
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("closed-form") != std::string::npos);
  r = run_cli("ik " + kRobots + "/sainsmart_s5.json --xyz 0.1,0.1,0.15 --deg --pitch -30");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--pitch") != std::string::npos);
}

TEST_CASE("messages give each quantity its own unit") {
  // The issue's cases: "misses it by 0.0716994 (m and rad)", and a pose in radians inside an
  // optimize block whose every other pose is in degrees.
  const auto ik = run_cli("ik " + kRobots + "/puma560.json --xyz 0.8,0.3,0.3 --rpy 0,90,0 --deg");
  CHECK(ik.exit_code == 3);
  CHECK(ik.output.find("(m and rad)") == std::string::npos);
  CHECK(ik.output.find(" mm and ") != std::string::npos);
  CHECK(ik.output.find("°") != std::string::npos);
  // The S5's pick and place box has the shoulder and elbow at 30° and 110° at its worst corner.
  const auto opt = run_cli("payload " + kRobots + "/sainsmart_s5.json " + kRobots +
                           "/tasks/sainsmart_pick_place.json --method optimize");
  CHECK(opt.exit_code == 0);
  CHECK(opt.output.find("at the pose [0.0000°, 30.0000°, 110.0000°, 0.0000°]") !=
        std::string::npos);
  CHECK(opt.output.find("] rad") == std::string::npos);
}

TEST_CASE("timing: an arm without torque limits is timed kinematically, --kinematic asks for it") {
  // The PUMA 560 file has no actuators and no effort limits: with the task's velocity and
  // acceleration limits a waist move is the trapezoid T = θ/v + v/a, which the task's own
  // trapezoidal profile already is (the issue's case: 0.38 % slower at 1,000 grid points).
  ScratchDir dir;
  const json task = {{"schema", "armcap.task/1"},
                     {"name", "two poses"},
                     {"trajectory",
                      {{"space", "joint"},
                       {"profile", "trapezoidal"},
                       {"waypoints", {{0, 0, 0, 0, 0, 0}, {1.2, 0, 0, 0, 0, 0}}},
                       {"max_velocity", {2}},
                       {"max_acceleration", {8}}}}};
  const std::string t = dir.write_json("t.json", task);
  const auto r = run_cli("--json timing " + kRobots + "/puma560.json " + t);
  REQUIRE(r.exit_code == 0);
  const json out = json::parse(r.output);
  CHECK(out["kinematic"].get<bool>());
  const double exact = 1.2 / 2.0 + 2.0 / 8.0;
  const double estimate = out["grid_error_estimate"].get<double>();
  const double error = out["duration_s"].get<double>() / exact - 1;
  CHECK(error >= -1e-12);
  CHECK(error < 5e-3);
  CHECK(estimate == doctest::Approx(error).epsilon(0.1));  // the estimate, to 10 %
  // Four times the grid: the error first order in the spacing, about a quarter of it.
  const json finer = json::parse(
      run_cli("--json timing " + kRobots + "/puma560.json " + t + " --grid 4000").output);
  const double finer_error = finer["duration_s"].get<double>() / exact - 1;
  CHECK(finer_error >= 0.2 * error);
  CHECK(finer_error <= 0.3 * error);
  const auto text = run_cli("timing " + kRobots + "/puma560.json " + t);
  CHECK(text.output.find("kinematic: velocity and acceleration limits only") != std::string::npos);
  // An arm with servos is timed by its torques, unless asked: the SO-101's pick and place is
  // faster with its STS3215s' torques left free.
  const std::string so101 = kRobots + "/so101.json " + kRobots + "/tasks/so101_fast_transfer.json";
  const json with_torque = json::parse(run_cli("--json timing " + so101).output);
  const json free = json::parse(run_cli("--json timing " + so101 + " --kinematic").output);
  CHECK(!with_torque["kinematic"].get<bool>());
  CHECK(free["kinematic"].get<bool>());
  CHECK(free["duration_s"].get<double>() < with_torque["duration_s"].get<double>());
}

TEST_CASE("ik on a 5-joint arm: the gripper's pitch and roll, not an arbitrary wrist roll") {
  // The issue's case: the SO-101's ik listed 11 position-only solutions with an arbitrary wrist
  // roll, and --pitch was refused. Its gripper points along the wrist roll's axis, which lies
  // horizontal along +x at q = 0 (the URDF's zero: the Jacobian's ω₅ is (-1, 0, 0) there).
  const std::string so101 = kRobots + "/so101.json";
  const auto r = run_cli("--json ik " + so101 + " --xyz 0.25,0,0.1 --deg --pitch -45 --roll 90");
  REQUIRE(r.exit_code == 0);
  const json ik = json::parse(r.output);
  REQUIRE(!ik["solutions"].empty());
  // The roll axis at q = 0 as the URDF has it, (-1, 0, 0) to 1e-5 rad, reversed to point out of
  // the wrist, carried by the tool's rotation to any pose.
  const json rest = json::parse(run_cli("--json fk " + so101 + " --q 0,0,0,0,0").output);
  const json jacobian = json::parse(run_cli("--json jacobian " + so101 + " --q 0,0,0,0,0").output);
  Eigen::Matrix3d R0;
  Eigen::Vector3d approach0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) R0(i, k) = rest["rotation"][i][k].get<double>();
    approach0(i) = -jacobian["jacobian"][3 + i][4].get<double>();
  }
  CHECK(approach0.x() == doctest::Approx(1).epsilon(1e-9));
  const Eigen::Vector3d approach_in_tool = R0.transpose() * approach0;
  for (const json& s : ik["solutions"]) {
    std::string q;
    for (const auto& v : s["q"]) q += (q.empty() ? "" : ",") + std::to_string(v.get<double>());
    const json fk = json::parse(run_cli("--json fk " + so101 + " --q " + q).output);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) R(i, k) = fk["rotation"][i][k].get<double>();
    // to_string keeps 6 decimals of each joint angle: the check is to 1e-5.
    const Eigen::Vector3d approach = R * approach_in_tool;
    CHECK(std::asin(approach.z()) * 180 / armcap::kPi == doctest::Approx(-45).epsilon(1e-5));
    CHECK(fk["position"][0].get<double>() == doctest::Approx(0.25).epsilon(1e-5));
    CHECK(std::abs(fk["position"][1].get<double>()) < 1e-5);
    CHECK(fk["position"][2].get<double>() == doctest::Approx(0.1).epsilon(1e-5));
    CHECK(s["q"][4].get<double>() == doctest::Approx(armcap::kPi / 2).epsilon(1e-12));
  }
  // Without --roll the roll joint keeps --q0's value (0 by default), and says so.
  const auto kept = run_cli("ik " + so101 + " --xyz 0.25,0,0.1 --deg --pitch -45");
  CHECK(kept.exit_code == 0);
  CHECK(kept.output.find("joint 5 kept at 0.0000°") != std::string::npos);
  // --roll belongs to such arms, with --pitch.
  CHECK(run_cli("ik " + so101 + " --xyz 0.25,0,0.1 --roll 1").exit_code == 2);
  CHECK(run_cli("ik " + kRobots + "/open_manipulator_x.json --xyz 0.2,0.05,0.1 --pitch 0 --roll 1")
            .exit_code == 2);
}

TEST_CASE("dynamics --json: the servo's motor torque through BAM's friction, and what it takes") {
  // The SO-101 still, the shoulder and elbow held against gravity beyond what friction holds
  // alone: BAM's m1 for the STS3215 helps each by its friction_base (its file's number), the
  // motor giving τ − sign(τ)·friction_base; moving, the friction opposes the motion.
  const double friction_base = 0.05239296084748866;  // bam/feetech_sts3215_7_4V/m1.json
  const double viscous = 0.05908515565091076;
  const std::string robot = kRobots + "/so101.json --q 0,-20,30,60,0 --deg --payload 0.2";
  const json still = json::parse(run_cli("--json dynamics " + robot).output);
  const json moving = json::parse(run_cli("--json dynamics " + robot + " --qd 0,30,0,0,0").output);
  for (const int j : {1, 2}) {
    CAPTURE(j);
    const double tau = still["tau"][j].get<double>();
    REQUIRE(std::abs(tau) > friction_base);
    CHECK(still["gearbox_friction"][j].get<double>() ==
          doctest::Approx(-std::copysign(friction_base, tau)).epsilon(1e-12));
    CHECK(still["motor_torque"][j].get<double>() ==
          doctest::Approx(tau - std::copysign(friction_base, tau)).epsilon(1e-12));
  }
  const double rate = 30.0 * armcap::kPi / 180.0;
  CHECK(moving["gearbox_friction"][1].get<double>() ==
        doctest::Approx(friction_base + viscous * rate).epsilon(1e-12));
}

TEST_CASE("payload --json says which protection governs: the current limit, the overload") {
  ScratchDir dir;
  json catalog = json::parse(read_file(kRobots + "/actuators.json"));
  for (auto& a : catalog["actuators"]) {
    // The catalog moves to a scratch folder: its BAM files named where they are.
    if (a.contains("friction"))
      a["friction"]["bam"] = kRobots + "/" + a["friction"]["bam"].get<std::string>();
    if (a["name"] == "STS3215-C001") {
      a["current_limit"] = "1.5 A";
      a["overload"] = {{"torque", "0.6 N*m"}, {"time", "0.3 s"}};
    }
  }
  const std::string args = kRobots + "/so101.json " + kRobots +
                           "/tasks/so101_pick_place.json --catalog " +
                           dir.write_json("catalog.json", catalog);
  const json r = json::parse(run_cli("--json payload " + args).output);
  CHECK(r["peak"]["governed_by"] == "current_limit");
  REQUIRE(r.contains("overload"));
  CHECK(r["overload"]["payload_kg"].get<double>() < r["peak"]["payload_kg"].get<double>());
  CHECK(r["governs"] == "overload");
  CHECK(r["limit_kind"] == "overload");
  CHECK(r["payload_kg"] == r["overload"]["payload_kg"]);
  const auto text = run_cli("payload " + args);
  CHECK(text.output.find("is below its envelope and governs") != std::string::npos);
  CHECK(text.output.find("overload limit (a servo above its overload threshold") !=
        std::string::npos);
  CHECK(text.output.find("governing: the overload limit") != std::string::npos);
}
