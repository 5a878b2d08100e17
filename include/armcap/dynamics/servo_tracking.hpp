#pragma once
// The whole arm following a motion through its servos' controllers: every joint's firmware
// steers toward the motion's position at each instant (servo_drive.hpp), under the arm's full
// dynamics with the servos' armature and gearbox friction as `simulate` applies them, and the
// tracking error is what is left between where the joints were sent and where they are.

#include <Eigen/Core>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/simulate.hpp"

namespace armcap {

/// Where the joints are sent over time: samples (t: s; q: joints × samples), linear between
/// them and held after the last.
struct GoalPath {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
  JointVector at(double time) const;
};

struct TrackingResult {
  SimulationResult run;
  std::vector<JointVector> goal;       // the goal at each output sample
  JointVector max_error;               // rad (m for a prismatic joint): the largest |goal − q|
  std::vector<double> max_error_time;  // s
  double tool_max = 0.0, tool_max_time = 0.0;  // m, s: the tool point's largest distance
  std::vector<bool> capped;  // per joint: the envelope or the stall torque bound its torque
};

/// Runs `goal` for options.duration from rest at its first position, every joint driven by its
/// servo's firmware law toward the goal (rate limited where the firmware is), with `payload`.
/// ArgumentError ("goal") naming the first joint without a controlled servo.
TrackingResult track_goal(const DynamicsModel& model, const GoalPath& goal,
                          const SimulationOptions& options, const Payload* payload = nullptr);

}  // namespace armcap
