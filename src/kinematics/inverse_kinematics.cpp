#include "armcap/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap {

namespace {

constexpr double kStructureTolerance = 1e-12;

bool is_zero(double x) {
  return std::abs(x) < kStructureTolerance;
}

// The arm reduced to its vertical plane. The waist (joint 1) turns the plane; in it, with u
// along frame 1's x axis and v along its y axis (= ±base z), the elbow sits at L2·u(θ2) and the
// tool point at L2·u(θ2) + L3·u(θ2 + θ3 + δ3) [+ L4·u(θ2 + θ3 + θ4 + δ4)], θ the DH angles.
struct PlanarArm {
  double a1, d1;
  double up;  // +1 when frame 1's y axis is the base z axis, -1 when it is -z
  double L2;
  double L3, delta3;
  bool pitching_wrist = false;  // joint 4 moves the point in the plane
  double L4 = 0.0, delta4 = 0.0;
  bool free_wrist = false;  // a fourth joint that does not move the point
};

// Point `p` (in the frame that precedes a rotation about z) must lie in the arm's plane
// (z = 0); returns its in-plane length and angle.
std::optional<std::pair<double, double>> in_plane(const Eigen::Vector3d& p) {
  if (!is_zero(p.z())) return std::nullopt;
  double length = std::hypot(p.x(), p.y());
  if (is_zero(length)) return std::pair{0.0, 0.0};
  return std::pair{length, std::atan2(p.y(), p.x())};
}

std::optional<PlanarArm> planar_arm(const Robot& robot) {
  const int n = robot.dof();
  if (n < 3 || n > 4 || robot.description().convention != DhConvention::Standard)
    return std::nullopt;
  for (int i = 0; i < n; ++i)
    if (robot.joint(i).type != JointType::Revolute) return std::nullopt;
  const DhParameters& j1 = robot.joint(0).dh;
  const DhParameters& j2 = robot.joint(1).dh;
  const DhParameters& j3 = robot.joint(2).dh;
  if (!is_zero(std::abs(std::sin(j1.alpha)) - 1.0)) return std::nullopt;  // waist turns the plane
  if (!is_zero(std::sin(j2.alpha)) || std::cos(j2.alpha) < 0 || !is_zero(j2.d) || is_zero(j2.a))
    return std::nullopt;  // shoulder and elbow axes parallel, no sideways offset
  PlanarArm arm{j1.a, j1.d, std::sin(j1.alpha) > 0 ? 1.0 : -1.0, j2.a, 0.0, 0.0};
  const Eigen::Vector3d tool = robot.tool().translation();
  if (!is_zero(j3.d)) return std::nullopt;
  if (is_zero(std::sin(j3.alpha))) {
    // Elbow link in the plane (the anthropomorphic arm of seed 000).
    if (std::cos(j3.alpha) < 0) return std::nullopt;
    if (n == 3) {
      const auto p = in_plane(Eigen::Vector3d(j3.a, 0, 0) + tool);
      if (!p) return std::nullopt;
      std::tie(arm.L3, arm.delta3) = *p;
    } else {
      const DhParameters& j4 = robot.joint(3).dh;
      if (!is_zero(j4.d)) return std::nullopt;
      arm.L3 = j3.a;
      const Eigen::Vector3d p4 = Eigen::Vector3d(j4.a, 0, 0) +
                                 Eigen::AngleAxisd(j4.alpha, Eigen::Vector3d::UnitX()) * tool;
      const auto p = in_plane(p4);
      if (!p) return std::nullopt;
      std::tie(arm.L4, arm.delta4) = *p;
      arm.pitching_wrist = arm.L4 > 0.0;
      arm.free_wrist = !arm.pitching_wrist;
    }
  } else if (is_zero(std::abs(std::sin(j3.alpha)) - 1.0)) {
    // The forearm runs along z3 (the SainSmart arm of seed 001); a wrist roll about it.
    if (!is_zero(j3.a)) return std::nullopt;
    double along = tool.z();
    if (n == 3) {
      if (!is_zero(tool.x()) || !is_zero(tool.y())) return std::nullopt;
    } else {
      const DhParameters& j4 = robot.joint(3).dh;
      const Eigen::Vector3d t4 = Eigen::AngleAxisd(j4.alpha, Eigen::Vector3d::UnitX()) * tool;
      if (!is_zero(j4.a) || !is_zero(t4.x()) || !is_zero(t4.y())) return std::nullopt;
      along = j4.d + t4.z();
      arm.free_wrist = true;
    }
    // z3 = Rz(θ3)·Rx(α3)·ẑ points along u(θ3 - π/2) when sin α3 = 1, u(θ3 + π/2) when -1.
    arm.delta3 = std::sin(j3.alpha) > 0 ? -kPi / 2 : kPi / 2;
    arm.L3 = std::abs(along);
    if (along < 0) arm.delta3 += kPi;
  } else {
    return std::nullopt;
  }
  if (is_zero(arm.L3)) return std::nullopt;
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
                  JointVector q, std::string branch) {
  for (int i = 0; i < robot.dof(); ++i)
    if (robot.joint(i).type == JointType::Revolute)
      q(i) = wrap_into_limits(q(i), robot.joint(i).limits);
  for (const auto& s : result.solutions)
    if ((s.q - q).cwiseAbs().maxCoeff() < 1e-9) return;
  const double residual = (fkine(robot, q).translation() - target).norm();
  result.solutions.push_back({q, residual, inside_limits(robot, q), std::move(branch)});
}

// Seed 001 eqs. (10)-(21), generalized: waist angle from atan2, then the law of cosines in the
// arm's plane for the elbow, both signs, and the shoulder from the two angles α and β.
IkResult closed_form(const Robot& robot, const PlanarArm& arm, const Eigen::Vector3d& target,
                     const IkOptions& options) {
  IkResult result;
  result.method = arm.pitching_wrist ? "closed-form (waist, shoulder, elbow; wrist pitch given)"
                                     : "closed-form (waist, shoulder, elbow)";
  const int n = robot.dof();
  JointVector current = options.current.value_or(JointVector::Zero(n));
  const auto offset = [&](int i) { return robot.joint(i).dh.offset; };
  const double r = std::hypot(target.x(), target.y());
  const double scale = std::max({1.0, arm.L2 + arm.L3 + arm.L4});
  struct Waist {
    double theta1;
    double u;
    const char* label;
  };
  std::vector<Waist> waists;
  if (r < 1e-12 * scale) {
    // On the base axis every waist angle reaches the point (seed 001, after eq. 8).
    waists.push_back({current(0) + offset(0), -arm.a1, "on the base axis"});
    result.notes.push_back(
        "the target is on the base axis: any waist angle reaches it; joint 1 kept at " +
        std::to_string(current(0)) + " rad");
  } else {
    const double theta1 = std::atan2(target.y(), target.x());
    waists.push_back({theta1, r - arm.a1, "waist front"});
    waists.push_back({theta1 + kPi, -r - arm.a1, "waist turned by pi"});
  }
  if (arm.free_wrist)
    result.notes.push_back("joint " + std::to_string(n) +
                           " does not move the tool point; kept at " +
                           std::to_string(current(n - 1)) + " rad");
  double miss = std::numeric_limits<double>::infinity();
  for (const Waist& w : waists) {
    double wu = w.u;
    double wv = arm.up * (target.z() - arm.d1);
    if (arm.pitching_wrist) {
      const double phi = *options.wrist_pitch + arm.delta4;
      wu -= arm.L4 * std::cos(phi);
      wv -= arm.L4 * std::sin(phi);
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
      const double theta2 =
          std::atan2(wv, wu) - std::atan2(arm.L3 * std::sin(g), arm.L2 + arm.L3 * std::cos(g));
      JointVector q = current;
      q(0) = w.theta1 - offset(0);
      q(1) = theta2 - offset(1);
      q(2) = g - arm.delta3 - offset(2);
      if (arm.pitching_wrist) q(3) = *options.wrist_pitch - theta2 - (g - arm.delta3) - offset(3);
      // Elbow above or below the line from the shoulder to the wrist point, in base heights.
      const double eu = arm.L2 * std::cos(theta2), eh = arm.up * arm.L2 * std::sin(theta2);
      const double cross = wu * eh - arm.up * wv * eu;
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

// Damped least squares with Marquardt's adaptive λ, projected onto the joint limits.
IkResult levenberg_marquardt(const Robot& robot, const Eigen::Vector3d& target,
                             const IkOptions& options) {
  IkResult result;
  result.method = "levenberg-marquardt (position only, joint limits honoured)";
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
    Eigen::Vector3d error = target - fkine(robot, q).translation();
    double lambda = 1e-3;
    for (int it = 0; it < options.max_iterations && error.norm() > options.tolerance; ++it) {
      const Eigen::Matrix<double, 3, Eigen::Dynamic> Jv = jacob0(robot, q).topRows<3>();
      const Eigen::MatrixXd JtJ = Jv.transpose() * Jv;
      const Eigen::VectorXd step = (JtJ + lambda * (JtJ.diagonal().asDiagonal().toDenseMatrix() +
                                                    Eigen::MatrixXd::Identity(n, n)))
                                       .ldlt()
                                       .solve(Jv.transpose() * error);
      const JointVector trial = clamp_to_limits(robot, q + step);
      const Eigen::Vector3d trial_error = target - fkine(robot, trial).translation();
      if (trial_error.norm() < error.norm()) {
        q = trial;
        error = trial_error;
        lambda = std::max(lambda / 3, 1e-12);
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
    best = std::min(best, error.norm());
    if (error.norm() <= options.tolerance) add_solution(result, robot, target, q, "numerical");
  }
  if (result.solutions.empty()) {
    std::ostringstream out;
    out << "target " << format_point(target)
        << " is out of reach within the joint limits: the closest pose found misses it by " << best
        << " m";
    throw NoAnswerError(out.str());
  }
  return result;
}

}  // namespace

bool has_closed_form_ik(const Robot& robot) {
  return planar_arm(robot).has_value();
}

IkResult inverse_kinematics(const Robot& robot, const Eigen::Vector3d& target,
                            const IkOptions& options) {
  if (!target.allFinite()) throw ArgumentError("xyz", "target coordinates must be finite");
  if (options.current) robot.check_joint_vector(*options.current, "q0");
  if (options.wrist_pitch && !std::isfinite(*options.wrist_pitch))
    throw ArgumentError("pitch", "must be a finite angle");
  const auto arm = planar_arm(robot);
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
