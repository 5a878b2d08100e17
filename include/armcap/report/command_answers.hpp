#pragma once
// Each analysis command's question and answer, whoever asks it: the program's commands and the
// Python module build the same query, run the same analysis and print (or return) the same
// document, `armcap COMMAND --json`'s, from one builder here.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "armcap/capacity/payload_methods.hpp"
#include "armcap/capacity/payload_problem.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/dynamics/servo_sag.hpp"
#include "armcap/dynamics/simulate.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/io/validate.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/sweep.hpp"
#include "armcap/model/task.hpp"
#include "armcap/sizing/datasheet.hpp"
#include "armcap/sizing/operating_point.hpp"
#include "armcap/sizing/power.hpp"
#include "armcap/sizing/sizing.hpp"
#include "armcap/sizing/sizing_report.hpp"
#include "armcap/sizing/sweep.hpp"
#include "armcap/sizing/thermal.hpp"
#include "armcap/sizing/thermal_fit.hpp"
#include "armcap/trajectory/time_optimal.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// Which motion of a task an analysis takes (`--time-scale`, `--timing`, `--grid`): the task's
/// own timing stretched by a factor, or its fastest timing (armcap timing) for its payload.
struct MotionChoice {
  double time_scale = 1.0;
  bool optimal = false;
  int grid_points = 0;  // 0: the timing's own default (TimingOptions)
  const char* name() const { return optimal ? "optimal" : "task"; }
  TimingOptions options() const;
};

/// The motion `robot` makes of `task` as `choice` times it: the fastest timing at its operating
/// point (fastest_motion_on_wiring, the servos of `catalog` at the task's supply). ArgumentError
/// ("time_scale") where a time scale is asked of the fastest timing, which replaces the task's
/// own.
TrajectorySamples chosen_motion(const Robot& robot, const Task& task, const MotionChoice& choice,
                                const ActuatorCatalog& catalog);
/// One line for people saying which timing the motion has.
std::string motion_text(const MotionChoice& choice, const TrajectorySamples& motion);

// ---- validate --------------------------------------------------------------------------

struct ValidateQuery {
  std::vector<std::string> files;
  std::string catalog;  // for robot files; empty: the catalog beside each
  std::string robot;    // to check task files against; empty: the robot each names
  UrdfChain chain;      // of URDF and MJCF robots
  bool strict = false;  // warnings are errors
};
/// Each file checked (validate_file) and each robot linted (lint_robot); never throws for a bad
/// file, only for a bad `catalog` or `robot`.
std::vector<ValidationResult> validate_answer(const ValidateQuery& query);
nlohmann::json validate_document(const std::vector<ValidationResult>& results);

// ---- fk, jacobian, ik, accuracy --------------------------------------------------------

struct FkAnswer {
  JointVector q;
  Eigen::Isometry3d tool;                 // fkine's pose of the tool point
  std::vector<Eigen::Isometry3d> frames;  // every link frame, base to tool, where asked
};
FkAnswer fk_answer(const Robot& robot, const JointVector& q, bool frames);
nlohmann::json fk_document(const Robot& robot, const FkAnswer& a);

struct JacobianAnswer {
  std::string frame;  // "base" or "tool"
  JointVector q;
  Jacobian jacobian;
  JacobianAnalysis analysis;
  std::optional<Eigen::VectorXd> twist;  // J·q̇ for the joint rates given
  std::optional<TwistSolution> rates;    // the joint rates of the tool twist given
};
/// The geometric Jacobian in `frame` (jacob0 or jacobe) and its analysis, the tool twist of
/// joint rates `qd` and the joint rates of a tool twist `twist`, where given.
JacobianAnswer jacobian_answer(const Robot& robot, const JointVector& q, const std::string& frame,
                               const std::optional<JointVector>& qd,
                               const std::optional<Eigen::VectorXd>& twist);
nlohmann::json jacobian_document(const Robot& robot, const JacobianAnswer& a);

/// ik's options as text, as the program's --xyz, --units ("m", "cm", "mm": of xyz's plain
/// numbers), --pitch, --roll, --rpy and --q0 give them (empty: not given) and Python's keywords.
struct IkText {
  std::string xyz, units = "m", pitch, roll, rpy, q0;
};
struct IkQuestion {
  Eigen::Vector3d target;  // m, base frame
  IkOptions options;
};
/// The question those texts ask of `robot` (angles in degrees with `degrees`); errors name each
/// option as `prefix` + its name ("--xyz" for the program, "xyz" for a keyword).
IkQuestion ik_question(const Robot& robot, const IkText& text, bool degrees,
                       const std::string& prefix);
nlohmann::json ik_document(const Robot& robot, const Eigen::Vector3d& target,
                           const IkOptions& options, const IkResult& result);
/// What accuracy answers at a pose: the tool's error from the joints' resolution, and the sag
/// its servos' controllers leave under the arm's weight and `payload_kg` at the payload frame
/// (servo_sag.hpp), lifting and lowering into the pose; no sag, with the reason, where a joint
/// has no controlled servo.
struct AccuracyAnswer {
  JointVector q, resolution;
  AccuracyResult accuracy;
  double payload_kg = 0.0;
  std::optional<SagResult> lifting, lowering;
  std::string sag_reason;
  /// Each joint's firmware gain (the robot's, else the factory's) and its servo's stiffness at
  /// the voltage the hold leaves it (N·m/rad), where there is a sag.
  JointVector kp, stiffness;
  std::vector<bool> kp_from_robot;
};
/// The sag is worked on the servos at the voltages a hold of the pose leaves them
/// (robot_holding_pose: `catalog`'s entries at the supply, its wiring's drop).
AccuracyAnswer accuracy_answer(const Robot& robot, const JointVector& q,
                               const JointVector& resolution, double payload_kg,
                               const ActuatorCatalog& catalog);
/// JSON `sag`: {payload_kg, lifting, lowering}, each {joints_rad, tool_m} or null with its
/// `reason` (the joint that stalls); or null with `sag_reason`.
nlohmann::json accuracy_document(const Robot& robot, const AccuracyAnswer& a);

// ---- simulate --------------------------------------------------------------------------

/// simulate's options as text (--torque, --q0, --qd0, --duration, --dt, --step, --integrator;
/// empty q0, qd0: at rest at 0) and its numbers.
struct SimulateText {
  std::string torque, q0, qd0, duration = "1 s", dt = "0.01 s", step = "0.1 ms",
                               integrator = "dopri5";
  double rtol = 1e-10, atol = 1e-10;
  bool stop_at_limits = false;
};
struct SimulateQuestion {
  JointVector torque, q0, qd0;
  SimulationOptions options;
};
/// The question those texts ask of `robot`, errors naming options as ik_question's do.
SimulateQuestion simulate_question(const Robot& robot, const SimulateText& text, bool degrees,
                                   const std::string& prefix);
/// The motion under the question's constant torques.
SimulationResult simulate_answer(const Robot& robot, const SimulateQuestion& q);
/// `integrator` as the command names it ("dopri5", "rk4").
nlohmann::json simulate_document(const Robot& robot, const std::string& integrator,
                                 const SimulationResult& r);
/// The samples as CSV: t_s, q1.., qd1...
std::string simulation_csv(const SimulationResult& r);

// ---- dynamics ---------------------------------------------------------------------------

struct DynamicsAnswer {
  JointVector q, qd, qdd;
  Payload payload;  // mass 0: none
  JointVector tau, gravity, friction, rotor, motor;
  JointMatrix mass_matrix, coriolis;
};
/// Inverse dynamics at (q, q̇, q̈) with a payload in the last link's frame, and its terms.
DynamicsAnswer dynamics_answer(const Robot& robot, const JointVector& q, const JointVector& qd,
                               const JointVector& qdd, const Payload& payload);
nlohmann::json dynamics_document(const Robot& robot, const DynamicsAnswer& a);

// ---- trajectory ------------------------------------------------------------------------

struct TrajectoryAnswer {
  std::string task;
  TrajectorySamples samples;
  TrajectorySummary summary;
};
/// The task's motion, with `robot` (or none: a joint-space task alone) for its limits and a
/// Cartesian task's inverse kinematics.
TrajectoryAnswer trajectory_answer(const Task& task, const Robot* robot, double time_scale);
nlohmann::json trajectory_document(const TrajectoryAnswer& a);
/// The samples as CSV: t_s, q1.., qd1.., qdd1...
std::string trajectory_csv(const TrajectorySamples& s);

// ---- workspace -------------------------------------------------------------------------

struct WorkspaceAnswer {
  WorkspaceResult result;
  bool random = false;   // random poses, not a grid
  double seconds = 0.0;  // the sampling's wall time
  /// Where the default grid (`grid_asked` false) had more poses than a workspace visits, what
  /// was sampled instead; "" otherwise.
  std::string note;
};
/// Random poses drawn where the default grid has more poses than a workspace may visit (a
/// 5-joint arm's 50⁵ = 3.1·10⁸), so that the default runs on every arm.
inline constexpr long long kDefaultRandomPoses = 1'000'000;
/// The sampled workspace, and each file of `out` written by its extension: .csv every pose (x_m,
/// y_m, z_m, then each joint's value), .svg the xy, xz and yz projections; all or none, each
/// whole (OutputFile). ArgumentError ("out") for another extension.
/// `grid_asked` false: `options.grid` is the default, to be replaced by kDefaultRandomPoses random
/// poses where it has more poses than the limit (the note says so).
WorkspaceAnswer workspace_answer(const Robot& robot, WorkspaceOptions options, bool grid_asked,
                                 const std::vector<std::string>& out = {});
nlohmann::json workspace_document(const Robot& robot, const WorkspaceAnswer& a);

// ---- payload ---------------------------------------------------------------------------

struct PayloadQuery {
  std::string method = "exact";  // paper, increment, exact, optimize
  std::optional<PaperReading> reading;
  MotionChoice timing;
  /// The mass (kg) the joints' utilization is shown at, for every method, in place of the
  /// limit found (exact, optimize): the limit itself never depends on a mass given.
  std::optional<double> utilization_at;
  OptimizeSettings optimize;
};
struct PayloadAnswer {
  std::string method;
  MotionChoice timing;
  std::shared_ptr<const PayloadProblem> problem;
  std::variant<PaperPayload, IncrementPayload, ExactPayload, OptimizePayload> result;
  /// exact and optimize: every joint along the motion at the payload found, or (every method)
  /// at the query's utilization_at.
  std::optional<double> utilization_payload_kg;
  std::vector<JointUtilization> utilization;
};
/// The payload question on `robot` (as loaded) and `task`: the servos at the voltages the task's
/// supply and wiring leave them (from `catalog`), the motion `query.timing` chooses, the paper's
/// reading `query.reading` asks.
std::shared_ptr<const PayloadProblem> payload_problem(const Robot& robot, Task task,
                                                      const ActuatorCatalog& catalog,
                                                      const PayloadQuery& query);
/// The query's method on that problem.
PayloadAnswer payload_answer(std::shared_ptr<const PayloadProblem> problem,
                             const PayloadQuery& query, const PhaseProgress& progress = nullptr);
nlohmann::json payload_document(const PayloadAnswer& a);

// ---- size ------------------------------------------------------------------------------

struct SizeAnswer {
  Robot robot;  // at the task's supply
  Task task;
  MotionChoice timing;
  TrajectorySamples samples;
  TaskSizing sizing;
};
/// Each joint's servo from `catalog` for the task. NoActuatorFits where nothing fits a joint.
SizeAnswer size_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                       SizingObjective objective, const MotionChoice& timing);
nlohmann::json size_document(const SizeAnswer& a);

// ---- power -----------------------------------------------------------------------------

struct PowerAnswer {
  Robot robot;
  Task task;
  MotionChoice timing;
  TrajectorySamples samples;
  PowerResult result;
};
PowerAnswer power_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                         const MotionChoice& timing);
nlohmann::json power_document(const PowerAnswer& a);

// ---- thermal ---------------------------------------------------------------------------

struct ThermalAnswer {
  Robot robot;
  Task task;  // with the payload analysed
  MotionChoice timing;
  TrajectorySamples samples;
  ThermalResult result;
};
/// `payload_kg`, when given, in place of the task's payload mass.
ThermalAnswer thermal_answer(const Robot& robot, Task task, const ActuatorCatalog& catalog,
                             const ThermalOptions& options, const MotionChoice& timing,
                             std::optional<double> payload_kg);
nlohmann::json thermal_document(const ThermalAnswer& a);
/// The plot of the run (thermal --svg), titled with the payload analysed, which `--payload` may
/// have put in place of the one the task's name says.
std::string thermal_answer_svg(const ThermalAnswer& a);
/// Each cycle's winding temperature at its start and its highest, and the housing's, as CSV
/// (the trace ThermalOptions::trace keeps).
std::string thermal_trace_csv(const ThermalResult& r);

struct ThermalFitAnswer {
  std::string log;  // the log's path
  Actuator actuator;
  ElectricalModel motor;  // the actuator's, whose I²·R is the heat
  ThermalFit fit;
};
/// A servo's thermal network fitted to a logged test (read_thermal_log's CSV), the heat from the
/// electrical data of `catalog`'s actuator `actuator` (ArgumentError "actuator" where it has none
/// of that name).
ThermalFitAnswer thermal_fit_answer(const std::string& log, const std::string& actuator,
                                    const std::string& catalog);
nlohmann::json thermal_fit_document(const ThermalFitAnswer& a);

// ---- spec ------------------------------------------------------------------------------

/// The arm's datasheet (errors of the task's values named in `file`: the task's, else the
/// robot's), and where `markdown` is named, the datasheet written there as Markdown with the
/// workspace plot beside it (spec_plot_path), both whole or neither.
Datasheet spec_answer(const Robot& robot, const ActuatorCatalog& catalog,
                      const DatasheetOptions& options, const std::string& file,
                      const std::string& markdown = "");
/// The plot written beside the Markdown file: "sheet.md" -> "sheet_workspace.svg".
std::string spec_plot_path(const std::string& markdown);

// ---- timing ----------------------------------------------------------------------------

struct TimingAnswer {
  Robot robot;  // on the task's wiring
  Task task;
  double payload_kg = 0.0;
  TimeOptimalTiming result;
  double grid_error = 0.0;  // NaN where not estimated
};
/// The fastest timing of the task's path with `payload_kg` (the task's, where not given).
TimingAnswer timing_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                           std::optional<double> payload_kg, const TimingOptions& options);
nlohmann::json timing_document(const TimingAnswer& a);
/// The re-timed motion as CSV: t, s, q, q̇, q̈ and the active limit at every sample.
std::string timing_csv(const TimeOptimalTiming& r);

// ---- sweep -----------------------------------------------------------------------------

/// The designs of the sweep `spec` describes, its robot, task and catalog loaded from the files
/// it names.
SweepEvaluator sweep_evaluator(const SweepSpec& spec);

}  // namespace armcap
