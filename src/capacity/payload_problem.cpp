#include "armcap/capacity/payload_problem.hpp"

#include "armcap/capacity/payload_thermal.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "armcap/core/error.hpp"
#include "armcap/model/actuator_masses.hpp"

namespace armcap {

namespace {

PayloadTorques decompose(const DynamicsModel& model, const TrajectorySamples& samples,
                         const Payload& unit) {
  DynamicsData data;
  PayloadTorques torques;
  payload_torques(model, data, samples, unit, torques);
  return torques;
}

}  // namespace

PayloadProblem::PayloadProblem(const Robot& robot_in, const Task& task_in, double scale)
    : robot(with_own_actuator_masses(robot_in)),
      task(task_in),
      time_scale(scale),
      samples(in_file(task.file,
                      [&] { return sample_trajectory(task.trajectory, &robot, time_scale); })),
      limits(in_file(task.file, [&] { return TorqueLimits(robot, task); })),
      model(robot),
      unit(unit_payload(task.payload.body)),
      torques(decompose(model, samples, unit)) {}

PayloadProblem::PayloadProblem(const Robot& robot_in, const Task& task_in, TrajectorySamples motion)
    : robot(with_own_actuator_masses(robot_in)),
      task(task_in),
      time_scale(1.0),
      samples(std::move(motion)),
      limits(in_file(task.file, [&] { return TorqueLimits(robot, task); })),
      model(robot),
      unit(unit_payload(task.payload.body)),
      torques(decompose(model, samples, unit)) {}

PayloadProblem::PayloadProblem(const Robot& robot_in, const PayloadProblem& same_motion)
    : robot(with_own_actuator_masses(robot_in)),
      task(same_motion.task),
      time_scale(same_motion.time_scale),
      samples(same_motion.samples),
      limits(in_file(task.file, [&] { return TorqueLimits(robot, task); })),
      model(robot),
      unit(same_motion.unit),
      torques(same_motion.torques) {}

bool peak_at_current_limit(const PayloadProblem& p, const PayloadLimit& peak) {
  return peak.bounded() &&
         p.limits.current_limited(peak.joint,
                                  p.samples.qd(peak.joint, static_cast<Eigen::Index>(peak.sample)));
}

std::vector<JointUtilization> joint_utilization(const PayloadProblem& p, double payload_kg) {
  const double m = std::isfinite(payload_kg) ? payload_kg : 0.0;
  const Eigen::MatrixXd u = torque_utilization(p.torques, p.samples, p.limits, m);
  const CycleWeights w = cycle_weights(p.samples);
  std::vector<JointUtilization> out;
  for (int j = 0; j < p.robot.dof(); ++j) {
    Eigen::Index k = 0, t = 0;
    const double peak = u.row(j).maxCoeff(&k);
    Eigen::VectorXd tau(p.samples.t.size());
    for (Eigen::Index i = 0; i < tau.size(); ++i) tau(i) = p.torques.servo_torque(j, i, m).torque;
    const double peak_torque = tau.cwiseAbs().maxCoeff(&t);
    const double rms = w.rms(tau, p.torques.servo_hold(j, m).torque);
    JointUtilization joint{
        j,
        peak_torque,
        static_cast<std::size_t>(t),
        peak,
        static_cast<std::size_t>(k),
        std::abs(tau(k)),
        u.row(j).transpose(),
        rms,
        p.limits.has_rating(j) ? rms / p.limits.rms(j) : std::numeric_limits<double>::quiet_NaN(),
        false};
    if (const auto& heat = p.limits.heat(j)) {
      // The basis the continuous limit has (exact_continuous_limit): the heat, its torques
      // times the continuous factor.
      const double ambient = p.limits.ambient(), room = heat->network.limit - ambient;
      const double hottest = steady_state_peak(p.torques, p.samples, j, *heat, ambient, m,
                                               p.limits.continuous_factor());
      joint.rms_utilization =
          room > 0.0 ? (hottest - ambient) / room : std::numeric_limits<double>::infinity();
      joint.thermal = true;
    }
    out.push_back(std::move(joint));
  }
  return out;
}

}  // namespace armcap
