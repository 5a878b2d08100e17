#include "armcap/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap {

namespace {

constexpr double kStructureTolerance = 1e-12;

bool is_zero(double x) {
  return std::abs(x) < kStructureTolerance;
}

// The arm reduced to its vertical plane, found from the joint axes and origins at q = 0 (so
// neither the file's form nor its convention matters). The waist (joint 1) turns about a
// vertical axis through (cx, cy) and turns the plane with it; joints 2, 3 (and a pitching
// joint 4) turn about axes normal to the plane. In the plane, u is horizontal (pointing to the
// tool's side at q = 0) and v is the world z: a point's angle grows with `turn[k] · q_k` for
// each joint k that moves it, from its value at q = 0.
struct PlanarArm {
  double cx, cy;                 // the waist axis
  double waist_turn;             // +1 when joint 1 turns the plane counterclockwise seen from above
  double azimuth0;               // the direction of u at q = 0
  double su, sv;                 // the shoulder axis in the plane
  double L2, angle2;             // shoulder -> elbow: length and angle at q = 0
  double L3, angle3;             // elbow -> wrist point (the tool point without a pitching wrist)
  std::array<double, 4> turn{};  // in-plane sense of joints 2, 3, 4 (index 1..3)
  bool pitching_wrist = false;   // joint 4 moves the point in the plane
  double L4 = 0.0, angle4 = 0.0;  // wrist -> tool point
  bool free_wrist = false;        // a fourth joint that does not move the point
};

struct Axis {
  Eigen::Vector3d direction, point;
};

std::optional<PlanarArm> planar_arm(const Robot& robot) {
  const int n = robot.dof();
  if (n < 3 || n > 4) return std::nullopt;
  for (int i = 0; i < n; ++i)
    if (robot.joint(i).type != JointType::Revolute) return std::nullopt;
  std::vector<Axis> axes;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const JointPlacement& p = robot.placement(i);
    const Eigen::Isometry3d frame = p.before_is_identity ? t : t * p.before;
    axes.push_back({frame.linear().col(2), frame.translation()});
    append_link(robot, i, 0.0, t);
  }
  const Eigen::Vector3d tool = (t * robot.tool()).translation();
  const double scale = std::max(1.0, tool.norm());
  const auto small = [&](double x) { return std::abs(x) < kStructureTolerance * scale; };
  const auto parallel = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.cross(b).norm() < kStructureTolerance;
  };
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (!parallel(axes[0].direction, z)) return std::nullopt;  // the waist turns about the vertical
  Eigen::Vector3d normal = axes[1].direction;
  if (!is_zero(normal.z()) || !parallel(axes[2].direction, normal)) return std::nullopt;
  PlanarArm arm{};
  arm.cx = axes[0].point.x();
  arm.cy = axes[0].point.y();
  const Eigen::Vector3d centre(arm.cx, arm.cy, 0.0);
  Eigen::Vector3d u = z.cross(normal);
  if ((tool - centre).dot(u) < 0.0) {
    normal = -normal;
    u = -u;
  }
  arm.waist_turn = axes[0].direction.z() > 0 ? 1.0 : -1.0;
  arm.azimuth0 = std::atan2(u.y(), u.x());
  // A point's place in the plane; nullopt when it lies off the plane through the waist axis.
  const auto in_plane = [&](const Eigen::Vector3d& x,
                            bool project) -> std::optional<Eigen::Vector2d> {
    const double off = normal.dot(x - centre);
    if (!project && !small(off)) return std::nullopt;
    return Eigen::Vector2d(u.dot(x - centre), x.z());
  };
  if (!in_plane(tool, false)) return std::nullopt;
  const Eigen::Vector2d S = *in_plane(axes[1].point, true), E = *in_plane(axes[2].point, true);
  Eigen::Vector2d wrist = *in_plane(tool, false);
  for (int k = 1; k < n; ++k)
    arm.turn[static_cast<std::size_t>(k)] =
        axes[static_cast<std::size_t>(k)].direction.dot(normal) > 0 ? 1.0 : -1.0;
  if (n == 4) {
    const Axis& a4 = axes[3];
    if (a4.direction.cross(tool - a4.point).norm() < kStructureTolerance * scale) {
      arm.free_wrist = true;  // the tool point lies on joint 4's axis: a roll
    } else if (parallel(a4.direction, normal)) {
      const Eigen::Vector2d W = *in_plane(a4.point, true);
      const Eigen::Vector2d last = wrist - W;
      arm.pitching_wrist = true;
      arm.L4 = last.norm();
      arm.angle4 = std::atan2(last.y(), last.x());
      wrist = W;
    } else {
      return std::nullopt;
    }
  }
  const Eigen::Vector2d upper = E - S, fore = wrist - E;
  arm.su = S.x();
  arm.sv = S.y();
  arm.L2 = upper.norm();
  arm.angle2 = std::atan2(upper.y(), upper.x());
  arm.L3 = fore.norm();
  arm.angle3 = std::atan2(fore.y(), fore.x());
  if (small(arm.L2) || small(arm.L3)) return std::nullopt;
  return arm;
}

// The representative of a revolute angle inside [lower, upper] when one exists, else in (-π, π].
double wrap_into_limits(double q, const JointLimits& limits) {
  double w = std::remainder(q, 2 * kPi);
  for (const double candidate : {w, w + 2 * kPi, w - 2 * kPi})
    if (candidate >= limits.lower - 1e-12 && candidate <= limits.upper + 1e-12) return candidate;
  return w;
}

bool inside_limits(const Robot& robot, const JointVector& q) {
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& l = robot.joint(i).limits;
    if (q(i) < l.lower - 1e-9 || q(i) > l.upper + 1e-9) return false;
  }
  return true;
}

// Shortest distance from planar point w to the annulus the two links reach.
double annulus_miss(double distance, double L2, double L3) {
  if (distance > L2 + L3) return distance - (L2 + L3);
  if (distance < std::abs(L2 - L3)) return std::abs(L2 - L3) - distance;
  return 0.0;
}

std::string format_point(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return out.str();
}

void add_solution(IkResult& result, const Robot& robot, const Eigen::Vector3d& target,
                  JointVector q, std::string branch,
                  const std::optional<Eigen::Matrix3d>& orientation = std::nullopt) {
  for (int i = 0; i < robot.dof(); ++i)
    if (robot.joint(i).type == JointType::Revolute)
      q(i) = wrap_into_limits(q(i), robot.joint(i).limits);
  for (const auto& s : result.solutions)
    if ((s.q - q).cwiseAbs().maxCoeff() < 1e-9) return;
  const Eigen::Isometry3d t = fkine(robot, q);
  const double residual = (t.translation() - target).norm();
  const double turned =
      orientation ? Eigen::AngleAxisd(*orientation * t.linear().transpose()).angle() : 0.0;
  result.solutions.push_back({q, residual, inside_limits(robot, q), std::move(branch), turned});
}

// Seed 001 eqs. (10)-(21), generalized: waist angle from the target's azimuth about the waist
// axis, then the law of cosines in the arm's plane for the elbow, both signs, and the shoulder
// from the two angles α and β.
IkResult closed_form(const Robot& robot, const PlanarArm& arm, const Eigen::Vector3d& target,
                     const IkOptions& options) {
  IkResult result;
  result.method = arm.pitching_wrist ? "closed-form (waist, shoulder, elbow; wrist pitch given)"
                                     : "closed-form (waist, shoulder, elbow)";
  const int n = robot.dof();
  JointVector current = options.current.value_or(JointVector::Zero(n));
  const double dx = target.x() - arm.cx, dy = target.y() - arm.cy;
  const double r = std::hypot(dx, dy);
  const double scale = std::max({1.0, arm.L2 + arm.L3 + arm.L4});
  struct Waist {
    double q1;
    double u;
    const char* label;
  };
  std::vector<Waist> waists;
  if (r < 1e-12 * scale) {
    // On the waist axis every waist angle reaches the point (seed 001, after eq. 8).
    waists.push_back({current(0), 0.0, "on the base axis"});
    result.notes.push_back(
        "the target is on the base axis: any waist angle reaches it; joint 1 kept at " +
        std::to_string(current(0)) + " rad");
  } else {
    const double phi = std::atan2(dy, dx) - arm.azimuth0;
    waists.push_back({arm.waist_turn * phi, r, "waist front"});
    waists.push_back({arm.waist_turn * (phi + kPi), -r, "waist turned by pi"});
  }
  if (arm.free_wrist)
    result.notes.push_back("joint " + std::to_string(n) +
                           " does not move the tool point; kept at " +
                           std::to_string(current(n - 1)) + " rad");
  const double s2 = arm.turn[1], s3 = arm.turn[2], s4 = arm.turn[3];
  double miss = std::numeric_limits<double>::infinity();
  for (const Waist& w : waists) {
    double wu = w.u - arm.su;
    double wv = target.z() - arm.sv;
    if (arm.pitching_wrist) {
      wu -= arm.L4 * std::cos(*options.wrist_pitch);
      wv -= arm.L4 * std::sin(*options.wrist_pitch);
    }
    const double distance = std::hypot(wu, wv);
    const double gap = annulus_miss(distance, arm.L2, arm.L3);
    miss = std::min(miss, gap);
    if (gap > 1e-12 * scale) continue;
    const double D = std::clamp(
        (distance * distance - arm.L2 * arm.L2 - arm.L3 * arm.L3) / (2 * arm.L2 * arm.L3), -1.0,
        1.0);
    const double gamma = std::acos(D);  // angle of the forearm relative to the upper arm
    for (const double g : {gamma, -gamma}) {
      // In-plane angles of the upper arm and the forearm.
      const double A2 =
          std::atan2(wv, wu) - std::atan2(arm.L3 * std::sin(g), arm.L2 + arm.L3 * std::cos(g));
      const double A3 = A2 + g;
      JointVector q = current;
      q(0) = w.q1;
      q(1) = s2 * (A2 - arm.angle2);
      q(2) = s3 * ((A3 - arm.angle3) - (A2 - arm.angle2));
      if (arm.pitching_wrist) q(3) = s4 * ((*options.wrist_pitch - arm.angle4) - (A3 - arm.angle3));
      // Elbow above or below the line from the shoulder to the wrist point.
      const double eu = arm.L2 * std::cos(A2), ev = arm.L2 * std::sin(A2);
      const double cross = wu * ev - wv * eu;
      const std::string elbow = std::abs(wu) < 1e-12 * scale ? (g >= 0 ? "elbow +" : "elbow -")
                                : cross * wu > 0             ? "elbow up"
                                                             : "elbow down";
      add_solution(result, robot, target, q, elbow + ", " + w.label);
      if (gamma == 0.0) break;
    }
  }
  if (result.solutions.empty()) {
    std::ostringstream out;
    out << "target " << format_point(target) << " is out of reach: it misses the reachable set by "
        << miss << " m";
    throw NoAnswerError(out.str());
  }
  return result;
}

JointVector clamp_to_limits(const Robot& robot, JointVector q) {
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = std::clamp(q(i), robot.joint(i).limits.lower, robot.joint(i).limits.upper);
  return q;
}

// The error a step must remove: the position's, and for a full pose the rotation vector of
// R_target·Rᵀ (world frame), the angular rows of the geometric Jacobian's velocity.
Eigen::VectorXd pose_error(const Robot& robot, const JointVector& q, const Eigen::Vector3d& target,
                           const std::optional<Eigen::Matrix3d>& orientation) {
  const Eigen::Isometry3d t = fkine(robot, q);
  Eigen::VectorXd e(orientation ? 6 : 3);
  e.head<3>() = target - t.translation();
  if (orientation) {
    const Eigen::AngleAxisd rotation(*orientation * t.linear().transpose());
    e.tail<3>() = rotation.angle() * rotation.axis();
  }
  return e;
}

// Damped least squares with Marquardt's adaptive λ, projected onto the joint limits.
IkResult levenberg_marquardt(const Robot& robot, const Eigen::Vector3d& target,
                             const IkOptions& options) {
  IkResult result;
  const bool full = options.orientation.has_value();
  result.method = full ? "levenberg-marquardt (position and orientation, joint limits honoured)"
                       : "levenberg-marquardt (position only, joint limits honoured)";
  const int n = robot.dof();
  const int rows = full ? 6 : 3;
  std::vector<JointVector> seeds;
  if (options.current) seeds.push_back(clamp_to_limits(robot, *options.current));
  seeds.push_back(clamp_to_limits(robot, JointVector::Zero(n)));
  std::mt19937 rng(options.random_seed);
  while (static_cast<int>(seeds.size()) < options.seeds) {
    JointVector q(n);
    for (int i = 0; i < n; ++i)
      q(i) = std::uniform_real_distribution<double>(robot.joint(i).limits.lower,
                                                    robot.joint(i).limits.upper)(rng);
    seeds.push_back(q);
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_error;  // the closest pose's error: position (m), then rotation (rad)
  for (const JointVector& seed : seeds) {
    JointVector q = seed;
    Eigen::VectorXd error = pose_error(robot, q, target, options.orientation);
    double lambda = 1e-3;
    for (int it = 0; it < options.max_iterations && error.norm() > options.tolerance; ++it) {
      const Eigen::MatrixXd J = jacob0(robot, q).topRows(rows);
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::VectorXd step = (JtJ + lambda * (JtJ.diagonal().asDiagonal().toDenseMatrix() +
                                                    Eigen::MatrixXd::Identity(n, n)))
                                       .ldlt()
                                       .solve(J.transpose() * error);
      const JointVector trial = clamp_to_limits(robot, q + step);
      const Eigen::VectorXd trial_error = pose_error(robot, trial, target, options.orientation);
      if (trial_error.norm() < error.norm()) {
        q = trial;
        error = trial_error;
        lambda = std::max(lambda / 3, 1e-12);
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
    if (error.norm() < best) {
      best = error.norm();
      best_error = error;
    }
    if (error.norm() <= options.tolerance)
      add_solution(result, robot, target, q, "numerical", options.orientation);
  }
  if (result.solutions.empty()) {
    std::ostringstream out;
    out << "target " << format_point(target) << (full ? " with the given orientation" : "")
        << " is out of reach within the joint limits: the closest pose found misses it by "
        << fixed(best_error.head<3>().norm() * 1000.0, 3) << " mm";
    if (full) out << " and " << fixed(best_error.tail<3>().norm() * 180.0 / kPi, 4) << "°";
    throw NoAnswerError(out.str());
  }
  return result;
}

}  // namespace

bool has_closed_form_ik(const Robot& robot) {
  return planar_arm(robot).has_value();
}

std::optional<JointVector> wrist_pitch_weights(const Robot& robot) {
  const auto arm = planar_arm(robot);
  if (!arm || !arm->pitching_wrist) return std::nullopt;
  JointVector w = JointVector::Zero(robot.dof());
  for (int k = 1; k < 4; ++k) w(k) = arm->turn[static_cast<std::size_t>(k)];
  return w;
}

IkResult inverse_kinematics(const Robot& robot, const Eigen::Vector3d& target,
                            const IkOptions& options) {
  if (!target.allFinite()) throw ArgumentError("xyz", "target coordinates must be finite");
  if (options.current) robot.check_joint_vector(*options.current, "q0");
  if (options.wrist_pitch && !std::isfinite(*options.wrist_pitch))
    throw ArgumentError("pitch", "must be a finite angle");
  if (options.orientation) {
    if (!options.orientation->allFinite())
      throw ArgumentError("rpy", "the orientation must be finite");
    if (robot.dof() < 6)
      throw ArgumentError("rpy",
                          "a full pose (position and orientation) needs six joints; robot \"" +
                              robot.name() + "\" has " + std::to_string(robot.dof()));
    if (options.wrist_pitch)
      throw ArgumentError("pitch", "goes with a tool position; --rpy gives the whole orientation");
    return levenberg_marquardt(robot, target, options);
  }
  const auto arm = planar_arm(robot);
  if (options.wrist_pitch && !(arm && arm->pitching_wrist))
    throw ArgumentError("pitch",
                        "applies to 4-joint arms whose fourth joint pitches the tool point in the "
                        "arm's vertical plane; robot \"" +
                            robot.name() + "\" " +
                            (arm ? "has a wrist that does not move the tool point"
                                 : "does not have that shape (a vertical waist, then joints "
                                   "turning in the vertical plane through it)"));
  if (arm && (!arm->pitching_wrist || options.wrist_pitch))
    return closed_form(robot, *arm, target, options);
  IkResult result = levenberg_marquardt(robot, target, options);
  if (arm) {
    result.closed_form_needs_pitch = true;
    result.notes.push_back(
        "the wrist pitch moves the tool point and was not given, so the closed form does not "
        "apply; solved numerically");
  }
  return result;
}

}  // namespace armcap
