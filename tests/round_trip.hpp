#pragma once
// The round trip of a robot through every format armcap writes (its own JSON, URDF, MJCF): read
// back, the arm must be the same arm. Random arms in origin-and-axis form (origins, axes, a
// base pose, the joint's own armature and friction, catalog servos with BAM's friction, effort
// limits, tool and payload frames, gravity), and the same arms seen through a URDF overlay with
// a joint held (frozen), are compared by forward kinematics, inverse dynamics (τ, M, the
// servo's motor torque) and the exact payload of a motion, to 1e-9. Shared by the doctest
// suite (a fixed set of seeds) and armcap-round-trip (as many seeds as a time budget allows).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "armcap/capacity/payload_methods.hpp"
#include "armcap/core/error.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/model/task.hpp"

namespace armcap::test::round_trip {

inline constexpr double kTolerance = 1e-9;  // relative to each quantity's scale

/// A random small arm in origin-and-axis form, light enough for the catalog's hobby servos.
inline RobotDescription random_arm(std::mt19937& rng, const ActuatorCatalog& catalog) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), symmetric(-1.0, 1.0);
  std::normal_distribution<double> gauss;
  const auto pose = [&](double reach) {
    PoseDescription p;
    p.xyz = Eigen::Vector3d(symmetric(rng), symmetric(rng), symmetric(rng)) * reach;
    p.rpy = Eigen::Vector3d(3.1 * symmetric(rng), 1.5 * symmetric(rng), 3.1 * symmetric(rng));
    return p;
  };
  RobotDescription d;
  d.name = "random arm";
  d.source = "tests/round_trip.hpp";
  if (unit(rng) < 0.3)
    d.gravity = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized() * 9.81;
  if (unit(rng) < 0.7) d.base = pose(0.3);
  if (unit(rng) < 0.5) d.tool = pose(0.05);
  const int joints = 1 + static_cast<int>(unit(rng) * 6.999);
  for (int i = 0; i < joints; ++i) {
    JointDescription j;
    j.name = "j" + std::to_string(i + 1);
    j.type = unit(rng) < 0.15 ? JointType::Prismatic : JointType::Revolute;
    const PoseDescription o = pose(0.08);
    Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<int>(unit(rng) * 2.999));
    if (unit(rng) < 0.5) axis = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    j.origin = JointOrigin{o.xyz, o.rpy, axis};
    j.limits = j.type == JointType::Revolute ? JointLimits{-2.5, 2.0, std::nullopt}
                                             : JointLimits{-0.05, 0.08, std::nullopt};
    if (unit(rng) < 0.4) j.limits.velocity = 1.0 + 5.0 * unit(rng);
    j.link.mass = 0.005 + 0.1 * unit(rng);
    j.link.com = Eigen::Vector3d(symmetric(rng), symmetric(rng), symmetric(rng)) * 0.04;
    const Eigen::Vector3d box(0.01 + 0.05 * unit(rng), 0.01 + 0.05 * unit(rng),
                              0.01 + 0.05 * unit(rng));
    const double m = j.link.mass;
    const Eigen::Vector3d principal(m / 12 * (box.y() * box.y() + box.z() * box.z()),
                                    m / 12 * (box.x() * box.x() + box.z() * box.z()),
                                    m / 12 * (box.x() * box.x() + box.y() * box.y()));
    const Eigen::Matrix3d R = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng))
                                  .normalized()
                                  .toRotationMatrix();
    j.link.inertia = R * principal.asDiagonal() * R.transpose();
    if (unit(rng) < 0.5) j.armature = 1e-4 * unit(rng);
    if (unit(rng) < 0.5) j.friction = {0.05 * unit(rng), 0.02 * unit(rng)};
    // A servo of the catalog on revolute joints (BAM's friction among them), else an effort
    // limit that holds the arm.
    if (j.type == JointType::Revolute && unit(rng) < 0.6) {
      j.actuator = catalog.actuators[static_cast<std::size_t>(
          unit(rng) * (static_cast<double>(catalog.actuators.size()) - 1e-9))];
      j.actuator_inline = true;
    } else {
      j.effort_limit = j.type == JointType::Revolute ? 20.0 + 50.0 * unit(rng) : 200.0;
    }
    d.joints.push_back(std::move(j));
  }
  return d;
}

/// A quintic between two configurations within the limits, 100 samples a segment, with a
/// point payload 2 cm off the last frame.
inline Task random_task(std::mt19937& rng, const Robot& robot) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Task task;
  task.name = "random motion";
  std::vector<double> a, b;
  for (int i = 0; i < robot.dof(); ++i) {
    const JointLimits& l = robot.joint(i).limits;
    a.push_back(l.lower + (l.upper - l.lower) * unit(rng));
    b.push_back(l.lower + (l.upper - l.lower) * unit(rng));
  }
  task.trajectory.waypoints = {a, b};
  task.trajectory.durations = {1.0 + unit(rng)};
  task.trajectory.samples_per_segment = 100;
  task.payload.body.com = Eigen::Vector3d(0.02, 0.0, 0.01);
  return task;
}

inline double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  const double scale = std::max(1.0, std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()));
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

// The payload limits of the task on the robot, as text to compare: the numbers at full
// precision, or the NoAnswer message (which names the joint and the need).
inline std::vector<double> payload_limits(const Robot& robot, const Task& task,
                                          std::string& error) {
  try {
    const PayloadProblem p(robot, task);
    const ExactPayload e = exact_method(p);
    return {e.limits.peak.payload_kg, e.limits.continuous.payload_kg,
            static_cast<double>(e.limits.peak.joint)};
  } catch (const NoAnswerError& e) {
    error = e.what();
    return {};
  } catch (const InputError& e) {  // an arm without torque limits: the same question unasked
    error = e.message();
    return {};
  }
}

inline bool same_number(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= kTolerance * std::max(1.0, std::abs(a));
}

/// What differs between two readings of one arm (empty: nothing), at random states and along a
/// random motion.
inline std::vector<std::string> differences(const Robot& a, const Robot& b, std::mt19937& rng) {
  std::vector<std::string> out;
  const auto differ = [&](const std::string& what, double by) {
    if (!(by <= kTolerance)) {
      std::ostringstream s;
      s << what << " differs by " << by;
      out.push_back(s.str());
    }
  };
  if (a.dof() != b.dof())
    return {"joints: " + std::to_string(a.dof()) + " against " + std::to_string(b.dof())};
  const DynamicsModel ma(a), mb(b);
  DynamicsData da, db;
  std::uniform_real_distribution<double> unit(0.0, 1.0), symmetric(-1.0, 1.0);
  for (int k = 0; k < 4; ++k) {
    JointVector q(a.dof()), qd(a.dof()), qdd(a.dof());
    for (int i = 0; i < a.dof(); ++i) {
      const JointLimits& l = a.joint(i).limits;
      q(i) = l.lower + (l.upper - l.lower) * unit(rng);
      // At rest on one joint in four: the servo's torque at rest is BAM's smallest that holds.
      qd(i) = unit(rng) < 0.25 ? 0.0 : 2.0 * symmetric(rng);
      qdd(i) = 5.0 * symmetric(rng);
    }
    differ("fk", relative_difference(fkine(a, q).matrix(), fkine(b, q).matrix()));
    const JointVector ta = rnea(ma, da, q, qd, qdd), tb = rnea(mb, db, q, qd, qdd);
    differ("tau", relative_difference(ta, tb));
    JointMatrix Ma, Mb;
    crba(ma, da, q, Ma);
    crba(mb, db, q, Mb);
    differ("M", relative_difference(Ma, Mb));
    differ("motor torque",
           relative_difference(motor_torques(ma, qd, qdd, ta), motor_torques(mb, qd, qdd, tb)));
  }
  const Task task = random_task(rng, a);
  std::string error_a, error_b;
  const std::vector<double> pa = payload_limits(a, task, error_a),
                            pb = payload_limits(b, task, error_b);
  if (error_a != error_b) out.push_back("payload: \"" + error_a + "\" against \"" + error_b + "\"");
  for (std::size_t i = 0; i < std::min(pa.size(), pb.size()); ++i)
    if (!same_number(pa[i], pb[i])) {
      std::ostringstream s;
      s.precision(17);
      s << "payload "
        << (i == 0   ? "peak"
            : i == 1 ? "continuous"
                     : "joint")
        << ": " << pa[i] << " against " << pb[i];
      out.push_back(s.str());
    }
  return out;
}

inline std::string write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file.string();
}

/// The robot written in each format into `dir` and read back (with `catalog` for the servos a
/// robot file names), compared with itself; each difference prefixed with the format.
inline std::vector<std::string> failures(const Robot& robot, const std::filesystem::path& dir,
                                         std::mt19937& rng,
                                         const ActuatorCatalog* catalog = nullptr) {
  std::vector<std::string> out;
  const std::vector<std::pair<std::string, std::function<std::string()>>> formats = {
      {"json", [&] { return write(dir / "arm.json", json_text(robot_to_json(robot), 2)); }},
      {"urdf", [&] { return write(dir / "arm.urdf", robot_to_urdf(robot)); }},
      {"mjcf", [&] { return write(dir / "arm.xml", robot_to_mjcf(robot)); }},
  };
  for (const auto& [format, file] : formats) {
    try {
      const Robot reread = load_robot(file(), catalog);
      for (const std::string& d : differences(robot, reread, rng)) out.push_back(format + ": " + d);
    } catch (const std::exception& e) {
      out.push_back(format + ": not read back: " + e.what());
    }
  }
  return out;
}

/// The random arm seen as a URDF overlay that holds one of its joints at a value (a frozen
/// joint, whose body rides on the link before it): that robot, the overlay's, is the one whose
/// round trip is then checked. Arms of fewer than two joints are returned as they are.
inline Robot with_frozen_joint(const Robot& robot, const std::filesystem::path& dir,
                               std::mt19937& rng) {
  if (robot.dof() < 2) return robot;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int held = static_cast<int>(unit(rng) * (robot.dof() - 1e-9));
  const JointLimits& l = robot.joint(held).limits;
  const std::string urdf = write(dir / "frozen.urdf", robot_to_urdf(robot));
  nlohmann::json overlay = urdf_overlay_json(robot);
  overlay["name"] = robot.name() + ", joint held";
  overlay["urdf"] = std::filesystem::path(urdf).filename().string();
  overlay["frozen"] = {{robot.joint(held).name, l.lower + (l.upper - l.lower) * unit(rng)}};
  for (const char* per_joint : {"actuators", "armature"})
    if (overlay.contains(per_joint)) overlay[per_joint].erase(robot.joint(held).name);
  return load_robot(write(dir / "frozen.json", json_text(overlay, 2)));
}

}  // namespace armcap::test::round_trip
