// URDF robots: what the loader refuses (each error names the file and the element), that the
// description's form does not change the dynamics (dummy fixed links, a round trip through
// armcap JSON), what the URDF says is used, and the OpenManipulator-X's stated reach. Agreement
// with an independent engine is DART's (tests/dart, run by ctest in the Release build).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/dynamics/robot_lint.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/torque_limits.hpp"
#include "support.hpp"
#include "torque_samples.hpp"

using namespace armcap;
using armcap::test::check_input_error;
using armcap::test::largest_difference;
using armcap::test::ScratchDir;
using armcap::test::torques;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  return text.replace(at, from.size(), to);
}

const std::string& awkward_text() {
  static const std::string text =
      armcap::test::read_file(test::source_path("tests/data/awkward_arm.urdf"));
  return text;
}

// A two-joint arm; each error test breaks one thing in it.
const char* kSmallArm = R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="2" velocity="3"/>
  </joint>
  <link name="l1">
    <inertial><mass value="0.2"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="2" velocity="3"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
</robot>
)";

void check_urdf_error(const std::string& text, const std::string& element,
                      const std::string& message, const UrdfChain& chain = {}) {
  ScratchDir dir;
  const std::string file = dir.write("arm.urdf", text);
  check_input_error([&] { load_robot(file, nullptr, nullptr, chain); }, element, message);
}

}  // namespace

TEST_CASE("bad URDF files are refused, naming the file and the element") {
  // An attribute value whose closing quote is missing, on line 6.
  check_urdf_error(replaced(kSmallArm, "<origin xyz=\"0 0 0.1\"/>", "<origin xyz=\"0 0 0.1/>"),
                   "line 6", "not valid XML");
  check_urdf_error(replaced(kSmallArm, "<robot name=\"small\">",
                            "<robot name=\"small\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"),
                   "", "xacro");
  check_urdf_error(
      replaced(kSmallArm, "name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"floating\""),
      "joint j2", "floating", {"l2", "", {}});
  check_urdf_error(replaced(kSmallArm, "<mass value=\"0.2\"/>", "<mass value=\"-0.2\"/>"),
                   "line 10: link l1: <mass value>", "must be non-negative, got \"-0.2\"");
  check_urdf_error(replaced(kSmallArm, "<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>"),
                   "joint j2", "zero <axis>");
  // l2 gets a second parent joint.
  check_urdf_error(replaced(kSmallArm, "</robot>", R"(<joint name="j3" type="fixed">
    <parent link="base"/><child link="l2"/></joint></robot>)"),
                   "link l2", "has two parents, joints j2 and j3");
  // j2 hangs l2 below itself: a loop, which urdfdom itself lets through.
  check_urdf_error(replaced(kSmallArm, "<parent link=\"l1\"/><child link=\"l2\"/>",
                            "<parent link=\"l2\"/><child link=\"l2\"/>"),
                   "joint j2", "closes a loop");
  check_urdf_error(kSmallArm, "tip", "no link \"l3\"", {"l3", "", {}});
  check_urdf_error(kSmallArm, "frozen", "no joint \"j4\"", {"", "", {{"j4", 0.0}}});
  check_urdf_error(kSmallArm, "base", "no link \"bse\" in the file (did you mean \"base\"?)",
                   {"", "bse", {}});
  check_input_error([&] { load_robot(test::source_path("tests/data/awkward_arm.urdf")); }, "tip",
                    "candidate tips are side_link, link4");
}

TEST_CASE(
    "every number of a URDF is checked as robot JSON's numbers are, naming line and element") {
  // urdfdom reads each of these masses as 0 kg, or drops the element, without a word.
  for (const char* mass : {"abc", "nan", "inf", "", "1.0.0", "0x10", "0.16 kg", " "})
    check_urdf_error(
        replaced(kSmallArm, "<mass value=\"0.2\"/>", std::string("<mass value=\"") + mass + "\"/>"),
        "line 10: link l1: <mass value>", "must be");
  check_urdf_error(replaced(kSmallArm, "<mass value=\"0.2\"/>", "<mass value=\"1e999\"/>"),
                   "line 10: link l1: <mass value>", "within a double's range, got \"1e999\"");
  check_urdf_error(replaced(kSmallArm, "<mass value=\"0.2\"/>", "<mass value=\"2e4\"/>"),
                   "line 10: link l1: <mass value>", "outside the accepted range of a mass");
  check_urdf_error(replaced(kSmallArm, "ixx=\"1e-4\"", "ixx=\"nan\""),
                   "line 10: link l1: <inertia ixx>", "must be a finite number, got \"nan\"");
  // An inertial origin of 2 or 4 values, or a nan angle: urdfdom drops the whole inertial.
  check_urdf_error(replaced(kSmallArm, "<origin xyz=\"0.05 0 0\"/>", "<origin xyz=\"0.05 0\"/>"),
                   "line 18: link l2: <origin xyz>", "must be 3 numbers, got 2");
  check_urdf_error(
      replaced(kSmallArm, "<origin xyz=\"0.05 0 0\"/>", "<origin xyz=\"0.05 0 0 1\"/>"),
      "line 18: link l2: <origin xyz>", "must be 3 numbers, got 4");
  check_urdf_error(replaced(kSmallArm, "<origin xyz=\"0.05 0 0\"/>",
                            "<origin xyz=\"0.05 0 0\" rpy=\"nan 0 0\"/>"),
                   "line 18: link l2: <origin rpy>", "finite");
  // A joint angle of 1e308 rad, which urdfdom reduces to 2.67 rad.
  check_urdf_error(replaced(kSmallArm, "<origin xyz=\"0 0 0.1\"/>",
                            "<origin xyz=\"0 0 0.1\" rpy=\"1e308 0 0\"/>"),
                   "line 6: joint j1: <origin rpy>", "outside the accepted range of an angle");
  // Negative effort and velocity limits, which urdfdom drops.
  for (const char* limit : {"effort", "velocity"})
    check_urdf_error(replaced(kSmallArm, std::string(limit) + "=\"" + (limit[0] == 'e' ? "2" : "3"),
                              std::string(limit) + "=\"-1"),
                     std::string("line 7: joint j1: <limit ") + limit + ">",
                     "must be non-negative");
  check_urdf_error(replaced(kSmallArm, "<joint name=\"j2\"", "<joint name=\"\""),
                   "line 12: joint: <joint name>", "a joint needs a name");
  check_urdf_error(replaced(kSmallArm, "<link name=\"l1\">", "<link name=\"\">"),
                   "line 9: link: <link name>", "a link needs a name");
}

TEST_CASE("XML that TinyXML lets through is refused: nesting, entities, comments, a second root") {
  check_urdf_error(kSmallArm + std::string("<robot name=\"again\"/>\n"), "line 21",
                   "an element after the end of the root element");
  check_urdf_error(
      replaced(kSmallArm, "<link name=\"base\"/>", "<!-- a -- b --><link name=\"base\"/>"),
      "line 3", "\"--\" inside a comment");
  check_urdf_error(replaced(kSmallArm, "<robot name=\"small\">", "<robot name=\"small&bad;\">"),
                   "line 2", "the undefined entity \"&bad;\"");
  check_urdf_error(replaced(kSmallArm, "<?xml version=\"1.0\"?>",
                            "<?xml version=\"1.0\"?><!DOCTYPE robot [<!ENTITY e \"x\">]>"),
                   "line 1", "internal subset");
  check_urdf_error(replaced(kSmallArm, "<robot name=\"small\">",
                            "<robot name=\"sm\xff"
                            "all\">"),
                   "line 2", "not valid UTF-8");
  check_urdf_error(replaced(kSmallArm, "<robot name=\"small\">",
                            "<robot name=\"sm\x01"
                            "all\">"),
                   "line 2", "control character");
  // 200,000 nested elements (1.4 MB) would overflow TinyXML's recursion; 10,000 took 6.7 s.
  for (const int depth : {101, 10'000, 200'000}) {
    CAPTURE(depth);
    std::string deep = "<robot name=\"deep\">\n";
    for (int i = 0; i < depth; ++i) deep += "<a>";
    for (int i = 0; i < depth; ++i) deep += "</a>";
    deep += "\n<link name=\"l\"/></robot>\n";
    check_urdf_error(deep, "line 2", "elements nested more than 100 deep");
  }
  // Character references and the five predefined entities stay valid, and 100 levels are taken.
  std::string hundred = "<robot name=\"&lt;&#65;&#x42;&amp;\">";
  for (int i = 0; i < 98; ++i) hundred += "<a>";
  for (int i = 0; i < 98; ++i) hundred += "</a>";
  hundred +=
      "<link name=\"l\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"l\"/><child link=\"m\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<link name=\"m\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
      "izz=\"1\"/></inertial></link></robot>";
  ScratchDir dir;
  CHECK(load_robot(dir.write("hundred.urdf", hundred)).dof() == 1);
}

TEST_CASE("the chain read is listed, and a default chain ending in a gripper joint is named") {
  // The OpenManipulator-X's URDF without --tip: its default chain ends in the left jaw, which
  // the right jaw mimics, one joint more than the arm's four.
  std::vector<std::string> warnings;
  const std::string omx = test::source_path("robots/urdf/open_manipulator_x.urdf");
  const Robot robot = load_robot(omx, nullptr, &warnings);
  CHECK(robot.dof() == 5);
  CHECK(robot.description().notes.front() ==
        "chain world -> gripper_left_link, 5 joints: joint1, joint2, joint3, joint4, "
        "gripper_left_joint");
  CHECK(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find(
               "joint gripper_left_joint: the default chain ends in it, a gripper or finger "
               "joint (mimic joint gripper_right_joint follows it), so the payload point "
               "rides on it; --tip link5 leaves it out") != std::string::npos;
  }));
  // With the tip the warning names, four joints and no such warning.
  warnings.clear();
  CHECK(load_robot(omx, nullptr, &warnings, {"link5", "", {}}).dof() == 4);
  CHECK(std::none_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("gripper or finger joint") != std::string::npos;
  }));
}

TEST_CASE("a default chain ending in a revolute jaw is named by the jaw's name") {
  // The SO-101's URDF ends in its revolute "gripper" joint and SO-ARM100's MJCF in "Jaw":
  // neither prismatic nor mimicked, each the arm's jaw, on which the payload point would ride.
  for (const auto& [file, joint, tip] :
       {std::tuple{"robots/urdf/so101_new_calib.urdf", "gripper", "gripper_link"},
        std::tuple{"robots/mjcf/so_arm100.xml", "Jaw", "Fixed_Jaw"}}) {
    CAPTURE(file);
    std::vector<std::string> warnings;
    load_robot(test::source_path(file), nullptr, &warnings);
    const std::string said = std::string("joint ") + joint +
                             ": the default chain ends in it, a gripper or finger joint (its "
                             "name says ";
    CHECK(std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) {
      return w.find(said) != std::string::npos &&
             w.find(std::string("--tip ") + tip + " leaves it out") != std::string::npos;
    }));
  }
}

TEST_CASE("a tip or base is only for URDF robots") {
  check_input_error(
      [&] {
        load_robot(test::source_path("robots/sainsmart_s5.json"), nullptr, nullptr,
                   {"link3", "", {}});
      },
      "tip", "chooses a chain of a URDF or MJCF robot");
}

TEST_CASE("dummy fixed links change nothing") {
  // A massless link on a fixed joint with no offset inside the chain, and one with an offset
  // compensated by the next joint's origin.
  ScratchDir dir;
  const std::string plain = dir.write("plain.urdf", awkward_text());
  std::string dummy = replaced(awkward_text(), R"(<joint name="bracket" type="fixed">
    <parent link="link1"/>)",
                               R"(<joint name="dummy" type="fixed">
    <parent link="link1"/><child link="dummy_link"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="dummy_link"/>
  <joint name="bracket" type="fixed">
    <parent link="dummy_link"/>)");
  const std::string with_dummy = dir.write("dummy.urdf", dummy);
  const UrdfChain chain{"tool_link", "", {}};
  const Robot a = load_robot(plain, nullptr, nullptr, chain);
  const Robot b = load_robot(with_dummy, nullptr, nullptr, chain);
  REQUIRE(a.dof() == 4);
  REQUIRE(b.dof() == 4);
  CHECK(largest_difference(torques(a), torques(b)) < 1e-12);
}

TEST_CASE("a URDF robot written as armcap JSON and read back has the same dynamics") {
  ScratchDir dir;
  const Robot urdf = load_robot(test::source_path("tests/data/awkward_arm.urdf"), nullptr, nullptr,
                                {"tool_link", "", {}});
  const Robot json = load_robot(dir.write_json("awkward.json", robot_to_json(urdf)));
  CHECK(largest_difference(torques(urdf), torques(json)) < 1e-12);
  JointVector q(4);
  q << 0.3, -1.2, 0.04, 0.7;
  CHECK((fkine(urdf, q).matrix() - fkine(json, q).matrix()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(json.joint(1).limits.continuous);
  CHECK(json.joint(2).type == JointType::Prismatic);
}

TEST_CASE("what the URDF says is used: limits, effort, damping and friction") {
  const Robot r = load_robot(test::source_path("tests/data/awkward_arm.urdf"), nullptr, nullptr,
                             {"tool_link", "", {}});
  // Numbers from tests/data/awkward_arm.urdf.
  CHECK(r.joint(0).limits.lower == -2.5);
  CHECK(r.joint(0).limits.upper == 2.5);
  CHECK(*r.joint(0).limits.velocity == 3.0);
  CHECK(*r.joint(0).effort_limit == 6.0);
  CHECK(r.joint(0).friction.viscous == 0.05);
  CHECK(r.joint(0).friction.coulomb == 0.02);
  CHECK(r.joint(1).limits.continuous);
  CHECK(r.joint(2).type == JointType::Prismatic);
  CHECK(r.joint(2).limits.upper == 0.1);
  // The effort is the joint's torque limit when it has no actuator and the task gives none.
  Task task;
  const TorqueLimits limits(r, task);
  CHECK(limits.peak(0, 0.0) == 6.0);
  CHECK(limits.source(0) == "effort limit");
  // Masses: link1 + bracket_link; link4 + tool_link + camera_link (past the tip).
  CHECK(r.joint(0).link.mass == doctest::Approx(0.35 + 0.12).epsilon(1e-15));
  CHECK(r.joint(3).link.mass == doctest::Approx(0.09 + 0.01 + 0.03).epsilon(1e-15));
}

TEST_CASE("the OpenManipulator-X reaches 0.380 m from joint 1, as ROBOTIS states") {
  const Robot omx = load_robot(test::source_path("robots/open_manipulator_x.json"));
  // Joint 1's axis is the vertical line 12 mm in front of the base origin (its URDF origin).
  const auto reach = [&](const JointVector& q) {
    const Eigen::Vector3d p = fkine(omx, q).translation();
    return std::hypot(p.x() - 0.012, p.y());
  };
  // Stretched out: joint 2 lays link 3 (24 mm forward, 128 mm up) flat, joint 3 undoes it.
  const double lay = std::atan2(0.128, 0.024);
  JointVector q(4);
  q << 0.0, lay, -lay, 0.0;
  CHECK(reach(q) == doctest::Approx(0.380).epsilon(0.001));
  std::mt19937_64 rng(3);
  double farthest = 0.0;
  for (int s = 0; s < 20000; ++s) {
    for (int i = 0; i < 4; ++i)
      q(i) = std::uniform_real_distribution<double>(omx.joint(i).limits.lower,
                                                    omx.joint(i).limits.upper)(rng);
    farthest = std::max(farthest, reach(q));
  }
  CHECK(farthest <= 0.3803);
}

TEST_CASE("DH robots written as URDF and read back have the same dynamics and tool pose") {
  for (const char* name : {"sainsmart_s5", "ipn_anthropomorphic_4dof", "puma560"}) {
    CAPTURE(name);
    ScratchDir dir;
    const Robot dh = load_robot(test::source_path("robots/" + std::string(name) + ".json"));
    const Robot urdf = load_robot(dir.write("arm.urdf", robot_to_urdf(dh)), nullptr, nullptr,
                                  {"tool_link", "", {}});
    armcap::test::check_same_arm(dh, urdf);
  }
}

TEST_CASE(
    "a name with control characters, tabs and line ends is written as well-formed XML, then "
    "refused") {
  ScratchDir dir;
  RobotDescription d = load_robot(test::source_path("robots/sainsmart_s5.json")).description();
  d.name = "arm\x01 \"q\" <a>\tb\nc --x-";
  d.source = d.name;
  const std::string urdf = robot_to_urdf(Robot(d));
  CHECK(urdf.find('\x01') == std::string::npos);
  CHECK(urdf.find("name=\"arm\xEF\xBF\xBD &quot;q&quot; &lt;a&gt;&#9;b&#10;c --x-\"") !=
        std::string::npos);
  // Read back, the XML is well formed (it passes the loader's XML checks), and the name is
  // refused for what it is: a tab and a line end break every line that quotes it.
  check_input_error(
      [&] {
        load_robot(dir.write("arm.urdf", urdf), nullptr, nullptr, {"tool_link", "", {}});
      },
      "line 4: robot: <robot name>",
      "must be a name without control characters (tabs, line breaks), got \"arm\xEF\xBF\xBD "
      "\"q\" <a>\\x09b\\x0Ac --x-\"");
  d.name = "arm \"q\" <a> --x-";
  const Robot back = load_robot(dir.write("arm.urdf", robot_to_urdf(Robot(d))), nullptr, nullptr,
                                {"tool_link", "", {}});
  CHECK(back.name() == d.name);
}

TEST_CASE("lint: each suspicious description named, with its numbers") {
  const auto lint = [](const std::string& text, const UrdfChain& chain = {}) {
    ScratchDir dir;
    return lint_robot(load_robot(dir.write("arm.urdf", text), nullptr, nullptr, chain));
  };
  const auto has = [](const std::vector<std::string>& found, const std::string& text) {
    return std::any_of(found.begin(), found.end(),
                       [&](const std::string& f) { return f.find(text) != std::string::npos; });
  };
  // The small arm: efforts 2 N·m on both joints.
  std::vector<std::string> found = lint(kSmallArm);
  CHECK(has(found, "every joint has the effort limit 2.000 N·m"));
  // Link 2 (0.1 kg, 5 cm out) held horizontal by joint 2 needs 0.1 · 9.81 · 0.05 = 0.04905 N·m;
  // below 0.04 N·m the arm cannot hold itself up.
  found = lint(replaced(replaced(kSmallArm, "effort=\"2\"", "effort=\"3\""), "effort=\"2\"",
                        "effort=\"0.04\""));
  CHECK(!has(found, "every joint"));
  CHECK(has(found,
            "joint 2 (j2): holding the arm up at its zero pose takes 0.049 N·m, more than "
            "its limit of 0.040 N·m"));
  found = lint(replaced(kSmallArm, "<mass value=\"0.1\"/>", "<mass value=\"1e-7\"/>"));
  CHECK(has(found, "joint 2 (j2): its link's mass 1.00e-07 kg is near zero"));
  found = lint(replaced(kSmallArm, "<origin xyz=\"0.05 0 0\"/>", "<origin xyz=\"1.5 0 0\"/>"));
  CHECK(has(found, "joint 2 (j2): its link's center of mass is 1.500 m from the joint"));
}

TEST_CASE("lint: placeholder efforts and velocities the actuators replace (the bundled SO-101)") {
  const Robot robot = load_robot(test::source_path("robots/so101.json"));
  // so101_new_calib.urdf: effort="10", velocity="10" on every joint; the STS3215-C001 stalls at
  // 19.5 kgf·cm = 1.912 N·m and runs at 52.1 rpm = 5.456 rad/s unloaded. Every joint has the
  // servo, whose envelope bounds it: no warning about the placeholders, one note each.
  const std::vector<std::string> warned = lint_robot(robot);
  CHECK(std::none_of(warned.begin(), warned.end(), [](const std::string& w) {
    return w.find("effort limit") != std::string::npos ||
           w.find("velocity limit") != std::string::npos;
  }));
  const std::vector<std::string> notes = superseded_limits(robot);
  REQUIRE(notes.size() == 2);
  CHECK(notes[0] ==
        "joints 1, 2, 3, 4, 5: the file's effort limit 10.000 N·m is above the stall torque of "
        "their STS3215-C001 (1.912 N·m): the servo's envelope is used");
  CHECK(notes[1] ==
        "joints 1, 2, 3, 4, 5: the file's velocity limit 10.000 rad/s is above the no-load speed "
        "of their STS3215-C001 (5.456 rad/s): the servo's envelope is used");
  // Without its servos the same file's placeholders are what an analysis would use: a warning.
  const std::vector<std::string> bare =
      lint_robot(load_robot(test::source_path("robots/urdf/so101_new_calib.urdf")));
  CHECK(std::count_if(bare.begin(), bare.end(), [](const std::string& w) {
          return w.find("every joint has the effort limit 10.000 N·m") != std::string::npos;
        }) == 1);
}

TEST_CASE("overlay: a servo swapped on a URDF whose link masses include the servos drawn") {
  // The small arm drawn with an MG996R (55 g) at j2, given a DS3218 (60 g): the link before j2
  // takes the 5 g difference as a point mass at j2's origin, 0.1 m out from j1's vertical axis.
  // j1's inertia grows by m·r² = 0.005 · 0.1² = 5e-5 kg·m²; j2's axis runs through the point,
  // so nothing else moves.
  ScratchDir dir;
  dir.write("arm.urdf", kSmallArm);
  const ActuatorCatalog catalog = load_catalog(test::source_path("robots/actuators.json"));
  const std::string same = R"({"schema": "armcap.robot/1", "name": "small", "urdf": "arm.urdf",
    "actuators": {"j1": "MG996R", "j2": "DS3218"})";
  const Robot drawn = load_robot(dir.write("drawn.json", same + "}"), &catalog);
  const Robot swapped = load_robot(
      dir.write("swapped.json", same + R"(, "actuators_in_link_masses": {"j2": "MG996R"}})"),
      &catalog);
  CHECK(swapped.joint(0).link.mass == doctest::Approx(0.2 + 0.005).epsilon(1e-15));
  CHECK(swapped.joint(1).link.mass == drawn.joint(1).link.mass);
  const auto mass_matrix = [](const Robot& r) {
    const DynamicsModel model(r);
    DynamicsData data;
    JointMatrix M;
    crba(model, data, JointVector::Zero(2), M);
    return M;
  };
  const JointMatrix dM = mass_matrix(swapped) - mass_matrix(drawn);
  CHECK(dM(0, 0) == doctest::Approx(0.005 * 0.1 * 0.1).epsilon(1e-12));
  CHECK(std::abs(dM(0, 1)) < 1e-15);
  CHECK(std::abs(dM(1, 1)) < 1e-15);
  // One name for every joint: j1's servo sits on the base, so only j2's swap shows.
  const Robot all = load_robot(
      dir.write("all.json", same + R"(, "actuators_in_link_masses": "MG996R"})"), &catalog);
  CHECK(all.joint(0).link.mass == swapped.joint(0).link.mass);
  // A swap it cannot make is refused where it is written.
  check_input_error(
      [&] {
        load_robot(dir.write("bare.json", R"({"schema": "armcap.robot/1", "name": "small",
          "urdf": "arm.urdf", "actuators": {"j1": "MG996R"},
          "actuators_in_link_masses": {"j2": "MG996R"}})"),
                   &catalog);
      },
      "/actuators_in_link_masses/j2", "has no actuator in place of it");
  check_input_error(
      [&] {
        load_robot(dir.write("excluded.json", same + R"(, "link_masses_include_actuators": false,
          "actuators_in_link_masses": "MG996R"})"),
                   &catalog);
      },
      "/actuators_in_link_masses", "is false");
}
