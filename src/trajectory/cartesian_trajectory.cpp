// Cartesian straight lines: the tool point moves along each segment with the profile's time law
// in arc length, and every sample is solved to joint values on the branch the first one took.
// Rates come from the velocity kinematics, not from differencing: the tool point's 3 rows of the
// Jacobian, completed by the joints the inverse kinematics holds (a wrist roll that does not
// move the point, the wrist pitch), give A q̇ = [ṗ; 0] and A q̈ = [p̈ − J̇ q̇; 0].

#include <cmath>
#include <sstream>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/svd.hpp"
#include "trajectory/detail.hpp"

namespace armcap::detail {

namespace {

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return s.str();
}

std::string where(std::size_t segment, double t, const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(6);
  s << "the line from waypoint " << segment + 1 << " to " << segment + 2 << ", at t = " << t
    << " s, tool point " << point_text(p);
  return s.str();
}

// a − b, revolute joints' differences taken modulo 2π (a branch is continuous through ±π).
JointVector joint_difference(const Robot& robot, const JointVector& a, const JointVector& b) {
  JointVector d = a - b;
  for (int j = 0; j < robot.dof(); ++j)
    if (robot.joint(j).type == JointType::Revolute) d(j) = std::remainder(d(j), 2.0 * kPi);
  return d;
}

double joint_distance(const Robot& robot, const JointVector& a, const JointVector& b) {
  return joint_difference(robot, a, b).cwiseAbs().maxCoeff();
}

// A pose where no joint axis happens to pass through the tool point: each joint at a golden-ratio
// fraction of its range (the start of a line may sit on the base axis, where the waist does not
// move the point there, yet does everywhere else).
JointVector generic_pose(const Robot& robot) {
  JointVector q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& l = robot.joint(j).limits;
    const double fraction = std::fmod(0.6180339887498949 * (j + 1), 1.0);
    q(j) = l.lower + (l.upper - l.lower) * (0.1 + 0.8 * fraction);
  }
  return q;
}

// The rows that complete the tool point's Jacobian: joints that never move the point (held by
// the inverse kinematics; judged at a generic pose), and the wrist pitch when it is prescribed.
Eigen::MatrixXd constraint_rows(const Robot& robot, bool pitch) {
  const int n = robot.dof();
  const Jacobian J = jacob0(robot, generic_pose(robot));
  std::vector<Eigen::RowVectorXd> rows;
  const double scale = std::max(1.0, J.topRows<3>().norm());
  for (int j = 0; j < n; ++j)
    if (J.block(0, j, 3, 1).norm() < 1e-12 * scale) {
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
      e(j) = 1.0;
      rows.push_back(e);
    }
  if (pitch) {
    const auto weights = wrist_pitch_weights(robot);
    if (!weights)
      throw InputError("", "/trajectory/wrist_pitch",
                       "applies to the 4-joint arm shape with a pitching wrist only");
    rows.push_back(weights->transpose());  // the pitch's rate, held at 0
  }
  if (static_cast<int>(rows.size()) + 3 != n)
    throw InputError("", "/trajectory/space",
                     "a tool position fixes 3 joint coordinates, but robot \"" + robot.name() +
                         "\" has " + std::to_string(n - static_cast<int>(rows.size())) +
                         " joints that move the tool point" +
                         (n == 4 && !pitch ? "; give \"wrist_pitch\"" : ""));
  Eigen::MatrixXd C(static_cast<Eigen::Index>(rows.size()), n);
  for (std::size_t r = 0; r < rows.size(); ++r) C.row(static_cast<Eigen::Index>(r)) = rows[r];
  return C;
}

}  // namespace

void sample_cartesian(const TrajectorySpec& spec, const Robot& robot, double time_scale,
                      TrajectorySamples& out) {
  const int n = robot.dof();
  const std::size_t segments = spec.waypoints.size() - 1;
  std::vector<Eigen::Vector3d> p;
  for (const auto& w : spec.waypoints) p.emplace_back(w[0], w[1], w[2]);
  // The path coordinate is the arc length: one "joint" from 0 to the total length.
  TrajectorySpec path = spec;
  path.space = TrajectorySpace::Joint;
  path.waypoints = {{0.0}};
  for (std::size_t s = 0; s < segments; ++s)
    path.waypoints.push_back({path.waypoints.back()[0] + (p[s + 1] - p[s]).norm()});
  TrajectorySamples along;
  sample_trajectory(path, nullptr, time_scale, along);
  out.t = along.t;
  out.durations = along.durations;
  out.duration = along.duration;
  out.first_violation.reset();
  const Eigen::Index N = out.t.size();
  out.q.resize(n, N);
  out.qd.resize(n, N);
  out.qdd.resize(n, N);
  std::vector<double> knots = {0.0};
  for (const double T : out.durations) knots.push_back(knots.back() + T);

  IkOptions ik;
  ik.wrist_pitch = spec.wrist_pitch;
  JointVector previous = JointVector::Zero(n);
  if (spec.initial_joints) {
    if (static_cast<int>(spec.initial_joints->size()) != n)
      throw InputError("", "/trajectory/initial_joints",
                       "needs " + std::to_string(n) + " values, one per joint");
    previous = Eigen::Map<const Eigen::VectorXd>(spec.initial_joints->data(), n);
  }
  std::string branch;
  Eigen::MatrixXd constraints;
  std::size_t s = 0;
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = out.t(k);
    while (s + 1 < segments && t > knots[s + 1]) ++s;
    const Eigen::Vector3d d = p[s + 1] - p[s];
    const double length = d.norm();
    const Eigen::Vector3d u = length > 0.0 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d x = p[s] + (along.q(0, k) - path.waypoints[s][0]) * u;
    const Eigen::Vector3d xd = along.qd(0, k) * u, xdd = along.qdd(0, k) * u;

    ik.current = previous;
    IkResult r;
    try {
      r = inverse_kinematics(robot, x, ik);
    } catch (const NoAnswerError& e) {
      throw NoAnswerError(where(s, t, x) + " leaves the workspace: " + e.what());
    }
    // The solution nearest the previous sample (or the initial joints); at the start without
    // initial joints, the first one within the limits.
    const IkSolution* chosen = nullptr;
    for (const IkSolution& sol : r.solutions) {
      const bool first_pick = k == 0 && !spec.initial_joints;
      if (!chosen || (first_pick ? sol.within_limits && !chosen->within_limits
                                 : joint_distance(robot, sol.q, previous) <
                                       joint_distance(robot, chosen->q, previous)))
        chosen = &sol;
    }
    if (k > 0 && chosen->branch != branch)
      throw NoAnswerError(where(s, t, x) + " cannot stay on one inverse-kinematics branch (\"" +
                          branch + "\" gives way to \"" + chosen->branch +
                          "\"): it passes a singularity");
    branch = chosen->branch;
    // Unwrapped onto the previous sample, so q is continuous (the limit check then sees it).
    const JointVector q =
        k == 0 ? chosen->q : JointVector(previous + joint_difference(robot, chosen->q, previous));

    const Jacobian J = jacob0(robot, q);
    if (k == 0) constraints = constraint_rows(robot, spec.wrist_pitch.has_value());
    Eigen::MatrixXd A(n, n);
    A.topRows(3) = J.topRows<3>();
    A.bottomRows(n - 3) = constraints;
    // One factorization: its singular values judge the singularity, and it solves for the rates.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd sigma = svd.singularValues();
    if (sigma(n - 1) < kSingularTolerance * sigma(0))
      throw NoAnswerError(where(s, t, x) + " crosses a singularity: the joint rates are unbounded");
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    b.head<3>() = xd;
    const JointVector qd = svd.solve(b);
    b.head<3>() = xdd - tool_point_bias_acceleration(robot, q, qd);
    out.q.col(k) = q;
    out.qd.col(k) = qd;
    out.qdd.col(k) = svd.solve(b);
    previous = q;
  }
  check_joint_limits(robot, spec, out);
}

}  // namespace armcap::detail
