// MJCF robots: compiled by MuJoCo, read into armcap's chain, and written back out. The
// agreement with MuJoCo's own dynamics on whole arms is armcap-mujoco-check's (ctest); here,
// closed forms and what the file says.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "armcap/core/units.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/robot_file.hpp"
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

Robot mjcf_robot(const ScratchDir& dir, const std::string& text, const UrdfChain& chain = {}) {
  return load_robot(dir.write("arm.xml", text), nullptr, nullptr, chain);
}

}  // namespace

TEST_CASE("a two-link planar arm in MJCF has the textbook torques") {
  // Spong, Hutchinson, Vidyasagar, Robot Modeling and Control, section 7.4.1: links along x,
  // joints about z, gravity along -y; lc the joint-to-center distances, I the moments about z.
  const double l1 = 0.3, lc1 = 0.12, lc2 = 0.1, m1 = 1.2, m2 = 0.7, I1 = 0.011, I2 = 0.006;
  const double g = 9.81;
  ScratchDir dir;
  const Robot r = mjcf_robot(dir, R"(<mujoco model="planar">
  <compiler angle="radian"/>
  <option gravity="0 -9.81 0"/>
  <worldbody>
    <body name="link1">
      <joint name="j1" axis="0 0 1" limited="false"/>
      <inertial pos="0.12 0 0" mass="1.2" diaginertia="0.0055 0.0055 0.011"/>
      <body name="link2" pos="0.3 0 0">
        <joint name="j2" axis="0 0 1" limited="false"/>
        <inertial pos="0.1 0 0" mass="0.7" diaginertia="0.003 0.003 0.006"/>
      </body>
    </body>
  </worldbody>
</mujoco>)");
  REQUIRE(r.dof() == 2);
  CHECK(r.joint(0).limits.continuous);
  const DynamicsModel model(r);
  DynamicsData data;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int s = 0; s < 20; ++s) {
    JointVector q(2), qd(2), qdd(2);
    q << u(rng), u(rng);
    qd << u(rng), u(rng);
    qdd << u(rng), u(rng);
    const double c2 = std::cos(q(1)), h = -m2 * l1 * lc2 * std::sin(q(1));
    const double d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
    const double d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2, d22 = m2 * lc2 * lc2 + I2;
    const double g1 =
        (m1 * lc1 + m2 * l1) * g * std::cos(q(0)) + m2 * lc2 * g * std::cos(q(0) + q(1));
    const double g2 = m2 * lc2 * g * std::cos(q(0) + q(1));
    const JointVector tau = rnea(model, data, q, qd, qdd);
    CHECK(tau(0) == doctest::Approx(d11 * qdd(0) + d12 * qdd(1) + 2 * h * qd(0) * qd(1) +
                                    h * qd(1) * qd(1) + g1)
                        .epsilon(1e-12));
    CHECK(tau(1) ==
          doctest::Approx(d12 * qdd(0) + d22 * qdd(1) - h * qd(0) * qd(0) + g2).epsilon(1e-12));
  }
}

TEST_CASE(
    "armcap's joint value is MuJoCo's qpos: a reference position and several joints in a body") {
  ScratchDir dir;
  // Body b turns about z through the world origin, then about y through its point (0.5, 0, 0),
  // in that order (MuJoCo applies a body's joints in turn about their anchors); j1's ref="90"
  // (degrees) is where the body is drawn.
  const Robot r = mjcf_robot(dir, R"(<mujoco model="anchors">
  <worldbody>
    <body name="b">
      <inertial pos="0.5 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j1" axis="0 0 1" ref="90" limited="false"/>
      <joint name="j2" axis="0 1 0" pos="0.5 0 0" range="-90 90" limited="true"/>
      <site name="tip" pos="1 0 0"/>
    </body>
  </worldbody>
</mujoco>)",
                             {"tip", "", {}});
  REQUIRE(r.dof() == 2);
  CHECK(r.joint(1).limits.lower == doctest::Approx(-kPi / 2).epsilon(1e-15));
  const Eigen::Vector3d anchor(0.5, 0, 0), site(1, 0, 0);
  for (const auto& [q1, q2] :
       {std::pair{kPi / 2, 0.0}, std::pair{0.0, 0.0}, std::pair{0.4, -0.7}, std::pair{2.0, 1.1}}) {
    JointVector q(2);
    q << q1, q2;
    // The body's rotation about z is q1 − ref: at q1 = ref the site is where the file draws it.
    const Eigen::Vector3d expected =
        Eigen::AngleAxisd(q1 - kPi / 2, Eigen::Vector3d::UnitZ()) *
        (anchor + Eigen::AngleAxisd(q2, Eigen::Vector3d::UnitY()) * (site - anchor));
    CHECK((fkine(r, q).translation() - expected).norm() < 1e-14);
  }
}

TEST_CASE("what MJCF adds is read: armature, damping, frictionloss, gear and ranges, gravity") {
  const Robot r = load_robot(test::source_path("tests/data/awkward_arm.xml"), nullptr, nullptr,
                             {"pinch", "", {}});
  // Numbers from tests/data/awkward_arm.xml (angles in degrees there).
  REQUIRE(r.dof() == 6);
  CHECK(r.joint(0).name == "yaw");
  CHECK(r.joint(0).limits.continuous);
  CHECK(r.joint(2).limits.lower == doctest::Approx(-kPi / 2).epsilon(1e-15));
  CHECK(r.joint(2).limits.upper == doctest::Approx(2 * kPi / 3).epsilon(1e-15));
  CHECK(r.joint(0).armature == 0.003);
  CHECK(r.joint(4).armature == 0.05);  // the slide's own
  CHECK(r.joint(4).type == JointType::Prismatic);
  CHECK(r.joint(1).friction.viscous == 0.02);
  CHECK(r.joint(1).friction.coulomb == 0.01);
  CHECK(r.gravity() == Eigen::Vector3d(0.5, -0.3, -9.7));
  // yaw: a motor, gear 50 times the smaller end of its control range 0.08; pitch: a position
  // servo's force range, the smaller end 4; roll: gear 2 times 1.5; elbow: no actuator.
  CHECK(*r.joint(0).effort_limit == doctest::Approx(4.0).epsilon(1e-15));
  CHECK(r.joint(0).effort_source == "mjcf ctrlrange");
  CHECK(*r.joint(1).effort_limit == 4.0);
  CHECK(r.joint(1).effort_source == "mjcf forcerange");
  CHECK(*r.joint(2).effort_limit == 3.0);
  CHECK_FALSE(r.joint(3).effort_limit);
  Task task;
  task.check_joints = {1, 2, 3};
  const TorqueLimits limits(r, task);
  CHECK(limits.source(1) == "mjcf forcerange");
  // The armature's torque is armature · q̈ on its own joint.
  const DynamicsModel model(r);
  DynamicsData data;
  DynamicsTerms rigid;
  rigid.rotor_inertia = false;
  const JointVector q = JointVector::Constant(6, 0.02), qd = JointVector::Zero(6);
  JointVector qdd = JointVector::Zero(6);
  qdd(4) = 2.0;
  const JointVector extra =
      rnea(model, data, q, qd, qdd) - rnea(model, data, q, qd, qdd, nullptr, rigid);
  CHECK(extra(4) == doctest::Approx(0.05 * 2.0).epsilon(1e-12));
  CHECK(std::abs(extra(0)) < 1e-15);
}

TEST_CASE("an MJCF base is placed where MuJoCo's world has it, gravity staying MuJoCo's") {
  const std::string file = test::source_path("tests/data/awkward_arm.xml");
  const Robot world = load_robot(file, nullptr, nullptr, {"pinch", "", {}});
  const Robot based = load_robot(file, nullptr, nullptr, {"pinch", "pedestal", {}});
  // The pedestal at (0.1, -0.2, 0.05) turned 30° about z (euler, eulerseq zyx).
  CHECK((pose_transform(based.description().base).translation() - Eigen::Vector3d(0.1, -0.2, 0.05))
            .norm() < 1e-15);
  const Eigen::Matrix3d R = pose_transform(based.description().base).linear();
  CHECK((R - Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix())
            .cwiseAbs()
            .maxCoeff() < 1e-15);
  CHECK(largest_difference(torques(world), torques(based)) < 1e-12);
  const JointVector q = JointVector::Constant(6, 0.03);
  CHECK((fkine(world, q).matrix() - fkine(based, q).matrix()).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("Menagerie's SO-ARM100 loads without its meshes, and validate says what was left out") {
  const std::string file = test::source_path("robots/mjcf/so_arm100.xml");
  REQUIRE_FALSE(std::filesystem::exists(test::source_path("robots/mjcf/assets")));
  const Robot r = load_robot(file, nullptr, nullptr, {"Fixed_Jaw", "", {}});
  CHECK(r.dof() == 5);
  const auto& notes = r.description().notes;
  const auto says = [&](const std::string& text) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const std::string& n) { return n.find(text) != std::string::npos; });
  };
  CHECK(says("not read: 18 mesh files"));
  CHECK(says("position dampratio, position inheritrange"));
  // Menagerie's values: armature 0.1, frictionloss 0.1 and forcerange ±3.5 on every joint.
  for (int i = 0; i < r.dof(); ++i) {
    CHECK(r.joint(i).armature == 0.1);
    CHECK(r.joint(i).friction.coulomb == 0.1);
    CHECK(*r.joint(i).effort_limit == 3.5);
  }
  // The masses of the five moving bodies and the moving jaw, which rides on the last.
  double mass = 0.0;
  for (int i = 0; i < r.dof(); ++i) mass += r.joint(i).link.mass;
  CHECK(mass == doctest::Approx(0.119226 + 0.162409 + 0.147968 + 0.0661321 + 0.0929859 + 0.0202444)
                    .epsilon(1e-14));
}

TEST_CASE("meshes without names, named after their files by MuJoCo, load however many there are") {
  // Menagerie's usual style (<mesh file="link1.obj"/>): each nameless mesh loses its file and
  // gains vertices and a name at one offset, which must not overlap however the edits are sorted
  // (from 8 meshes on, 16 edits, std::sort stopped keeping them apart).
  ScratchDir dir;
  for (const int meshes : {1, 7, 8, 9, 40, 300}) {
    CAPTURE(meshes);
    std::string text = "<mujoco model=\"meshes\"><asset>\n";
    for (int i = 0; i < meshes; ++i) text += "<mesh file=\"part" + std::to_string(i) + ".stl\"/>\n";
    text +=
        "</asset><worldbody><body name=\"b\"><joint name=\"j\" axis=\"0 0 1\"/>"
        "<inertial pos=\"0.1 0 0\" mass=\"2\" diaginertia=\"0.01 0.01 0.01\"/>";
    // Every mesh is used by name, as a geom that gives no mass (the body's inertial is given).
    for (int i = 0; i < meshes; ++i)
      text += "<geom type=\"mesh\" mesh=\"part" + std::to_string(i) + "\" mass=\"0\"/>";
    text += "</body></worldbody></mujoco>";
    const Robot r = mjcf_robot(dir, text);
    REQUIRE(r.dof() == 1);
    CHECK(r.joint(0).link.mass == 2.0);
  }
}

TEST_CASE("an overlay gives the MJCF arm its servos, which replace the file's servo model") {
  const Robot r = load_robot(test::source_path("robots/so_arm100.json"));
  REQUIRE(r.dof() == 5);
  for (int i = 0; i < r.dof(); ++i) {
    REQUIRE(r.joint(i).actuator);
    CHECK(r.joint(i).actuator->name == "STS3215-C001");
    // BAM's identified armature in place of Menagerie's 0.1, BAM's friction in place of its
    // frictionloss (kept in the description, not applied).
    CHECK(joint_armature(&*r.joint(i).actuator, r.joint(i).armature) ==
          doctest::Approx(0.02840336348682085).epsilon(1e-15));
    CHECK(r.joint(i).friction.coulomb == 0.1);
    const Friction applied = joint_friction(&*r.joint(i).actuator, r.joint(i).friction);
    CHECK(applied.coulomb == 0.0);
    CHECK(applied.viscous == 0.0);
  }
  const auto& notes = r.description().notes;
  CHECK(std::count_if(notes.begin(), notes.end(), [](const std::string& n) {
          return n.find(
                     "the file's friction (0.1000 N·m Coulomb) gives way to STS3215-C001's "
                     "gearbox friction (BAM)") != std::string::npos;
        }) == 5);
}

TEST_CASE("robots written as MJCF and read back are the same robots, servos included") {
  // Every bundled arm but the PUMA 560, whose published link 1 MuJoCo only takes balanced.
  for (const char* name : {"sainsmart_s5", "ipn_anthropomorphic_4dof", "open_manipulator_x",
                           "so101", "so101_12v", "so_arm100", "sts3215_bench"}) {
    const std::string arm = name;
    CAPTURE(arm);
    ScratchDir dir;
    const Robot original = load_robot(test::source_path("robots/" + std::string(name) + ".json"));
    const std::string mjcf = robot_to_mjcf(original);
    const Robot reread = load_robot(dir.write("arm.xml", mjcf));
    armcap::test::check_same_arm(original, reread);
    for (int i = 0; i < original.dof(); ++i) {
      const JointDescription& j = original.joint(i);
      REQUIRE(reread.joint(i).actuator.has_value() == j.actuator.has_value());
      if (!j.actuator) continue;
      CHECK(reread.joint(i).actuator->name == j.actuator->name);
      CHECK(reread.joint(i).actuator->friction.has_value() == j.actuator->friction.has_value());
    }
    CHECK(reread.description().claims.size() == original.description().claims.size());
    // MuJoCo reads the same arm without the overlay: the servos as motors bounded by their
    // stall torques, and the tool at the site "tool".
    const std::string bare = mjcf.substr(0, mjcf.find("<!-- armcap overlay")) +
                             mjcf.substr(mjcf.find("-->", mjcf.find("<!-- armcap overlay")) + 3);
    const Robot motors =
        load_robot(dir.write("bare.xml", bare), nullptr, nullptr, {"tool", "", {}});
    armcap::test::check_same_arm(original, motors);
    for (int i = 0; i < original.dof(); ++i)
      if (original.joint(i).actuator)
        CHECK(*motors.joint(i).effort_limit == original.joint(i).actuator->stall_torque);
  }
}

TEST_CASE("an .xml file with a <robot> root is read as a URDF") {
  ScratchDir dir;
  const std::string urdf = test::read_file(test::source_path("robots/urdf/so101_new_calib.urdf"));
  const Robot as_xml =
      load_robot(dir.write("so101.xml", urdf), nullptr, nullptr, {"gripper_frame_link", "", {}});
  const Robot as_urdf = load_robot(test::source_path("robots/urdf/so101_new_calib.urdf"), nullptr,
                                   nullptr, {"gripper_frame_link", "", {}});
  CHECK(largest_difference(torques(as_xml), torques(as_urdf)) == 0.0);
}

TEST_CASE("included files are MuJoCo's: their defaults apply, and an error inside names the file") {
  ScratchDir dir;
  std::filesystem::create_directory(dir.path("parts"));
  dir.write("parts/defaults.xml", R"(<mujoco>
  <default><joint damping="0.25" armature="0.002"/></default>
</mujoco>)");
  const std::string arm = R"(<mujoco model="included">
  <include file="parts/defaults.xml"/>
  <worldbody>
    <body name="a">
      <joint name="j" axis="0 0 1" range="-1 1"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
  </worldbody>
</mujoco>)";
  const Robot r = mjcf_robot(dir, arm);
  CHECK(r.joint(0).friction.viscous == 0.25);
  CHECK(r.joint(0).armature == 0.002);
  dir.write("parts/defaults.xml", R"(<mujoco>
  <default><joint dampnig="0.25"/></default>
</mujoco>)");
  check_input_error([&] { mjcf_robot(dir, arm); }, "",
                    "MuJoCo does not compile it: XML Error: Schema violation: unrecognized "
                    "attribute: 'dampnig'");
}

TEST_CASE("a joint's spring is a warning with its stiffness; nothing is written beside the file") {
  ScratchDir dir;
  const std::string file = dir.write("sprung.xml", R"(<mujoco model="sprung">
  <worldbody>
    <body name="a">
      <joint name="j" axis="0 0 1" range="-1 1" stiffness="2"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
  </worldbody>
</mujoco>)");
  Warnings warnings;
  load_robot(file, nullptr, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("joint j: stiffness 2.0000 N·m/rad is a spring armcap does not model") !=
        std::string::npos);
  // MuJoCo's own log (MUJOCO_LOG.TXT) and armcap's edited text stay in memory.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path("")))
    ++entries;
  CHECK(entries == 1);
}

TEST_CASE("what would make MuJoCo's model large for nothing is refused or dropped") {
  ScratchDir dir;
  const std::string arm = R"(<body name="a">
      <joint name="j" axis="0 0 1" range="-1 1"/>
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>)";
  // More elements than an arm has, by far.
  std::string many = "<mujoco model=\"many\"><worldbody>" + arm;
  for (int i = 0; i < 50000; ++i) many += "<site/>";
  many += "</worldbody></mujoco>";
  check_input_error([&] { mjcf_robot(dir, many); }, "", "more than 50000 elements");
  check_input_error(
      [&] {
        mjcf_robot(dir, "<mujoco><worldbody>" + arm +
                            "<composite type=\"grid\" count=\"1000 1000 1\" spacing=\"0.01\">"
                            "<geom size=\"0.001\"/></composite></worldbody></mujoco>");
      },
      "line 4, column 12, <composite>", "armcap reads no composite objects");
  // A texture of any size becomes a 2×2 one, and <size>'s buffers size themselves: the file
  // loads at once.
  const Robot r =
      mjcf_robot(dir,
                 "<mujoco><size nstack=\"2000000000\" nuser_body=\"100000000\"/><asset><texture "
                 "name=\"t\" type=\"2d\" builtin=\"checker\" width=\"100000\" height=\"100000\"/>"
                 "</asset><worldbody>" +
                     arm + "</worldbody></mujoco>");
  CHECK(r.dof() == 1);
}

TEST_CASE("two included files of one name are refused: MuJoCo's file system keeps names only") {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path("a"));
  std::filesystem::create_directories(dir.path("b"));
  dir.write("a/part.xml", "<mujoco/>");
  dir.write("b/part.xml", "<mujoco/>");
  check_input_error(
      [&] {
        mjcf_robot(dir,
                   "<mujoco>\n<include file=\"a/part.xml\"/>\n<include file=\"b/part.xml\"/>\n"
                   "</mujoco>");
      },
      "line 3, column 1, <include>", "a file of the same name, which MuJoCo cannot tell apart");
}

TEST_CASE(
    "MJCF numbers are held to the ranges JSON and URDF numbers are, where the user wrote them") {
  ScratchDir dir;
  // One body and its joint; `body`, `inertial` and `joint` are their attributes.
  const auto arm = [&](const std::string& body, const std::string& inertial,
                       const std::string& joint, const std::string& compiler = "") {
    return mjcf_robot(dir, "<mujoco model=\"m\">" + compiler + "<worldbody>\n<body name=\"b\" " +
                               body + ">\n<inertial " + inertial + "/>\n<joint " + joint +
                               "/>\n</body></worldbody></mujoco>");
  };
  const std::string inertial = "pos=\"0.1 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"";
  const std::string joint = "name=\"j\" axis=\"0 0 1\"";
  CHECK(arm("", inertial, joint).dof() == 1);
  const std::string body_place = "line 2, column 1, <body name=\"b\">";
  const std::string joint_place = "line 4, column 1, <joint name=\"j\">";
  check_input_error(
      [&] { arm("", "pos=\"0.1 0 0\" mass=\"1e5\" diaginertia=\"0.01 0.01 0.01\"", joint); },
      body_place + ", mass", "100000 kg is outside the accepted range of a mass: up to 10000 kg");
  check_input_error(
      [&] { arm("", "pos=\"0.1 0 0\" mass=\"1e308\" diaginertia=\"0.01 0.01 0.01\"", joint); },
      body_place + ", mass", "1e+308 kg is outside the accepted range");
  check_input_error([&] { arm("pos=\"0 0 1e308\"", inertial, joint); }, body_place + ", pos",
                    "1e+308 m is outside the accepted range of a length");
  check_input_error([&] { arm("", inertial, joint + " damping=\"-1\""); },
                    joint_place + ", damping", "must be non-negative, got -1");
  check_input_error([&] { arm("", inertial, joint + " damping=\"nan\""); },
                    joint_place + ", damping", "must be a finite number, got nan");
  check_input_error([&] { arm("", inertial, joint + " frictionloss=\"1e9\""); },
                    joint_place + ", frictionloss", "outside the accepted range of a torque");
  check_input_error([&] { arm("", inertial, joint + " armature=\"-0.1\""); },
                    joint_place + ", armature", "must be non-negative");
  // The compiler's bound on masses reaches every body the file leaves lighter.
  check_input_error([&] { arm("", inertial, joint, "<compiler boundmass=\"1e308\"/>"); },
                    body_place + ", mass", "outside the accepted range of a mass");
  // A tab in a name: the element is found by the name MuJoCo compiled.
  check_input_error([&] { arm("", inertial, "name=\"a&#9;b\" axis=\"0 0 1\""); },
                    "<joint name=\"a\\x09b\">, name", "without control characters");
}

TEST_CASE("a tendon's dry friction on chain joints is warned about, not taken silently") {
  ScratchDir dir;
  const std::string body = R"(<inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>)";
  const std::string file = dir.write(
      "arm.xml", "<mujoco><worldbody><body name=\"a\"><joint name=\"j1\" axis=\"0 0 1\"/>" + body +
                     "<body name=\"b\" pos=\"0.2 0 0\"><joint name=\"j2\" "
                     "axis=\"0 0 1\"/>" +
                     body +
                     "</body></body></worldbody><tendon><fixed name=\"coupler\" "
                     "frictionloss=\"0.3\"><joint joint=\"j1\" coef=\"1\"/><joint "
                     "joint=\"j2\" coef=\"-1\"/></fixed></tendon></mujoco>");
  std::vector<std::string> warnings;
  const Robot r = load_robot(file, nullptr, &warnings);
  CHECK(r.dof() == 2);
  CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
          return w.find("tendon coupler: its frictionloss 0.3000 resists the chain's joints") !=
                 std::string::npos;
        }) == 1);
}
