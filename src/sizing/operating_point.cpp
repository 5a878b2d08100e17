// The arm at its operating point: the servos at the voltages their wiring leaves them, the
// payload limit and the fastest timing as fixed points of that.

#include "armcap/sizing/operating_point.hpp"

#include <cmath>
#include <sstream>

#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/capacity/payload_exact.hpp"
#include "armcap/core/error.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/sizing/power.hpp"

namespace armcap {

Task holding_task(const Task& task, const JointVector& pose, const Payload& unit, double kg) {
  Task hold = task;
  hold.trajectory = TrajectorySpec{};
  const std::vector<double> at(pose.data(), pose.data() + pose.size());
  hold.trajectory.waypoints = {at, at};
  hold.trajectory.durations = {1.0};
  hold.trajectory.samples_per_segment = 2;
  hold.payload = PayloadSpec{};
  hold.payload.body.mass = kg;
  hold.payload.body.com = unit.com;
  hold.payload.body.inertia = unit.inertia * kg;
  return hold;
}

Robot robot_holding_pose(const Robot& robot, const ActuatorCatalog& catalog,
                         const JointVector& pose, const Payload& unit, double kg) {
  const Task hold = holding_task(Task{}, pose, unit, kg);
  if (!supply_is_wired(robot, hold))
    return with_own_actuator_masses(robot_at_supply(robot, hold, catalog));
  return with_own_actuator_masses(
      robot_on_wiring(robot, hold, catalog, sample_trajectory(hold.trajectory, &robot), kg));
}

bool supply_is_wired(const Robot& robot, const Task& task) {
  const std::optional<Supply>& supply = task_supply(robot, task);
  return supply && supply->wired();
}

Robot robot_on_wiring(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                      const TrajectorySamples& motion, double payload_kg) {
  const Robot at_supply = in_file(task.file, [&] { return robot_at_supply(robot, task, catalog); });
  if (!supply_is_wired(robot, task)) return at_supply;
  const double supply_voltage = task_supply(robot, task)->voltage;
  const PowerResult power = power_analysis(robot, task_carrying(task, payload_kg), motion, catalog);
  RobotDescription d = at_supply.description();
  for (std::size_t j = 0; j < d.joints.size(); ++j)
    if (d.joints[j].actuator)
      d.joints[j].actuator = actuator_at_lower_voltage(*d.joints[j].actuator, supply_voltage,
                                                       power.joints[j].voltage_min);
  return Robot(d);
}

namespace {

bool settled(double before, double now) {
  return std::abs(now - before) <= kOperatingPointTolerance * std::max(std::abs(now), 1.0) + 1e-15;
}

[[noreturn]] void unsettled(const char* what) {
  std::ostringstream msg;
  msg << "the " << what << " does not settle on the supply's wiring within "
      << kOperatingPointRounds
      << " rounds: the voltage it drops moves the servos' limits more than the " << what
      << " moves it back; check the supply's output_resistance and chain";
  throw NoAnswerError(msg.str());
}

}  // namespace

double payload_fixed_point(double m0, const std::function<double(double)>& limit_at, int& rounds) {
  const auto gap = [&](double m) {  // h(m) = limit_at(m) − m, decreasing
    ++rounds;
    return limit_at(m) - m;
  };
  double h0 = gap(m0);
  if (!std::isfinite(h0)) return m0 + h0;
  // Each round ends at the robot of its own payload, so the last call is the answer's.
  double m1 = m0 + h0, h1 = gap(m1);
  while (!settled(m1, m1 + h1)) {
    if (rounds >= kOperatingPointRounds) unsettled("payload limit");
    const double slope = (h1 - h0) / (m1 - m0);
    const double next = std::isfinite(slope) && slope < 0.0 ? m1 - h1 / slope : m1 + h1;
    m0 = m1, h0 = h1;
    m1 = std::max(0.0, next), h1 = gap(m1);
  }
  return m1 + h1;
}

WiredPayload payload_fixed_point(const Robot& robot, const Task& task,
                                 const ActuatorCatalog& catalog, const TrajectorySamples& motion,
                                 const std::function<double(const Robot&)>& limit) {
  WiredPayload out;
  const auto limit_at = [&](double m) {
    return limit(robot_on_wiring(robot, task, catalog, motion, m));
  };
  if (!supply_is_wired(robot, task)) {
    out.rounds = 1;
    out.payload_kg = limit_at(task.payload.body.mass);
    return out;
  }
  out.payload_kg = payload_fixed_point(task.payload.body.mass, limit_at, out.rounds);
  return out;
}

OperatingPayload payload_problem_at_operating_point(const Robot& robot, const Task& task,
                                                    const ActuatorCatalog& catalog,
                                                    const TrajectorySamples& motion) {
  OperatingPayload out;
  const Robot at_supply = in_file(task.file, [&] { return robot_at_supply(robot, task, catalog); });
  out.problem = std::make_shared<const PayloadProblem>(at_supply, task, motion);
  if (!supply_is_wired(robot, task)) return out;
  // The wiring moves the servos' voltages, so their limits, not the torques the motion needs:
  // each round judges the same torques against the limits at its payload's voltages.
  const PayloadProblem& at_full_voltage = *out.problem;
  Robot last = at_supply;
  out.limit = payload_fixed_point(robot, task, catalog, motion, [&](const Robot& wired) {
    last = wired;
    const TorqueLimits limits =
        in_file(task.file, [&] { return TorqueLimits(with_own_actuator_masses(wired), task); });
    return exact_payload_limit(at_full_voltage.torques, at_full_voltage.samples, limits).payload_kg;
  });
  out.problem = std::make_shared<const PayloadProblem>(last, at_full_voltage);
  return out;
}

WiredTiming fastest_motion_on_wiring(const Robot& robot, const Task& task,
                                     const ActuatorCatalog& catalog, double payload_kg,
                                     const TimingOptions& options) {
  const Robot at_supply = in_file(task.file, [&] { return robot_at_supply(robot, task, catalog); });
  WiredTiming out{at_supply, fastest_motion(at_supply, task, payload_kg, options), 1};
  if (!supply_is_wired(robot, task)) return out;
  // Faster motions draw more current and drop more voltage, which slows them: from the supply's
  // voltages the durations rise to the motion whose own drop it was timed at.
  for (;;) {
    if (out.rounds >= kOperatingPointRounds) unsettled("fastest timing");
    Robot next = robot_on_wiring(robot, task, catalog, out.timing.motion, payload_kg);
    TimeOptimalTiming timing = fastest_motion(next, task, payload_kg, options);
    ++out.rounds;
    const bool done = settled(out.timing.duration, timing.duration);
    out.robot = std::move(next);
    out.timing = std::move(timing);
    if (done) return out;
  }
}

}  // namespace armcap
