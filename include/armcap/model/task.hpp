#pragma once
// A task: the motion the arm must make, the payload it carries and the limits it must keep.
// All values SI, joint values in rad (revolute) or m (prismatic).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "armcap/model/robot.hpp"
#include "armcap/model/supply.hpp"
#include "armcap/model/thermal_network.hpp"

namespace armcap {

/// The most values one sampled motion may hold, samples times joints (100,000 samples of a
/// 6-joint arm): every command analyses the largest motion within 10 s on two cores
/// (reports/BENCHMARKS.md, "Largest inputs").
inline constexpr long long kMaxJointSamples = 600'000;
/// The most samples a motion of `joints` joints may have.
long long max_samples(std::size_t joints);
/// The longest motion (s), the upper end of a time's accepted range.
inline constexpr double kMaxDuration = 1e6;

enum class TrajectorySpace { Joint, Cartesian };
/// Rest-to-rest cubic, quintic or trapezoidal segments; one cubic spline through every
/// waypoint (continuous velocity and acceleration, at rest at both ends); or linear segments
/// through via points joined by parabolic blends (Corke's mstraj: continuous velocity, passing
/// near the via points, at rest at both ends).
enum class TrajectoryProfile { Cubic, Quintic, Trapezoidal, Spline, Blended };

/// The length of a hold in a trapezoid timed by its limits where the task states none
/// ("hold_time"): a moment, so that the hold is a segment of its own.
inline constexpr double kUnstatedHold = 1e-3;  // s

struct TrajectorySpec {
  TrajectorySpace space = TrajectorySpace::Joint;
  TrajectoryProfile profile = TrajectoryProfile::Quintic;
  /// Joint-space: one value per joint. Cartesian: tool position x, y, z (m).
  std::vector<std::vector<double>> waypoints;
  std::vector<double> durations;         // s, one per segment (empty when limits are given)
  std::vector<double> max_velocity;      // trapezoidal: one value, or one per joint
  std::vector<double> max_acceleration;  // trapezoidal: one value, or one per joint
  /// Trapezoidal timed by the limits: the length of each hold (a segment between two equal
  /// waypoints, which the limits would time at 0 s), one value for every hold or one per hold
  /// in order; empty: kUnstatedHold.
  std::vector<double> hold_time;  // s
  /// Cubic and quintic: velocities (and, quintic, accelerations) at every waypoint, one list per
  /// waypoint; empty: at rest at every waypoint. Given for time scale 1 (re-timing by k divides
  /// them by k and k²).
  std::vector<std::vector<double>> velocities, accelerations;
  std::optional<int> samples_per_segment;
  std::optional<double> dt;  // s
  /// Blended ("mstraj"): the duration of each parabolic blend, at most the shortest segment's.
  std::optional<double> blend_time;  // s
  /// Cartesian: joint values near which the first waypoint's IK solution is taken (the branch
  /// kept along the lines); default: the first solution within the joint limits.
  std::optional<std::vector<double>> initial_joints;
  /// Cartesian, for arms whose pitching wrist moves the tool point: the pitch θ2 + θ3 + θ4 held
  /// along the lines (rad).
  std::optional<double> wrist_pitch;
  /// How the motion repeats (the task's "cycle"): after it the arm holds its last pose at rest
  /// for this long (s), which RMS torques and currents over the cycle count. Not time scaled.
  double rest = 0.0;
  /// The task's "allow_outside_limits": a motion leaving the joints' position limits is
  /// analysed (with a note) instead of refused (speed limits are checked as ever).
  bool allow_outside_limits = false;
};

/// The fastest rest-to-rest trapezoid over a distance within |q̇| ≤ vmax, |q̈| ≤ amax
/// (triangular when vmax is not reached): its duration (Corke: lspb).
double trapezoid_duration(double distance, double vmax, double amax);

/// Each segment's duration before any time scaling: as given, or, for a trapezoid timed by its
/// limits, the slowest joint's fastest trapezoid (a segment that does not move takes 1 ms).
std::vector<double> segment_durations(const TrajectorySpec& spec);

/// Whether every segment of the motion starts and ends at rest: Cartesian lines, trapezoids, and
/// cubics and quintics without given waypoint velocities or accelerations.
bool stops_at_every_waypoint(const TrajectorySpec& spec);

/// Each segment's duration with the motion stretched by `time_scale`: a hold (a segment between
/// equal waypoints of a motion that stops at every waypoint) keeps its length, a wait the task
/// states rather than a motion to speed up or slow down, as the fastest timing keeps it.
std::vector<double> scaled_segment_durations(const TrajectorySpec& spec, double time_scale);

/// The motion's duration and sample count with every duration multiplied by `time_scale`,
/// computed without sampling, so that a request too large is refused before any work.
struct SamplingPlan {
  double duration = 0.0;  // s
  long long samples = 0;
};
SamplingPlan sampling_plan(const TrajectorySpec& spec, double time_scale = 1.0);

struct PayloadSpec {
  RigidBody body;  // in the last link frame
  /// The body the arm carries, or nullptr for a task without a payload (zero mass).
  const RigidBody* carried() const { return body.mass > 0.0 ? &body : nullptr; }
};

/// How the `paper` payload method reads seed 001's Listing 1 (see payload.hpp).
enum class PaperReading { AsPrinted, Cumulative };

/// The most masses a stepping search may try (search.max / search.increment).
inline constexpr double kMaxSearchSteps = 1e5;
/// Upper bound on the work of one stepping search, steps × samples × joints: about 1 s on one
/// core (reports/BENCHMARKS.md, "Largest inputs"), so a fine increment over a long motion is
/// refused before it starts instead of running for minutes, and a report, which runs two
/// searches, stays within 10 s.
inline constexpr double kMaxSteppingJointEvaluations = 2e7;

struct SearchSpec {
  double increment = 0.05;  // kg
  double max = 5.0;         // kg
  PaperReading paper_reading = PaperReading::AsPrinted;
};

struct Task {
  std::string file;  // where it was loaded from, for messages
  std::string name;
  std::string source;
  std::optional<std::string> robot_file;  // resolved path, when the task names its robot
  TrajectorySpec trajectory;
  PayloadSpec payload;
  std::vector<double> torque_limits;  // N·m (N for prismatic); empty: from the actuators
  std::vector<int> check_joints;      // 1-based; empty: all joints
  double safety_factor = 1.0;         // as given; sets both factors below unless they are given
  /// Peak limits (the torque-speed envelope, or the task's torque_limits) are divided by
  /// peak_factor, continuous limits (the rated torque) by continuous_factor.
  double peak_factor = 1.0;
  double continuous_factor = 1.0;
  /// Also hold each checked joint's RMS torque over the motion to its actuator's continuous
  /// rating (divided by the safety factor).
  bool check_rms = false;
  SearchSpec search;
  /// The supply the task runs from, when it gives one (else the robot's).
  std::optional<Supply> supply;
  /// °C, the air around the arm, when the task gives it (else the robot's).
  std::optional<double> ambient_temperature;
};

/// The task carrying `kg` of its payload's shape (its centre of mass; its inertia in proportion,
/// none where it gives no mass), or the task as it is where `kg` is not given: every analysis's
/// `--payload`, and the operating point's rounds.
Task task_carrying(const Task& task, std::optional<double> kg);

/// The air the task runs in (°C): the task's, else the robot's (`robot_ambient`), else 25 °C.
inline double ambient_temperature(const Task& task, std::optional<double> robot_ambient) {
  return task.ambient_temperature.value_or(robot_ambient.value_or(kDefaultAmbientCelsius));
}

}  // namespace armcap
