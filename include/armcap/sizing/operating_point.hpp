#pragma once
// The arm at its operating point: the servos at the voltages the supply's wiring leaves them
// while the arm makes the motion it is analysed on, carrying the payload it is analysed with.
// On a wired supply those voltages depend on the currents, so on the payload and the motion, and
// the payload limit and the fastest timing are fixed points: the payload m that the servos carry
// at the voltages they have while carrying m, the motion the servos make at the voltages they
// have while making it. Every analysis takes its robot from here, so that payload, timing, size,
// power, thermal and report see one arm.

#include <functional>
#include <memory>
#include <optional>

#include "armcap/capacity/payload_problem.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/time_optimal.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// Whether the task's supply (else the robot's) gives wiring whose voltage drop the analyses
/// must follow: an output resistance or a daisy chain.
bool supply_is_wired(const Robot& robot, const Task& task);

/// The robot with each servo at the supply's voltage (robot_at_supply) and, on a wired supply,
/// at the lowest voltage the wiring leaves it along `motion` carrying `payload_kg`
/// (actuator_at_lower_voltage). Throws as power_analysis does.
Robot robot_on_wiring(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                      const TrajectorySamples& motion, double payload_kg);

/// How close a fixed point is taken: the change of the payload (relative, and absolute in kg) or
/// of the duration (relative) between the last two rounds. Far below every figure printed, and
/// above the rounding of one analysis.
inline constexpr double kOperatingPointTolerance = 1e-9;
/// Rounds before a fixed point is given up (the wiring's drop is then too large for the servos:
/// NoAnswerError).
inline constexpr int kOperatingPointRounds = 30;

/// The task holding `pose` still for a second (two equal waypoints), carrying `kg` of `unit`'s
/// shape (its center of mass in the payload frame, its inertia per kilogram).
Task holding_task(const Task& task, const JointVector& pose, const Payload& unit, double kg);

/// The robot with its servos at the voltages they have holding `pose` still with `kg` of
/// `unit`'s shape (robot_on_wiring of holding_task, the robot's own supply), their own masses
/// added where the links leave them out: the arm a sag at that pose is worked on (servo_sag.hpp).
Robot robot_holding_pose(const Robot& robot, const ActuatorCatalog& catalog,
                         const JointVector& pose, const Payload& unit, double kg);

/// m with m = limit_at(m), by the secant method from m0 (limit_at falls with m, nearly linearly,
/// as a wiring's drop is linear in the currents); `rounds` counts the calls. NoAnswerError after
/// kOperatingPointRounds.
double payload_fixed_point(double m0, const std::function<double(double)>& limit_at, int& rounds);

/// The payload limit at its own operating point: m with m = limit(robot_on_wiring(m)), found by
/// the secant method from the limit at the task's payload, `limit` the payload limit of a robot
/// along `motion` (the governing exact limit, say). Without wiring, one call of `limit`.
struct WiredPayload {
  double payload_kg = 0.0;
  int rounds = 0;  // calls of `limit`
};
WiredPayload payload_fixed_point(const Robot& robot, const Task& task,
                                 const ActuatorCatalog& catalog, const TrajectorySamples& motion,
                                 const std::function<double(const Robot&)>& limit);

/// The payload problem of `task` along `motion` at its operating point: the robot at the
/// voltages its wiring leaves it while carrying the governing exact limit (payload_fixed_point
/// of exact_payload_limits), or at the supply's voltages without wiring (no limit solved then:
/// `limit.rounds` is 0). Every payload method runs on it.
struct OperatingPayload {
  std::shared_ptr<const PayloadProblem> problem;
  WiredPayload limit;
};
OperatingPayload payload_problem_at_operating_point(const Robot& robot, const Task& task,
                                                    const ActuatorCatalog& catalog,
                                                    const TrajectorySamples& motion);

/// The fastest timing at its own operating point: the motion that the servos make at the
/// voltages they have while making it, carrying `payload_kg` (fastest_motion on
/// robot_on_wiring, from the supply's voltages, until the duration settles). `robot` is the
/// robot the timing ran on.
struct WiredTiming {
  Robot robot;
  TimeOptimalTiming timing;
  int rounds = 0;
};
WiredTiming fastest_motion_on_wiring(const Robot& robot, const Task& task,
                                     const ActuatorCatalog& catalog, double payload_kg,
                                     const TimingOptions& options = {});

}  // namespace armcap
