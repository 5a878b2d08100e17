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

// What a step must remove at q, and how the joints move it: e = wanted − actual, J = ∂actual/∂q.
struct Residual {
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
};

// The position's error, and for a full pose the rotation vector of R_target·Rᵀ (world frame),
// with the geometric Jacobian's rows.
Residual pose_residual(const Robot& robot, const JointVector& q, const Eigen::Vector3d& target,
                       const std::optional<Eigen::Matrix3d>& orientation) {
  const Eigen::Isometry3d t = fkine(robot, q);
  const int rows = orientation ? 6 : 3;
  Residual r{Eigen::VectorXd(rows), jacob0(robot, q).topRows(rows)};
  r.e.head<3>() = target - t.translation();
  if (orientation) {
    const Eigen::AngleAxisd rotation(*orientation * t.linear().transpose());
    r.e.tail<3>() = rotation.angle() * rotation.axis();
  }
  return r;
}

// A 5-joint arm's gripper angles: the pitch of the last joint's axis (the roll axis, pointing
// away from the wrist) above the horizontal, and the roll joint's own angle.
struct GripperAngles {
  double pitch, roll;
  double sense;  // +1 or -1: the last joint's axis, or its opposite, points out of the wrist
};

// The position's error, the pitch's and the roll's: the pitch's gradient from the joint axes
// (∂ω₅/∂q_k = ω_k × ω₅ for the joints before the roll), the roll's the unit row of its joint.
Residual gripper_residual(const Robot& robot, const JointVector& q, const Eigen::Vector3d& target,
                          const GripperAngles& wanted) {
  const int n = robot.dof();
  const Jacobian J = jacob0(robot, q);
  Residual r{Eigen::VectorXd(5), Eigen::MatrixXd::Zero(5, n)};
  r.e.head<3>() = target - fkine(robot, q).translation();
  r.J.topRows(3) = J.topRows(3);
  const Eigen::Vector3d approach = wanted.sense * J.block<3, 1>(3, n - 1);
  const double sine = std::clamp(approach.z(), -1.0, 1.0);
  const double cosine = std::max(std::sqrt(1.0 - sine * sine), 1e-9);
  r.e(3) = wanted.pitch - std::asin(sine);
  for (int k = 0; k < n - 1; ++k)
    r.J(3, k) = Eigen::Vector3d(J.block<3, 1>(3, k)).cross(approach).z() / cosine;
  r.e(4) = std::remainder(wanted.roll - q(n - 1), 2 * kPi);
  r.J(4, n - 1) = 1.0;
  return r;
}

// Damped least squares with Marquardt's adaptive λ, projected onto the joint limits, from the
// current pose, zero and random seeds; every pose whose residual vanishes is a solution.
template <typename ResidualAt>
double levenberg_marquardt(const Robot& robot, const IkOptions& options, IkResult& result,
                           const Eigen::Vector3d& target, ResidualAt residual_at,
                           const std::optional<Eigen::Matrix3d>& orientation,
                           Eigen::VectorXd& best_error) {
  const int n = robot.dof();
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
  for (const JointVector& seed : seeds) {
    JointVector q = seed;
    Residual r = residual_at(q);
    double lambda = 1e-3;
    for (int it = 0; it < options.max_iterations && r.e.norm() > options.tolerance; ++it) {
      const Eigen::MatrixXd JtJ = r.J.transpose() * r.J;
      const Eigen::VectorXd step = (JtJ + lambda * (JtJ.diagonal().asDiagonal().toDenseMatrix() +
                                                    Eigen::MatrixXd::Identity(n, n)))
                                       .ldlt()
                                       .solve(r.J.transpose() * r.e);
      const JointVector trial = clamp_to_limits(robot, q + step);
      Residual trial_r = residual_at(trial);
      if (trial_r.e.norm() < r.e.norm()) {
        q = trial;
        r = std::move(trial_r);
        lambda = std::max(lambda / 3, 1e-12);
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
    if (r.e.norm() < best) {
      best = r.e.norm();
      best_error = r.e;
    }
    if (r.e.norm() <= options.tolerance)
      add_solution(result, robot, target, q, "numerical", orientation);
  }
  return best;
}

// The position (and with `options.orientation` the whole pose) by damped least squares.
IkResult numerical_pose(const Robot& robot, const Eigen::Vector3d& target,
                        const IkOptions& options) {
  IkResult result;
  const bool full = options.orientation.has_value();
  result.method = full ? "levenberg-marquardt (position and orientation, joint limits honoured)"
                       : "levenberg-marquardt (position only, joint limits honoured)";
  Eigen::VectorXd best_error;
  levenberg_marquardt(
      robot, options, result, target,
      [&](const JointVector& q) { return pose_residual(robot, q, target, options.orientation); },
      options.orientation, best_error);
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

// Whether the last of five revolute joints rolls about an axis square to the joint before it
// (the SO-101's wrist roll after its wrist flex), at q = 0; the sense that points its axis out of
// the wrist, toward the tool, or 0 when it does not. To 10⁻⁴ rad: vendor URDFs round their axes.
double rolling_last_joint(const Robot& robot) {
  const int n = robot.dof();
  if (n != 5) return 0.0;
  for (int i = 0; i < n; ++i)
    if (robot.joint(i).type != JointType::Revolute) return 0.0;
  const JointVector zero = JointVector::Zero(n);
  const Jacobian J = jacob0(robot, zero);
  const Eigen::Vector3d roll = J.block<3, 1>(3, n - 1), before = J.block<3, 1>(3, n - 2);
  if (std::abs(roll.dot(before)) > 1e-4) return 0.0;
  // The tool moves along ω₄ × (tool − wrist) as the joint before turns; its lever is that
  // vector's cross with ω₄ again, pointing from the wrist's axis to the tool.
  const Eigen::Vector3d moved = J.block<3, 1>(0, n - 2), lever = moved.cross(before);
  if (lever.norm() < 1e-9) return 0.0;
  return roll.dot(lever) >= 0.0 ? 1.0 : -1.0;
}

// The position with the gripper's pitch and roll, for a 5-joint arm with a rolling last joint.
IkResult numerical_gripper(const Robot& robot, const Eigen::Vector3d& target,
                           const IkOptions& options, double sense) {
  IkResult result;
  const int n = robot.dof();
  const JointVector current = options.current.value_or(JointVector::Zero(n));
  const GripperAngles wanted{*options.wrist_pitch, options.wrist_roll.value_or(current(n - 1)),
                             sense};
  result.method = "levenberg-marquardt (position, gripper pitch and roll, joint limits honoured)";
  if (!options.wrist_roll)
    result.notes.push_back("the wrist roll was not given (--roll): joint " + std::to_string(n) +
                           " kept at " + fixed(wanted.roll * 180.0 / kPi, 4) + "°");
  Eigen::VectorXd best_error;
  levenberg_marquardt(
      robot, options, result, target,
      [&](const JointVector& q) { return gripper_residual(robot, q, target, wanted); },
      std::nullopt, best_error);
  for (IkSolution& s : result.solutions) {
    const Residual r = gripper_residual(robot, s.q, target, wanted);
    s.orientation_residual = r.e.tail<2>().norm();
  }
  if (result.solutions.empty()) {
    std::ostringstream out;
    out << "target " << format_point(target) << " with the gripper's pitch of "
        << fixed(wanted.pitch * 180.0 / kPi, 4) << "° and roll of "
        << fixed(wanted.roll * 180.0 / kPi, 4)
        << "° is out of reach within the joint limits: the closest pose found misses it by "
        << fixed(best_error.head<3>().norm() * 1000.0, 3) << " mm and "
        << fixed(best_error.tail<2>().norm() * 180.0 / kPi, 4) << "°";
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
    return numerical_pose(robot, target, options);
  }
  if (options.wrist_roll && !std::isfinite(*options.wrist_roll))
    throw ArgumentError("roll", "must be a finite angle");
  const double sense = rolling_last_joint(robot);
  if (options.wrist_roll && !(sense != 0.0 && options.wrist_pitch))
    throw ArgumentError("roll",
                        "goes with --pitch on a 5-joint arm whose last joint rolls the gripper");
  if (options.wrist_pitch && sense != 0.0) return numerical_gripper(robot, target, options, sense);
  const auto arm = planar_arm(robot);
  if (options.wrist_pitch && !(arm && arm->pitching_wrist))
    throw ArgumentError("pitch",
                        "applies to 4-joint arms whose fourth joint pitches the tool point in the "
                        "arm's vertical plane, and to 5-joint arms whose last joint rolls the "
                        "gripper; robot \"" +
                            robot.name() + "\" " +
                            (arm ? "has a wrist that does not move the tool point"
                                 : "does not have that shape (a vertical waist, then joints "
                                   "turning in the vertical plane through it)"));
  if (arm && (!arm->pitching_wrist || options.wrist_pitch))
    return closed_form(robot, *arm, target, options);
  IkResult result = numerical_pose(robot, target, options);
  if (arm) {
    result.closed_form_needs_pitch = true;
    result.notes.push_back(
        "the wrist pitch moves the tool point and was not given, so the closed form does not "
        "apply; solved numerically");
  }
  return result;
}

}  // namespace armcap
