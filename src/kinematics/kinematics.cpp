#include "armcap/kinematics/kinematics.hpp"

#include <cmath>
#include <limits>

#include "armcap/core/error.hpp"
#include "armcap/kinematics/svd.hpp"

namespace armcap {

Eigen::Isometry3d fkine(const Robot& robot, const JointVector& q) {
  robot.check_joint_vector(q, "q");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < robot.dof(); ++i) append_link(robot, i, q(i), t);
  return t * robot.tool();
}

std::vector<Eigen::Isometry3d> link_frames(const Robot& robot, const JointVector& q) {
  robot.check_joint_vector(q, "q");
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(static_cast<std::size_t>(robot.dof()) + 2);
  frames.push_back(Eigen::Isometry3d::Identity());
  for (int i = 0; i < robot.dof(); ++i)
    frames.push_back(frames.back() * link_transform(robot, i, q(i)));
  frames.push_back(frames.back() * robot.tool());
  return frames;
}

namespace {

using Points = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints>;

// Joint i moves about / along the z axis of the frame just before its motion: each joint's axis
// and its origin, and the tool point.
Eigen::Vector3d joint_axes(const Robot& robot, const JointVector& q, Points& axes,
                           Points& origins) {
  const int n = robot.dof();
  axes.resize(3, n);
  origins.resize(3, n);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const JointPlacement& p = robot.placement(i);
    const Eigen::Isometry3d axis_frame = p.before_is_identity ? t : t * p.before;
    axes.col(i) = axis_frame.linear().col(2);
    origins.col(i) = axis_frame.translation();
    append_link(robot, i, q(i), t);
  }
  return (t * robot.tool()).translation();
}

}  // namespace

Eigen::Vector3d tool_point_bias_acceleration(const Robot& robot, const JointVector& q,
                                             const JointVector& qd) {
  robot.check_joint_vector(q, "q");
  robot.check_joint_vector(qd, "qd");
  const int n = robot.dof();
  Points axes, origins;
  const Eigen::Vector3d tool = joint_axes(robot, q, axes, origins);
  // Velocity of a point moved by joints 0..i-1, and of the tool by all of them.
  const auto velocity = [&](const Eigen::Vector3d& x, int upto) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int k = 0; k < upto; ++k)
      v += robot.joint(k).type == JointType::Revolute
               ? Eigen::Vector3d(qd(k) * axes.col(k).cross(x - origins.col(k)))
               : Eigen::Vector3d(qd(k) * axes.col(k));
    return v;
  };
  const Eigen::Vector3d tool_velocity = velocity(tool, n);
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // of the frame carrying axis i
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z = axes.col(i);
    const Eigen::Vector3d z_rate = omega.cross(z);
    if (robot.joint(i).type == JointType::Revolute) {
      const Eigen::Vector3d r = tool - origins.col(i);
      const Eigen::Vector3d r_rate = tool_velocity - velocity(origins.col(i), i);
      bias += qd(i) * (z_rate.cross(r) + z.cross(r_rate));
      omega += qd(i) * z;
    } else {
      bias += qd(i) * z_rate;
    }
  }
  return bias;
}

Jacobian jacob0(const Robot& robot, const JointVector& q) {
  robot.check_joint_vector(q, "q");
  const int n = robot.dof();
  Points axes, origins;
  const Eigen::Vector3d tool = joint_axes(robot, q, axes, origins);
  Jacobian J(6, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z = axes.col(i);
    if (robot.joint(i).type == JointType::Revolute)
      J.col(i) << z.cross(tool - origins.col(i)), z;
    else
      J.col(i) << z, Eigen::Vector3d::Zero();
  }
  return J;
}

Jacobian jacobe(const Robot& robot, const JointVector& q) {
  const Eigen::Matrix3d R = fkine(robot, q).linear().transpose();
  Jacobian J = jacob0(robot, q);
  J.topRows<3>() = R * J.topRows<3>();
  J.bottomRows<3>() = R * J.bottomRows<3>();
  return J;
}

namespace {

Eigen::VectorXd singular_values(const Eigen::MatrixXd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
}

}  // namespace

JacobianAnalysis analyze_jacobian(const Jacobian& J) {
  JacobianAnalysis a;
  a.position_only = J.cols() < 6;
  const Eigen::MatrixXd part =
      a.position_only ? Eigen::MatrixXd(J.topRows<3>()) : Eigen::MatrixXd(J);
  a.singular_values = singular_values(part);
  a.full_singular_values = singular_values(J);
  const double largest = a.singular_values.size() ? a.singular_values(0) : 0.0;
  a.rank = 0;
  for (int k = 0; k < a.singular_values.size(); ++k)
    if (a.singular_values(k) > kSingularTolerance * largest) ++a.rank;
  // The part that counts has min(rows, n) singular values; the arm can produce that many
  // independent motions at best.
  const int attainable = static_cast<int>(std::min(part.rows(), part.cols()));
  a.singular = a.rank < attainable || largest == 0.0;
  a.manipulability = 1.0;
  for (int k = 0; k < a.singular_values.size(); ++k) a.manipulability *= a.singular_values(k);
  const double smallest =
      a.singular_values.size() ? a.singular_values(a.singular_values.size() - 1) : 0.0;
  a.condition_number =
      smallest > 0.0 && !a.singular ? largest / smallest : std::numeric_limits<double>::infinity();
  return a;
}

TwistSolution resolved_rates(const Jacobian& J, const Eigen::VectorXd& twist, double threshold,
                             double max_damping) {
  if (twist.size() != 6 && twist.size() != 3)
    throw ArgumentError("twist", "needs 6 values (vx, vy, vz, wx, wy, wz) or 3 (vx, vy, vz), got " +
                                     std::to_string(twist.size()));
  if (!twist.allFinite()) throw ArgumentError("twist", "values must be finite");
  const Eigen::MatrixXd A =
      twist.size() == 6 ? Eigen::MatrixXd(J) : Eigen::MatrixXd(J.topRows<3>());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double smallest = s.size() ? s(s.size() - 1) : 0.0;
  // Chiaverini's schedule: no damping while well-conditioned, then λ² rising smoothly to its
  // maximum as the smallest singular value goes to zero.
  const double ratio = smallest / threshold;
  const double damping2 =
      smallest >= threshold ? 0.0 : (1.0 - ratio * ratio) * max_damping * max_damping;
  TwistSolution out;
  // Jᵀ (J Jᵀ + λ² I)⁻¹ by the decomposition J = U Σ Vᵀ: V diag(σ / (σ² + λ²)) Uᵀ, the
  // pseudo-inverse where λ = 0 (every σ is then at least `threshold`), also where there are fewer
  // joints than twist rows and J Jᵀ is singular.
  const Eigen::VectorXd gains = (s.array() / (s.array().square() + damping2)).matrix();
  out.qd = svd.matrixV() * gains.asDiagonal() * (svd.matrixU().transpose() * twist);
  out.achieved = A * out.qd;
  out.residual = twist - out.achieved;
  out.damping = std::sqrt(damping2);
  return out;
}

}  // namespace armcap

// The library's one instantiation (svd.hpp).
template class Eigen::JacobiSVD<Eigen::MatrixXd>;
