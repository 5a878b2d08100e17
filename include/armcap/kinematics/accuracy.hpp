#pragma once
// How far the tool point can land from where it should when every joint may be off by up to
// its resolution (seed 001, Table 5, does this by hand for the ±1° deadband of hobby servos).

#include <Eigen/Core>

#include "armcap/model/robot.hpp"

namespace armcap {

/// The corner enumeration visits 2^n poses; beyond this joint count it is refused.
inline constexpr int kMaxAccuracyJoints = 20;

struct AccuracyResult {
  Eigen::Vector3d nominal;      // m, tool position at q
  long long corners;            // 2^n joint-error combinations visited
  Eigen::Vector3d worst_axis;   // m, largest |error| per axis over the corners
  double worst_norm;            // m, largest |error| over the corners
  JointVector worst_corner;     // the joint errors (rad or m) that give worst_norm
  Eigen::Vector3d rms_axis;     // m, root-mean-square error per axis over the corners
  double rms_norm;              // m
  Eigen::Vector3d linear_axis;  // m, first-order bound per axis: sum_j |J_ij| r_j
  double linear_norm;           // m, first-order worst case: max over corners |J_v δ|
};

/// Every corner of the box q ± resolution: worst case, RMS, and the first-order estimate from
/// the Jacobian.
AccuracyResult position_accuracy(const Robot& robot, const JointVector& q,
                                 const JointVector& resolution);

}  // namespace armcap
