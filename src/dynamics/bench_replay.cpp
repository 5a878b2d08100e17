// Every expression is written in the order BAM's Python evaluates it, so that the rollout is
// BAM's to the rounding of each operation.

#include "armcap/dynamics/bench_replay.hpp"

#include <algorithm>
#include <cmath>

#include "armcap/core/error.hpp"

namespace armcap {

namespace {

double sign(double x) {
  return static_cast<double>((x > 0.0) - (x < 0.0));
}

// The last entry of the longest rest of the goal with the torque on, if one lasts kShortestRest.
std::optional<std::size_t> end_of_longest_rest(const BenchLog& log) {
  std::optional<std::size_t> best;
  double best_length = 0.0;
  std::size_t start = 0;
  for (std::size_t k = 1; k <= log.entries.size(); ++k) {
    const bool rests =
        k < log.entries.size() && log.entries[k].torque_enable &&
        log.entries[start].torque_enable &&
        std::abs(log.entries[k].goal_position - log.entries[k - 1].goal_position) < kRestingGoal;
    if (rests) continue;
    const double length = log.entries[k - 1].timestamp - log.entries[start].timestamp;
    if (log.entries[start].torque_enable && length >= kShortestRest && length > best_length) {
      best = k - 1;
      best_length = length;
    }
    start = k;
  }
  return best;
}

}  // namespace

BenchServo bench_servo(const Actuator& actuator, const BamParameters* model) {
  if (!actuator.controller)
    throw ArgumentError("actuator", actuator.name +
                                        " has no position controller in its catalog entry: give "
                                        "it a \"controller\" (error_gain, max_duty, kp, source)");
  BenchServo servo;
  servo.controller = *actuator.controller;
  if (actuator.friction) servo.friction = *actuator.friction;
  servo.armature = actuator.output_inertia();
  std::optional<MotorConstants> motor = motor_constants(actuator);
  if (model) {
    servo.friction = model->friction;
    if (model->armature) servo.armature = *model->armature;
    if (model->kt && model->R)
      motor = MotorConstants{*model->kt, *model->kt, *model->R, "the BAM file's kt and R"};
    servo.q_offset = model->q_offset.value_or(0.0);
    apply_bam_controller(*model, servo.controller);
  }
  if (!motor)
    throw ArgumentError("actuator", actuator.name +
                                        " has neither BAM's kt and R nor a stall current: its "
                                        "motor's torque at a duty is unknown (give --model)");
  servo.motor = *motor;
  return servo;
}

double BenchPendulum::gravity_torque(double q) const {
  const double g = -9.80665;
  return (mass + arm_mass / 2) * g * length * std::sin(q);
}

double BenchPendulum::inertia() const {
  double inertia = mass * (length * length);
  inertia += (arm_mass / 3) * (length * length);
  return inertia;
}

BenchRollout replay_bench_log(const BenchLog& log, const BenchServo& servo, double kp, double vin) {
  const double dt = log.dt.value();
  const BenchPendulum bench{log.mass, log.arm_mass, log.length};
  const GearboxFriction& f = servo.friction;
  const double inertia = bench.inertia() + servo.armature;
  BenchRollout out;
  out.position.reserve(log.entries.size());
  double q = log.entries.front().position, dq = log.entries.front().speed;
  double goal = 0.0;  // BAM's STS3215 starts its smoothed goal at zero
  for (const BenchLogEntry& e : log.entries) {
    out.position.push_back(q);
    goal = rate_limited_goal(servo.controller, goal, e.goal_position, dt);
    const double duty = firmware_duty(servo.controller, kp, goal - q);
    if (std::abs(duty) >= servo.controller.max_duty) ++out.saturated_entries;
    const double angle = q + servo.q_offset;
    const double bias = bench.gravity_torque(angle);
    const double motor = e.torque_enable ? dc_motor_torque(servo.motor, vin, duty, dq) : 0.0;
    out.largest_motor_torque = std::max(out.largest_motor_torque, std::abs(motor));
    const double c = f.stribeck_coefficient(dq);
    const double loss = f.budget(motor, bias, c);
    double net = motor + bias;
    // The torque that stops the pendulum within the step: friction takes it, up to its budget.
    const double stop = (inertia / dt) * dq + net;
    net += -sign(stop) * std::min(std::abs(stop), loss + f.friction_viscous * std::abs(dq));
    const double acceleration = net / inertia;
    dq += acceleration * dt;
    dq = std::clamp(dq, -100.0, 100.0);
    q += dq * dt + 0.5 * acceleration * (dt * dt);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < log.entries.size(); ++k) {
    const double error = std::abs(out.position[k] - log.entries[k].position);
    sum += error;
    if (error > out.max_error) {
      out.max_error = error;
      out.max_error_time = log.entries[k].timestamp;
    }
  }
  out.mae = sum / static_cast<double>(log.entries.size());
  if (const auto end = end_of_longest_rest(log)) {
    const BenchLogEntry& e = log.entries[*end];
    out.hold_measured = e.goal_position - e.position;
    out.hold_simulated = e.goal_position - out.position[*end];
  }
  return out;
}

}  // namespace armcap
