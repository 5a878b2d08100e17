#include "kernels.hpp"

#include <algorithm>
#include <memory>
#include <random>

#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/dynamics/bench_replay.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/dynamics/servo_tracking.hpp"
#include "armcap/io/bam_file.hpp"
#include "armcap/io/bench_log_file.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/sizing/datasheet.hpp"
#include "armcap/sizing/operating_point.hpp"
#include "armcap/sizing/sweep.hpp"
#include "armcap/sizing/thermal.hpp"
#include "armcap/trajectory/time_optimal.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap::bench {

namespace {

Runner fk_runner(const Robot& robot) {
  auto states = std::make_shared<std::vector<JointVector>>(random_states(robot, kStates, kSeed));
  return [&robot, states](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += fkine(robot, (*states)[static_cast<std::size_t>(c) % kStates]).translation().x();
    return sum;
  };
}

Runner jacobian_runner(const Robot& robot) {
  auto states = std::make_shared<std::vector<JointVector>>(random_states(robot, kStates, kSeed));
  return [&robot, states](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += jacob0(robot, (*states)[static_cast<std::size_t>(c) % kStates])(0, 0);
    return sum;
  };
}

// Inverse dynamics: (q, q̇, q̈) drawn together, the model and buffers built once.
Runner rnea_runner(const Robot& robot) {
  auto states =
      std::make_shared<std::vector<JointVector>>(random_states(robot, 3 * kStates, kSeed));
  auto model = std::make_shared<DynamicsModel>(robot);
  auto data = std::make_shared<DynamicsData>();
  return [states, model, data](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      const std::size_t k = 3 * (static_cast<std::size_t>(c) % kStates);
      sum += rnea(*model, *data, (*states)[k], (*states)[k + 1], (*states)[k + 2], nullptr,
                  kRigidBody)(0);
    }
    return sum;
  };
}

Runner mass_matrix_runner(const Robot& robot) {
  auto states = std::make_shared<std::vector<JointVector>>(random_states(robot, kStates, kSeed));
  auto model = std::make_shared<DynamicsModel>(robot);
  auto data = std::make_shared<DynamicsData>();
  auto M = std::make_shared<JointMatrix>(robot.dof(), robot.dof());
  return [states, model, data, M](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      crba(*model, *data, (*states)[static_cast<std::size_t>(c) % kStates], *M, nullptr,
           kRigidBody);
      sum += (*M)(0, 0);
    }
    return sum;
  };
}

// One call = one sample (q, q̇, q̈ of every joint) of a rest-to-rest quintic between two states.
Runner trajectory_runner(const Robot& robot) {
  const auto states = random_states(robot, 2, kSeed);
  TrajectorySpec spec;
  spec.profile = TrajectoryProfile::Quintic;
  for (const auto& s : states) spec.waypoints.emplace_back(s.data(), s.data() + s.size());
  spec.durations = {2.0};
  auto out = std::make_shared<TrajectorySamples>();
  // A trajectory holds at most max_samples (the library's bound on a task's size): more calls
  // are sampled as several trajectories of that many, into the same buffers.
  const long long most = max_samples(static_cast<std::size_t>(robot.dof())) - 1;
  return [spec, out, most](long long calls) mutable {
    double middle = 0.0;
    for (long long left = calls; left > 0; left -= *spec.samples_per_segment) {
      spec.samples_per_segment = static_cast<int>(std::clamp<long long>(left, 2, most));
      sample_trajectory(spec, nullptr, 1.0, *out);
      middle = out->q(0, out->q.cols() / 2);
    }
    return middle;
  };
}

// One call = one pose of a grid walk whose last joint takes 50 values and whose first joint
// takes calls / 50, the others one: the amortized prefix products stay the same share for
// every N (N a multiple of 50).
Runner workspace_runner(const Robot& robot) {
  return [&robot](long long calls) {
    WorkspaceOptions options;
    options.grid_per_joint.assign(static_cast<std::size_t>(robot.dof()), 1);
    options.grid_per_joint.back() = robot.dof() > 1 ? 50 : static_cast<int>(calls);
    if (robot.dof() > 1)
      options.grid_per_joint.front() = static_cast<int>(std::max<long long>(1, calls / 50));
    return sample_workspace(robot, options).reach;
  };
}

// The payload kernels' task: every joint checked against a constant limit far above what the
// arm needs unloaded, so the answer is a finite positive mass for every robot.
Task payload_task(const Robot& robot, const std::vector<JointVector>& states) {
  Task task;
  task.name = "benchmark";
  for (const auto& s : states)
    task.trajectory.waypoints.emplace_back(s.data(), s.data() + s.size());
  task.trajectory.durations = {2.0};
  task.trajectory.samples_per_segment = 10000;
  task.torque_limits.assign(static_cast<std::size_t>(robot.dof()), 1000.0);
  return task;
}

// One call = the exact payload limit along a 10,000-sample quintic (both passes and the
// minimum of ratios), the samples drawn once. With `fitted_to`, each joint's limit is three
// times its peak servo torque unloaded on that robot (the arm on MX-64s, with their armature and
// gearbox friction: servos sized for the arm, payloads of about its own weight) instead of
// 1,000 N·m.
Runner payload_exact_runner(const Robot& robot, const Robot* fitted_to = nullptr) {
  Task task = payload_task(robot, random_states(robot, 2, kSeed));
  if (fitted_to) {
    // The servo torques unloaded, through the gearbox friction where the robot has it.
    const TrajectorySamples motion = sample_trajectory(task.trajectory);
    const DynamicsModel model(*fitted_to);
    DynamicsData data;
    PayloadTorques unloaded;
    payload_torques(model, data, motion, unit_payload({}), unloaded);
    for (int j = 0; j < robot.dof(); ++j) {
      double peak = 0.1;
      for (Eigen::Index k = 0; k < motion.t.size(); ++k)
        peak = std::max(peak, std::abs(unloaded.servo_torque(j, k, 0.0).torque));
      task.torque_limits[static_cast<std::size_t>(j)] = 3.0 * peak;
    }
  }
  auto samples = std::make_shared<TrajectorySamples>(sample_trajectory(task.trajectory));
  auto limits = std::make_shared<TorqueLimits>(robot, task);
  auto model = std::make_shared<DynamicsModel>(robot);
  auto data = std::make_shared<DynamicsData>();
  auto torques = std::make_shared<PayloadTorques>();
  return [samples, limits, model, data, torques](long long calls) {
    double sum = 0.0;
    const Payload unit = unit_payload({});
    for (long long c = 0; c < calls; ++c) {
      payload_torques(*model, *data, *samples, unit, *torques);
      sum += exact_payload_limit(*torques, *samples, *limits).payload_kg;
    }
    return sum;
  };
}

// The robot with every joint on a servo whose gearbox friction is BAM's m6 for the ROBOTIS
// MX-64 (Rhoban/bam, bam/params/mx64/m6.json, commit 1b5a1ce): the model with the most pieces.
Robot with_mx64_m6_friction(const Robot& robot) {
  GearboxFriction f;
  f.model = 6;
  f.friction_base = 6.217919698787649e-07;
  f.friction_stribeck = 0.12269525980968875;
  f.load_friction_motor = 0.3114720375111298;
  f.load_friction_external = 2.0462014258729542e-08;
  f.load_friction_motor_stribeck = 0.18774381222411038;
  f.load_friction_external_stribeck = 0.014065853481003015;
  f.load_friction_motor_quad = 0.006908512882777861;
  f.load_friction_external_quad = 0.009999980627672081;
  f.dtheta_stribeck = 2.575277366960116;
  f.alpha = 0.8409018066017007;
  f.friction_viscous = 0.02533701181690149;
  RobotDescription d = robot.description();
  for (auto& j : d.joints) {
    if (!j.actuator) {
      j.actuator = Actuator{};
      j.actuator->name = "servo";
      j.actuator->stall_torque = 1000.0;
      j.actuator->no_load_speed = 100.0;
    }
    j.actuator->friction = f;
    j.actuator->armature = 0.012265893049213158;
    j.actuator->rotor_inertia.reset();
  }
  return Robot(d);
}

// One call = the exact payload limit along the same 10,000-sample quintic with BAM's m6 friction
// on every joint: the balance solved for the payload at every sample, Newton's method on the
// mean square for the continuous limit.
Runner payload_exact_bam_runner(const Robot& robot, bool fitted = false) {
  const Robot with_friction = with_mx64_m6_friction(robot);
  return payload_exact_runner(with_friction, fitted ? &with_friction : nullptr);
}

// The frictionless exact limit with the limits payload_exact_bam_runner fits.
Runner payload_exact_fitted_runner(const Robot& robot) {
  const Robot with_friction = with_mx64_m6_friction(robot);
  return payload_exact_runner(robot, &with_friction);
}

// One call = the rated payload over the whole joint-limit box: DIRECT-L, BOBYQA and the grid.
Runner rated_payload_runner(const Robot& robot) {
  auto task = std::make_shared<Task>(payload_task(robot, random_states(robot, 2, kSeed)));
  auto limits = std::make_shared<TorqueLimits>(robot, *task);
  auto model = std::make_shared<DynamicsModel>(robot);
  const PoseRegion region = joint_limit_region(robot);
  return [limits, model, region](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += rated_payload(*model, unit_payload({}), *limits, region).payload_kg;
    return sum;
  };
}

// Each joint's largest |τ| along a motion, by inverse dynamics at its samples.
JointVector peak_torques(const Robot& robot, const TrajectorySamples& motion) {
  const DynamicsModel model(robot);
  DynamicsData data;
  JointVector peak = JointVector::Zero(robot.dof());
  for (Eigen::Index k = 0; k < motion.t.size(); ++k)
    peak = peak.cwiseMax(
        rnea(model, data, motion.q.col(k), motion.qd.col(k), motion.qdd.col(k)).cwiseAbs());
  return peak;
}

// One call = the time-optimal timing of a quintic between two drawn poses on 1,000 grid points:
// the path's dynamics, the uniform scaling, `passes` passes of the linearized envelope (at most;
// the default ends when the duration settles) and the re-check. Each joint gets a servo whose
// envelope the task's own 2 s timing just meets (stall torque 1.5 times its peak torque, no-load
// speed 3 times its peak speed), so torque, speed dependence and the iterations are all exercised.
Runner time_optimal_runner(const Robot& robot, int passes) {
  Task task = payload_task(robot, random_states(robot, 2, kSeed));
  task.torque_limits.clear();
  task.trajectory.samples_per_segment = 200;
  const TrajectorySamples uniform = sample_trajectory(task.trajectory);
  const JointVector peak = peak_torques(robot, uniform);
  RobotDescription d = robot.description();
  for (int j = 0; j < robot.dof(); ++j) {
    const double torque = peak(j);
    Actuator servo;
    servo.name = "bench servo";
    servo.stall_torque = 1.5 * torque + 1e-3;
    servo.no_load_speed = 3.0 * uniform.qd.row(j).cwiseAbs().maxCoeff() + 1e-3;
    d.joints[static_cast<std::size_t>(j)].actuator = servo;
  }
  auto served = std::make_shared<Robot>(d);
  auto model = std::make_shared<DynamicsModel>(*served);
  auto limits = std::make_shared<TorqueLimits>(*served, task);
  auto spec = std::make_shared<TrajectorySpec>(task.trajectory);
  TimingOptions options;
  options.max_iterations = passes;
  return [model, limits, spec, options](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += time_optimal_timing(*model, *spec, *limits, nullptr, options).duration;
    return sum;
  };
}

// The runner of the time-optimal timing of `task`'s path for `robot` at default options,
// within the task's torque limits or (without `torques`) none.
Runner limited_timing_runner(const Robot& robot, const Task& task, bool torques) {
  auto model = std::make_shared<DynamicsModel>(robot);
  auto limits = std::make_shared<TorqueLimits>(torques ? TorqueLimits(robot, task)
                                                       : TorqueLimits::none(robot));
  auto spec = std::make_shared<TrajectorySpec>(task.trajectory);
  return [model, limits, spec](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += time_optimal_timing(*model, *spec, *limits).duration;
    return sum;
  };
}

// One call = the same quintic timed kinematically: each joint's velocity limit 3 times its peak
// speed and its acceleration limit 1.5 times its peak acceleration in the task's own 2 s timing,
// no torque limit (an industrial URDF's limits and a planner's accelerations), so the timing
// needs the path alone and no inverse dynamics.
Runner time_optimal_kinematic_runner(const Robot& robot) {
  Task task = payload_task(robot, random_states(robot, 2, kSeed));
  task.torque_limits.clear();
  task.trajectory.samples_per_segment = 200;
  const TrajectorySamples uniform = sample_trajectory(task.trajectory);
  RobotDescription d = robot.description();
  task.trajectory.max_acceleration.clear();
  for (int j = 0; j < robot.dof(); ++j) {
    d.joints[static_cast<std::size_t>(j)].limits.velocity =
        3.0 * uniform.qd.row(j).cwiseAbs().maxCoeff() + 1e-3;
    task.trajectory.max_acceleration.push_back(1.5 * uniform.qdd.row(j).cwiseAbs().maxCoeff() +
                                               1e-3);
  }
  return limited_timing_runner(Robot(d), task, false);
}

// One call = the same quintic within constant torque limits (1.5 times each joint's peak torque
// in the task's own timing) and velocity limits (3 times its peak speed): the problem a planner
// with constant limits solves (toppra's JointTorque and LinearJointVelocity), one pass.
Runner time_optimal_constant_torque_runner(const Robot& robot) {
  Task task = payload_task(robot, random_states(robot, 2, kSeed));
  task.trajectory.samples_per_segment = 200;
  const TrajectorySamples uniform = sample_trajectory(task.trajectory);
  const JointVector peak = peak_torques(robot, uniform);
  RobotDescription d = robot.description();
  for (int j = 0; j < robot.dof(); ++j) {
    task.torque_limits[static_cast<std::size_t>(j)] = 1.5 * peak(j) + 1e-3;
    d.joints[static_cast<std::size_t>(j)].limits.velocity =
        3.0 * uniform.qd.row(j).cwiseAbs().maxCoeff() + 1e-3;
  }
  return limited_timing_runner(Robot(d), task, true);
}

// One call = one design of a sweep: the robot with one combination of four catalog servos per
// joint, on a 200-sample quintic between two drawn poses (the shared torques computed once, as
// the sweep does when link masses include the servos), its exact peak and continuous limits and
// utilizations. The servos are of three voltages and every design is evaluated (mixed buses
// allowed), so that the kernel measures the same work on every design.
Runner sweep_design_runner(const Robot& robot) {
  SweepSpec spec;
  spec.file = "benchmark";
  spec.allow_mixed_voltages = true;
  const std::vector<std::string> servos = {"MG996R@4.8V", "DS3218@5V", "AX-12A", "XM430-W350"};
  spec.actuators.assign(static_cast<std::size_t>(robot.dof()), servos);
  spec.time_scales = {1.0};
  spec.payloads = {0.1};
  Task task = payload_task(robot, random_states(robot, 2, kSeed));
  task.torque_limits.clear();
  task.trajectory.samples_per_segment = 200;
  const ActuatorCatalog catalog = load_catalog(std::string(ARMCAP_ROBOTS_DIR) + "/actuators.json");
  auto sweep = std::make_shared<SweepEvaluator>(spec, robot, task, catalog);
  return [sweep](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      const DesignResult r = sweep->evaluate(static_cast<std::size_t>(c) % sweep->count());
      sum += r.payload_kg.value_or(0.0);
    }
    return sum;
  };
}

// One call = the heat of 10,000 cycles of a 1,000-sample task from cold (their last cycle's
// peak, the periodic steady state, the time to the limit), with `payload_limit` the thermal
// payload's bisection too. Every joint gets the bundled STS3215-C018 (its electrical model and
// its estimated network).
Runner thermal_runner(const Robot& robot, bool payload_limit) {
  const ActuatorCatalog catalog = load_catalog(std::string(ARMCAP_ROBOTS_DIR) + "/actuators.json");
  RobotDescription d = robot.description();
  for (JointDescription& j : d.joints) j.actuator = *catalog.find("STS3215-C018");
  auto heated = std::make_shared<Robot>(d);
  auto task = std::make_shared<Task>(payload_task(robot, random_states(robot, 2, kSeed)));
  task->torque_limits.clear();
  task->trajectory.samples_per_segment = 999;  // 1,000 samples
  task->payload.body.mass = 0.1;
  auto samples = std::make_shared<TrajectorySamples>(sample_trajectory(task->trajectory));
  ThermalOptions options;
  options.run.cycles = 10'000;
  options.payload_limit = payload_limit;
  return [heated, task, samples, options](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      const ThermalResult r =
          thermal_analysis(*heated, *task, *samples, ActuatorCatalog{}, options);
      sum += r.joints.front().peak + r.thermal_payload.value_or(0.0);
    }
    return sum;
  };
}

// One call = the whole datasheet (spec): the rated payloads, the 20,000-pose survey, the DH
// tables, the volume's 200,000 poses. Joints without a limit get an effort limit of 300 N·m
// (N) and a velocity limit of 3 rad/s (m/s), so that every figure is computed.
Runner datasheet_runner(const Robot& robot) {
  RobotDescription d = robot.description();
  for (JointDescription& j : d.joints) {
    if (!j.actuator && !j.effort_limit) j.effort_limit = 300.0;
    if (!j.limits.velocity) j.limits.velocity = 3.0;
  }
  auto limited = std::make_shared<Robot>(d);
  return [limited](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      const Datasheet sheet = datasheet(*limited, ActuatorCatalog{});
      sum += sheet.reach_from_axis_m + sheet.payload.quoted.value.value_or(0.0);
    }
    return sum;
  };
}

// One call = what `payload` computes of the bundled 12 V SO-101's lift, hold and lower: the
// payload problem at its operating point (sizing/operating_point: its daisy chain's drop at the
// payload limit, the secant method's rounds of power analysis and governing limit) and every
// exact limit on it, or, `wired` false, the same of the arm and task with the supply's wiring
// left out: the fixed point's cost. The robot named is not used: the wiring is that arm's.
Runner operating_point_runner(bool wired) {
  const std::string dir = ARMCAP_ROBOTS_DIR;
  const ActuatorCatalog catalog = load_catalog(dir + "/actuators.json");
  RobotDescription d = load_robot(dir + "/so101_12v.json", &catalog).description();
  if (!wired) d.supply->output_resistance = 0.0, d.supply->chain.clear();
  auto robot = std::make_shared<Robot>(d);
  auto task =
      std::make_shared<Task>(load_task(dir + "/tasks/so101_12v_lift_hold_lower.json", robot.get()));
  auto samples =
      std::make_shared<TrajectorySamples>(sample_trajectory(task->trajectory, robot.get()));
  return [robot, task, samples, catalog](long long calls) {
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c) {
      const OperatingPayload op =
          payload_problem_at_operating_point(*robot, *task, catalog, *samples);
      const PayloadProblem& p = *op.problem;
      sum += exact_payload_limits(p.torques, p.samples, p.limits).governing().payload_kg;
    }
    return sum;
  };
}

// One call = one step of a bench log's replay (BAM's rollout, dynamics/bench_replay): a bundled
// XL330 log read once, then replayed under BAM's m6 (its Stribeck pow and exp, the quadratic
// budget) or m1 (Coulomb), calls / entries times. The robot named is not used.
Runner replay_runner(int model) {
  const std::string dir = ARMCAP_ROBOTS_DIR;
  const ActuatorCatalog catalog = load_catalog(dir + "/actuators.json");
  const BamParameters bam = read_bam_file(dir + "/bam/xl330/m" + std::to_string(model) + ".json");
  const BenchServo servo = bench_servo(*catalog.find("XL330-M288"), &bam);
  auto log = std::make_shared<BenchLog>(
      read_bench_log(dir + "/bench_logs/xl330/2026-01-15_10h29m47.json"));
  return [servo, log](long long calls) {
    double sum = 0.0;
    const auto entries = static_cast<long long>(log->entries.size());
    for (long long done = 0; done < calls; done += entries)
      sum += replay_bench_log(*log, servo, log->kp, *log->vin).mae;
    return sum;
  };
}

// One call = `simulate --goal` of the bundled SO-101 for 10 s: its pick and place (3.8 s, then
// the last pose held) followed through its five STS3215s' controllers at LeRobot's kp 16, with
// the task's 100 g. The robot named is not used.
Runner tracking_runner() {
  const std::string dir = ARMCAP_ROBOTS_DIR;
  const ActuatorCatalog catalog = load_catalog(dir + "/actuators.json");
  auto robot = std::make_shared<Robot>(load_robot(dir + "/so101.json", &catalog));
  const Task task = load_task(dir + "/tasks/so101_pick_place.json", robot.get());
  const TrajectorySamples samples = sample_trajectory(task.trajectory, robot.get());
  auto path = std::make_shared<GoalPath>(GoalPath{samples.t, samples.q});
  auto payload = std::make_shared<RigidBody>(task.payload.body);
  return [robot, path, payload](long long calls) {
    SimulationOptions options;
    options.duration = 10.0;
    options.relative_tolerance = options.absolute_tolerance = 1e-8;
    const DynamicsModel model(*robot);
    double sum = 0.0;
    for (long long c = 0; c < calls; ++c)
      sum += track_goal(model, *path, options, payload.get()).tool_max;
    return sum;
  };
}

}  // namespace

std::vector<JointVector> random_states(const Robot& robot, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<JointVector> states;
  for (std::size_t s = 0; s < count; ++s) {
    JointVector q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
      q(i) = std::uniform_real_distribution<double>(robot.joint(i).limits.lower,
                                                    robot.joint(i).limits.upper)(rng);
    states.push_back(q);
  }
  return states;
}

const std::vector<Kernel>& kernels() {
  static const std::vector<Kernel> all = {
      {"rnea", "inverse dynamics", rnea_runner},
      {"mass_matrix", "mass matrix (CRBA)", mass_matrix_runner},
      {"fk", "tool pose", fk_runner},
      {"trajectory", "trajectory sample (quintic)", trajectory_runner},
      {"jacobian", "geometric Jacobian", jacobian_runner},
      {"workspace", "workspace pose (grid walk)", workspace_runner},
      {"payload_exact", "exact payload limit, 10,000-sample trajectory",
       [](const Robot& r) { return payload_exact_runner(r); }, 200},
      {"payload_exact_bam", "exact payload limit, 10,000-sample trajectory, BAM m6 friction",
       [](const Robot& r) { return payload_exact_bam_runner(r); }, 200},
      {"payload_exact_fitted",
       "exact payload limit, 10,000-sample trajectory, limits 3 times the peak on MX-64s",
       payload_exact_fitted_runner, 200},
      {"payload_exact_bam_fitted",
       "the same with BAM m6 friction (the limits fitted to the arm without it)",
       [](const Robot& r) { return payload_exact_bam_runner(r, true); }, 200},
      {"rated_payload", "rated payload over the joint-limit box", rated_payload_runner, 5},
      {"time_optimal", "time-optimal timing, 1,000 grid points",
       [](const Robot& r) { return time_optimal_runner(r, TimingOptions{}.max_iterations); }, 200},
      {"sweep_design", "one design of a sweep, 200-sample task", sweep_design_runner, 20'000},
      {"time_optimal_1pass", "time-optimal timing, 1,000 grid points, one pass",
       [](const Robot& r) { return time_optimal_runner(r, 1); }, 200},
      {"time_optimal_constant_torque",
       "time-optimal timing, 1,000 grid points, constant torque and velocity limits",
       time_optimal_constant_torque_runner, 200},
      {"time_optimal_kinematic",
       "time-optimal timing, 1,000 grid points, velocity and acceleration limits only",
       time_optimal_kinematic_runner, 200},
      {"thermal", "heat of 10,000 cycles of a 1,000-sample task",
       [](const Robot& r) { return thermal_runner(r, false); }, 200},
      {"thermal_payload", "the same and its thermal payload (bisection)",
       [](const Robot& r) { return thermal_runner(r, true); }, 10},
      {"datasheet", "the datasheet (spec) with its 20,000-pose survey", datasheet_runner, 3},
      {"payload_wired", "payload at its operating point, the 12 V SO-101's daisy chain",
       [](const Robot&) { return operating_point_runner(true); }, 20},
      {"payload_unwired", "the same arm and task without the wiring",
       [](const Robot&) { return operating_point_runner(false); }, 20},
      {"replay_m6", "one step of a bench log's replay, BAM's m6 (1,201-entry XL330 log)",
       [](const Robot&) { return replay_runner(6); }, 12'010'000},
      {"replay_m1", "one step of a bench log's replay, BAM's m1",
       [](const Robot&) { return replay_runner(1); }, 12'010'000},
      {"track_goal", "the SO-101 following its pick and place for 10 s (simulate --goal)",
       [](const Robot&) { return tracking_runner(); }, 10},
      {"read_bench_log", "reading one 1,201-entry bench log (JSON, 254 kB)",
       [](const Robot&) {
         return [](long long calls) {
           double sum = 0.0;
           for (long long c = 0; c < calls; ++c)
             sum += read_bench_log(std::string(ARMCAP_ROBOTS_DIR) +
                                   "/bench_logs/xl330/2026-01-15_10h29m47.json")
                        .entries.size();
           return sum;
         };
       },
       200},
  };
  return all;
}

const Kernel* find_kernel(const std::string& name) {
  for (const auto& k : kernels())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace armcap::bench
