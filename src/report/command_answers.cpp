// Each analysis command's query, run, and document.

#include "armcap/report/command_answers.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "armcap/capacity/fastest_motion.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/christoffel.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/dynamics/robot_lint.hpp"
#include "armcap/io/argument_values.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/io/thermal_log.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/report/datasheet_tables.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/report/result_json.hpp"

namespace armcap {

TimingOptions MotionChoice::options() const {
  TimingOptions o;
  o.grid_points = grid_points;
  return o;
}

TrajectorySamples chosen_motion(const Robot& robot, const Task& task, const MotionChoice& choice,
                                const ActuatorCatalog& catalog) {
  if (!choice.optimal)
    return in_file(task.file,
                   [&] { return sample_trajectory(task.trajectory, &robot, choice.time_scale); });
  if (choice.time_scale != 1.0)
    throw ArgumentError("time_scale",
                        "stretches the task's own timing, which --timing optimal replaces");
  return fastest_motion_on_wiring(robot, task, catalog, task.payload.body.mass, choice.options())
      .timing.motion;
}

std::string motion_text(const MotionChoice& choice, const TrajectorySamples& motion) {
  if (choice.optimal)
    return "timing: the fastest within the limits for the task's payload (armcap timing), " +
           fixed(motion.duration, 4) + " s";
  return "timing: the task's own" +
         (choice.time_scale != 1.0 ? std::string(", stretched by ") + fixed(choice.time_scale, 3)
                                   : std::string()) +
         ", " + fixed(motion.duration, 4) + " s";
}

// ---- validate --------------------------------------------------------------------------

std::vector<ValidationResult> validate_answer(const ValidateQuery& query) {
  std::unique_ptr<ActuatorCatalog> catalog;
  if (!query.catalog.empty())
    catalog = std::make_unique<ActuatorCatalog>(load_catalog(query.catalog));
  std::unique_ptr<Robot> robot;
  std::unique_ptr<ActuatorCatalog> robot_catalog;  // beside the robot, for its tasks' supplies
  if (!query.robot.empty()) {
    robot = std::make_unique<Robot>(load_robot(query.robot, catalog.get(), nullptr, query.chain));
    if (!catalog)
      robot_catalog = std::make_unique<ActuatorCatalog>(catalog_if_any(query.robot, ""));
  }
  std::vector<ValidationResult> results;
  for (const auto& f : query.files) {
    ValidationResult r =
        validate_file(f, catalog.get(), robot.get(), query.chain, robot_catalog.get());
    if (r.robot) {
      for (const std::string& w : lint_robot(*r.robot)) r.warnings.push_back(f + ": " + w);
      for (const std::string& s : superseded_limits(*r.robot)) r.notes.push_back(s);
    }
    if (query.strict && !r.warnings.empty()) {
      r.errors.insert(r.errors.end(), r.warnings.begin(), r.warnings.end());
      r.warnings.clear();
      r.ok = false;
    }
    results.push_back(std::move(r));
  }
  return results;
}

nlohmann::json validate_document(const std::vector<ValidationResult>& results) {
  nlohmann::json out = {{"files", nlohmann::json::array()}};
  for (const auto& r : results)
    out["files"].push_back({{"file", r.file},
                            {"kind", file_kind_name(r.kind)},
                            {"ok", r.ok},
                            {"errors", r.errors},
                            {"warnings", r.warnings},
                            {"lumped", r.lumped},
                            {"notes", r.notes}});
  return out;
}

// ---- fk, jacobian, ik, accuracy --------------------------------------------------------

FkAnswer fk_answer(const Robot& robot, const JointVector& q, bool frames) {
  return {q, fkine(robot, q), frames ? link_frames(robot, q) : std::vector<Eigen::Isometry3d>{}};
}

nlohmann::json fk_document(const Robot& robot, const FkAnswer& a) {
  nlohmann::json out = {{"robot", robot.name()},
                        {"q", vector_json(a.q)},
                        {"position", vector_json(a.tool.translation())},
                        {"rotation", matrix_json(a.tool.linear())},
                        {"rpy", vector_json(rotation_to_rpy(a.tool.linear()))},
                        {"transform", matrix_json(a.tool.matrix())}};
  if (!a.frames.empty()) {
    out["frames"] = nlohmann::json::array();
    for (const auto& f : a.frames) out["frames"].push_back(matrix_json(f.matrix()));
  }
  return out;
}

JacobianAnswer jacobian_answer(const Robot& robot, const JointVector& q, const std::string& frame,
                               const std::optional<JointVector>& qd,
                               const std::optional<Eigen::VectorXd>& twist) {
  if (frame != "base" && frame != "tool")
    throw ArgumentError("frame", "must be base or tool, got " + quoted_value(frame));
  JacobianAnswer a{frame, q, frame == "tool" ? jacobe(robot, q) : jacob0(robot, q), {}, {}, {}};
  a.analysis = analyze_jacobian(a.jacobian);
  if (qd) {
    robot.check_joint_vector(*qd, "qd");
    a.twist = a.jacobian * *qd;
  }
  if (twist) a.rates = resolved_rates(a.jacobian, *twist);
  return a;
}

nlohmann::json jacobian_document(const Robot& robot, const JacobianAnswer& a) {
  const JacobianAnalysis& j = a.analysis;
  nlohmann::json out = {{"robot", robot.name()},
                        {"frame", a.frame},
                        {"q", vector_json(a.q)},
                        {"jacobian", matrix_json(a.jacobian)},
                        {"rank", j.rank},
                        {"position_only", j.position_only},
                        {"singular_values", vector_json(j.singular_values)},
                        {"full_singular_values", vector_json(j.full_singular_values)},
                        {"manipulability", j.manipulability},
                        {"condition_number", optional_number(j.condition_number)},
                        {"singular", j.singular},
                        {"singular_tolerance", kSingularTolerance}};
  if (a.twist) out["twist"] = vector_json(*a.twist);
  if (a.rates) {
    out["qd"] = vector_json(a.rates->qd);
    out["achieved_twist"] = vector_json(a.rates->achieved);
    out["residual"] = vector_json(a.rates->residual);
    out["damping"] = a.rates->damping;
  }
  return out;
}

IkQuestion ik_question(const Robot& robot, const IkText& text, bool degrees,
                       const std::string& prefix) {
  const auto name = [&](const char* option) { return prefix + option; };
  if (text.units != "m" && text.units != "cm" && text.units != "mm")
    throw InputError("", name("units"), "must be m, cm or mm, got " + quoted_value(text.units));
  const double scale = text.units == "mm" ? 1e-3 : text.units == "cm" ? 1e-2 : 1.0;
  IkQuestion q{parse_quantity_list(text.xyz, Dimension::Length, 3, name("xyz").c_str(), scale), {}};
  if (!text.pitch.empty())
    q.options.wrist_pitch =
        parse_joint_value(text.pitch, JointType::Revolute, degrees, name("pitch").c_str());
  if (!text.roll.empty())
    q.options.wrist_roll =
        parse_joint_value(text.roll, JointType::Revolute, degrees, name("roll").c_str());
  if (!text.rpy.empty())  // angles as for the pitch: radians, degrees, or with their unit
    q.options.orientation = rpy_to_rotation(parse_quantity_list(
        text.rpy, Dimension::Angle, 3, name("rpy").c_str(), degrees ? kPi / 180.0 : 1.0));
  if (!text.q0.empty())
    q.options.current = parse_joint_list(text.q0, robot, degrees, name("q0").c_str());
  return q;
}

nlohmann::json ik_document(const Robot& robot, const Eigen::Vector3d& target,
                           const IkOptions& options, const IkResult& result) {
  nlohmann::json out = {{"robot", robot.name()},
                        {"target", vector_json(target)},
                        {"method", result.method},
                        {"notes", result.notes}};
  out["solutions"] = nlohmann::json::array();
  for (const auto& s : result.solutions) {
    out["solutions"].push_back({{"q", vector_json(s.q)},
                                {"residual", s.residual},
                                {"within_limits", s.within_limits},
                                {"branch", s.branch}});
    if (options.orientation || options.wrist_pitch)
      out["solutions"].back()["orientation_residual"] = s.orientation_residual;
  }
  return out;
}

AccuracyAnswer accuracy_answer(const Robot& robot, const JointVector& q,
                               const JointVector& resolution, double payload_kg,
                               const ActuatorCatalog& catalog) {
  AccuracyAnswer a;
  a.q = q;
  a.resolution = resolution;
  a.accuracy = position_accuracy(robot, q, resolution);
  a.payload_kg = payload_kg;
  for (int i = 0; i < robot.dof() && a.sag_reason.empty(); ++i)
    servo_drive(robot, i, &a.sag_reason);
  if (!a.sag_reason.empty()) {
    a.sag_reason = "no sag: " + a.sag_reason;
    return a;
  }
  // The servos at the voltages holding the pose leaves them, their own masses where the links
  // leave them out, as spec's sag takes them.
  Payload unit;
  unit.mass = 1.0;
  const Robot held = robot_holding_pose(robot, catalog, q, unit, payload_kg);
  const DynamicsModel model(held);
  a.kp = a.stiffness = JointVector::Zero(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const auto d = servo_drive(held, i);
    a.kp(i) = d->kp;
    a.stiffness(i) = d->stiffness();
    a.kp_from_robot.push_back(d->kp_from_robot);
  }
  Payload payload;
  payload.mass = payload_kg;
  const Payload* carried = payload_kg > 0.0 ? &payload : nullptr;
  a.lifting = servo_sag(model, q, Arrival::Lifting, carried);
  a.lowering = servo_sag(model, q, Arrival::Lowering, carried);
  return a;
}

nlohmann::json accuracy_document(const Robot& robot, const AccuracyAnswer& a) {
  const AccuracyResult& r = a.accuracy;
  const auto axes = [](const Eigen::Vector3d& v, double norm) {
    return nlohmann::json{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}, {"norm", norm}};
  };
  const auto sag = [](const SagResult& s) -> nlohmann::json {
    if (!s.held) return {{"joints_rad", nullptr}, {"tool_m", nullptr}, {"reason", s.reason}};
    return {{"joints_rad", vector_json(s.error)},
            {"tool_m", s.tool_distance},
            {"tool_offset_m", vector_json(s.tool_offset)},
            {"motor_torque_Nm", vector_json(s.motor_torque)}};
  };
  nlohmann::json doc = {{"robot", robot.name()},
                        {"q", vector_json(a.q)},
                        {"resolution", vector_json(a.resolution)},
                        {"nominal", vector_json(r.nominal)},
                        {"corners", r.corners},
                        {"worst", axes(r.worst_axis, r.worst_norm)},
                        {"worst_corner", vector_json(r.worst_corner)},
                        {"rms", axes(r.rms_axis, r.rms_norm)},
                        {"linear_estimate", axes(r.linear_axis, r.linear_norm)},
                        {"sag", nullptr}};
  if (a.lifting)
    doc["sag"] = {{"payload_kg", a.payload_kg},
                  {"kp", vector_json(a.kp)},
                  {"stiffness_Nm_per_rad", vector_json(a.stiffness)},
                  {"lifting", sag(*a.lifting)},
                  {"lowering", sag(*a.lowering)}};
  else
    doc["sag_reason"] = a.sag_reason;
  return doc;
}

// ---- simulate --------------------------------------------------------------------------

SimulateQuestion simulate_question(const Robot& robot, const SimulateText& text, bool degrees,
                                   const std::string& prefix) {
  const auto name = [&](const char* option) { return prefix + option; };
  const int n = robot.dof();
  SimulateQuestion q;
  q.torque =
      parse_joint_list(text.torque, robot, degrees, name("torque").c_str(), JointQuantity::Effort);
  q.q0 = text.q0.empty() ? JointVector::Zero(n)
                         : parse_joint_list(text.q0, robot, degrees, name("q0").c_str());
  q.qd0 = text.qd0.empty() ? JointVector::Zero(n)
                           : parse_joint_list(text.qd0, robot, degrees, name("qd0").c_str(),
                                              JointQuantity::Rate);
  if (text.integrator != "dopri5" && text.integrator != "rk4")
    throw InputError("", name("integrator"),
                     "must be dopri5 or rk4, got " + quoted_value(text.integrator));
  SimulationOptions& o = q.options;
  o.duration = parse_quantity_argument(text.duration, Dimension::Time, name("duration").c_str());
  o.output_interval = parse_quantity_argument(text.dt, Dimension::Time, name("dt").c_str());
  o.fixed_step = parse_quantity_argument(text.step, Dimension::Time, name("step").c_str());
  o.integrator = text.integrator == "rk4" ? Integrator::RungeKutta4 : Integrator::DormandPrince45;
  o.relative_tolerance = text.rtol;
  o.absolute_tolerance = text.atol;
  o.stop_at_limits = text.stop_at_limits;
  return q;
}

SimulationResult simulate_answer(const Robot& robot, const SimulateQuestion& q) {
  return simulate(DynamicsModel(robot), q.q0, q.qd0, constant_torque(q.torque), q.options);
}

nlohmann::json simulate_document(const Robot& robot, const std::string& integrator,
                                 const SimulationResult& r) {
  nlohmann::json out = {{"robot", robot.name()},
                        {"integrator", integrator},
                        {"steps", r.steps},
                        {"stopped_at_limit", r.stopped_at_limit},
                        {"stop_reason", r.stop_reason},
                        {"t", r.t}};
  out["q"] = nlohmann::json::array();
  out["qd"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    out["q"].push_back(vector_json(r.q[k]));
    out["qd"].push_back(vector_json(r.qd[k]));
  }
  out["final"] = {
      {"t", r.t.back()}, {"q", vector_json(r.q.back())}, {"qd", vector_json(r.qd.back())}};
  return out;
}

std::string simulation_csv(const SimulationResult& r) {
  const Eigen::Index n = r.q.empty() ? 0 : r.q.front().size();
  std::ostringstream csv;
  csv.precision(12);
  csv << "t_s";
  for (Eigen::Index i = 0; i < n; ++i) csv << ",q" << i + 1;
  for (Eigen::Index i = 0; i < n; ++i) csv << ",qd" << i + 1;
  csv << '\n';
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    csv << r.t[k];
    for (Eigen::Index i = 0; i < n; ++i) csv << ',' << r.q[k](i);
    for (Eigen::Index i = 0; i < n; ++i) csv << ',' << r.qd[k](i);
    csv << '\n';
  }
  return csv.str();
}

// ---- dynamics ---------------------------------------------------------------------------

DynamicsAnswer dynamics_answer(const Robot& robot, const JointVector& q, const JointVector& qd,
                               const JointVector& qdd, const Payload& payload) {
  DynamicsAnswer a{q, qd, qdd, payload, {}, {}, {}, {}, {}, {}, {}};
  const Payload* p = payload.mass > 0.0 ? &payload : nullptr;
  const DynamicsModel model(robot);
  DynamicsData data;
  a.tau = rnea(model, data, q, qd, qdd, p);
  crba(model, data, q, a.mass_matrix, p);
  a.coriolis = coriolis_matrix(model, q, qd, p);
  a.gravity = gravity_torque(model, data, q, p);
  a.friction = friction_torque(model, qd);
  a.rotor = rotor_inertia_torque(model, qdd);
  a.motor = motor_torques(model, qd, qdd, a.tau);
  return a;
}

nlohmann::json dynamics_document(const Robot& robot, const DynamicsAnswer& a) {
  return {{"robot", robot.name()},
          {"q", vector_json(a.q)},
          {"qd", vector_json(a.qd)},
          {"qdd", vector_json(a.qdd)},
          {"payload_kg", a.payload.mass},
          {"payload_com", vector_json(a.payload.com)},
          {"tau", vector_json(a.tau)},
          {"mass_matrix", matrix_json(a.mass_matrix)},
          {"coriolis", matrix_json(a.coriolis)},
          {"coriolis_torque", vector_json(a.coriolis * a.qd)},
          {"gravity", vector_json(a.gravity)},
          {"friction", vector_json(a.friction)},
          {"rotor_inertia_torque", vector_json(a.rotor)},
          {"motor_torque", vector_json(a.motor)},
          {"gearbox_friction", vector_json(a.motor - a.tau)}};
}

// ---- trajectory ------------------------------------------------------------------------

TrajectoryAnswer trajectory_answer(const Task& task, const Robot* robot, double time_scale) {
  TrajectoryAnswer a;
  a.task = task.name;
  a.samples =
      in_file(task.file, [&] { return sample_trajectory(task.trajectory, robot, time_scale); });
  a.summary = summarize(a.samples);
  return a;
}

nlohmann::json trajectory_document(const TrajectoryAnswer& a) {
  const TrajectorySamples& s = a.samples;
  nlohmann::json violation = nullptr;
  if (s.first_violation) {
    const auto& v = *s.first_violation;
    violation = {{"sample", v.sample}, {"t", v.t},         {"joint", v.joint + 1},
                 {"what", v.what},     {"value", v.value}, {"limit", v.limit}};
  }
  return {{"task", a.task},
          {"duration", s.duration},
          {"segment_durations", s.durations},
          {"samples", s.t.size()},
          {"t", vector_json(s.t)},
          {"q", matrix_json(s.q.transpose())},
          {"qd", matrix_json(s.qd.transpose())},
          {"qdd", matrix_json(s.qdd.transpose())},
          {"peak_speed", vector_json(a.summary.peak_speed)},
          {"peak_acceleration", vector_json(a.summary.peak_acceleration)},
          {"first_violation", violation}};
}

std::string trajectory_csv(const TrajectorySamples& s) {
  std::ostringstream csv;
  csv.precision(12);
  const auto n = s.q.rows();
  csv << "t_s";
  for (const char* name : {"q", "qd", "qdd"})
    for (Eigen::Index j = 0; j < n; ++j) csv << ',' << name << j + 1;
  csv << '\n';
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    csv << s.t(k);
    for (const Eigen::MatrixXd* m : {&s.q, &s.qd, &s.qdd})
      for (Eigen::Index j = 0; j < n; ++j) csv << ',' << (*m)(j, k);
    csv << '\n';
  }
  return csv.str();
}

// ---- workspace -------------------------------------------------------------------------

namespace {

// Writes every sampled pose as CSV rows, after the header.
PoseVisitor workspace_csv_rows(std::ostream& out, const Robot& robot) {
  out.precision(9);
  out << "x_m,y_m,z_m";
  for (int i = 0; i < robot.dof(); ++i)
    out << ",q" << i + 1 << (robot.joint(i).type == JointType::Revolute ? "_rad" : "_m");
  out << '\n';
  return [&out](const Eigen::Vector3d& p, const JointVector& q) {
    out << p.x() << ',' << p.y() << ',' << p.z();
    for (int i = 0; i < q.size(); ++i) out << ',' << q(i);
    out << '\n';
  };
}

}  // namespace

WorkspaceAnswer workspace_answer(const Robot& robot, WorkspaceOptions options, bool grid_asked,
                                 const std::vector<std::string>& out) {
  const auto ends_with = [](const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::string csv, svg;
  for (const std::string& f : out) {
    std::string* kind = ends_with(f, ".csv") ? &csv : ends_with(f, ".svg") ? &svg : nullptr;
    if (!kind)
      throw ArgumentError(
          "out", quoted_value(f) + ": the file type comes from the extension, .csv or .svg");
    if (!kind->empty())
      throw ArgumentError("out", quoted_value(f) + " and " + quoted_value(*kind) +
                                     ": one file of each type (.csv, .svg)");
    *kind = f;
  }
  // Points stream into a temporary file renamed at the end, so an error leaves no partial file.
  std::unique_ptr<OutputFile> points;
  PoseVisitor visit;
  if (!csv.empty()) {
    points = std::make_unique<OutputFile>(csv);
    visit = workspace_csv_rows(points->stream(), robot);
  }
  WorkspaceAnswer a;
  const double grid_poses = std::pow(static_cast<double>(options.grid), robot.dof());
  const long long limit = csv.empty() ? kMaxWorkspacePoses : kMaxVisitedPoses;
  if (!grid_asked && options.random == 0 && options.grid_per_joint.empty() &&
      grid_poses > static_cast<double>(limit)) {
    options.random = std::min(kDefaultRandomPoses, limit);
    a.note = "the default grid of " + std::to_string(options.grid) + " values per joint has " +
             scientific(grid_poses, 2) + " poses, more than the " + std::to_string(limit) +
             " a workspace visits: " + std::to_string(options.random) +
             " random poses instead (--samples N or --random M to choose)";
  }
  a.random = options.random > 0;
  const auto start = std::chrono::steady_clock::now();
  a.result = sample_workspace(robot, options, visit);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::unique_ptr<OutputFile> plot;
  if (!svg.empty()) {
    plot = std::make_unique<OutputFile>(svg);
    plot->stream() << workspace_projections_svg(a.result, robot.name());
  }
  std::vector<OutputFile*> outputs;
  for (OutputFile* f : {points.get(), plot.get()})
    if (f) outputs.push_back(f);
  commit_all(outputs);
  return a;
}

nlohmann::json workspace_document(const Robot& robot, const WorkspaceAnswer& a) {
  nlohmann::json out = workspace_json(a.result);
  out["robot"] = robot.name();
  out["sampling"] = a.random ? "random" : "grid";
  out["seconds"] = a.seconds;
  return out;
}

// ---- size ------------------------------------------------------------------------------

SizeAnswer size_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                       SizingObjective objective, const MotionChoice& timing) {
  const TrajectorySamples motion = chosen_motion(robot, task, timing, catalog);
  SizeAnswer a{robot_on_wiring(robot, task, catalog, motion, task.payload.body.mass),
               task,
               timing,
               motion,
               {}};
  a.sizing = size_task(a.robot, task, a.samples, catalog, objective);
  return a;
}

// Where the servos are described at different voltages and no supply takes them at one
// (mixed_voltages_warning): the document says so beside its own warnings, as the text does.
namespace {
void add_voltage_warning(nlohmann::json& doc, const Robot& robot, const Task& task) {
  const auto w = mixed_voltages_warning(robot, &task);
  if (!w) return;
  if (!doc.contains("warnings")) doc["warnings"] = nlohmann::json::array();
  doc["warnings"].push_back(*w);
}
}  // namespace

nlohmann::json size_document(const SizeAnswer& a) {
  nlohmann::json out = sizing_json(a.sizing, a.robot, a.samples);
  out["robot"] = a.robot.name();
  out["task"] = a.task.name;
  out["time_scale"] = a.timing.time_scale;
  out["timing"] = a.timing.name();
  add_voltage_warning(out, a.robot, a.task);
  return out;
}

// ---- power -----------------------------------------------------------------------------

PowerAnswer power_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                         const MotionChoice& timing) {
  PowerAnswer a{robot, task, timing, chosen_motion(robot, task, timing, catalog), {}};
  a.result = in_file(task.file, [&] { return power_analysis(robot, task, a.samples, catalog); });
  return a;
}

nlohmann::json power_document(const PowerAnswer& a) {
  nlohmann::json out = power_json(a.result, a.robot);
  out["robot"] = a.robot.name();
  out["task"] = a.task.name;
  out["time_scale"] = a.timing.time_scale;
  out["timing"] = a.timing.name();
  out["payload_kg"] = a.task.payload.body.mass;
  out["motion_s"] = a.samples.duration;  // the motion alone; cycle_s adds the task's rest
  add_voltage_warning(out, a.robot, a.task);
  return out;
}

// ---- thermal ---------------------------------------------------------------------------

ThermalAnswer thermal_answer(const Robot& robot, Task task, const ActuatorCatalog& catalog,
                             const ThermalOptions& options, const MotionChoice& timing,
                             std::optional<double> payload_kg) {
  task = task_carrying(task, payload_kg);
  ThermalAnswer a{robot, task, timing, chosen_motion(robot, task, timing, catalog), {}};
  a.result = in_file(task.file,
                     [&] { return thermal_analysis(robot, a.task, a.samples, catalog, options); });
  return a;
}

std::string thermal_answer_svg(const ThermalAnswer& a) {
  return thermal_svg(a.result, a.robot,
                     a.robot.name() + ", " + a.task.name + ": carrying " +
                         fixed(a.task.payload.body.mass, 4) + " kg");
}

nlohmann::json thermal_document(const ThermalAnswer& a) {
  nlohmann::json out = thermal_json(a.result, a.robot);
  out["motion_s"] = a.samples.duration;  // the motion alone; cycle_s adds the task's rest
  out["robot"] = a.robot.name();
  out["task"] = a.task.name;
  add_voltage_warning(out, a.robot, a.task);
  return out;
}

std::string thermal_trace_csv(const ThermalResult& r) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "cycle,t_s";
  for (std::size_t j = 0; j < r.joints.size(); ++j)
    for (const char* what : {"winding_start_C", "winding_peak_C", "housing_start_C"})
      csv << ",j" << j + 1 << '_' << what;
  csv << '\n';
  for (const ThermalTraceRow& row : r.trace) {
    csv << row.cycle << ',' << row.t;
    for (std::size_t j = 0; j < r.joints.size(); ++j) {
      for (const double v : {row.winding_start[j], row.winding_peak[j], row.housing_start[j]}) {
        csv << ',';
        if (std::isfinite(v)) csv << v;
      }
    }
    csv << '\n';
  }
  return csv.str();
}

ThermalFitAnswer thermal_fit_answer(const std::string& log, const std::string& actuator,
                                    const std::string& catalog) {
  const ActuatorCatalog c = load_catalog(catalog);
  const Actuator* a = c.find(actuator);
  if (!a)
    throw ArgumentError("actuator", "no actuator " + quoted_value(actuator) + " in " + catalog);
  const ElectricalModel motor = in_file(catalog, [&] { return ElectricalModel::of(*a); });
  const ThermalLog data = read_thermal_log(log);
  return {log, *a, motor, fit_thermal_network(data, motor)};
}

nlohmann::json thermal_fit_document(const ThermalFitAnswer& a) {
  nlohmann::json out = thermal_fit_json(a.fit);
  out["actuator"] = a.actuator.name;
  out["log"] = a.log;
  return out;
}

// ---- spec ------------------------------------------------------------------------------

Datasheet spec_answer(const Robot& robot, const ActuatorCatalog& catalog,
                      const DatasheetOptions& options, const std::string& file,
                      const std::string& markdown) {
  const Datasheet sheet = in_file(file, [&] { return datasheet(robot, catalog, options); });
  if (!markdown.empty()) {
    const std::string svg = spec_plot_path(markdown);
    write_files_atomically(
        {{markdown,
          "# " + robot.name() + "\n\n" +
              datasheet_markdown(sheet, robot, std::filesystem::path(svg).filename().string())},
         {svg, workspace_projections_svg(sheet.workspace, robot.name() + ": workspace")}});
  }
  return sheet;
}

std::string spec_plot_path(const std::string& markdown) {
  const std::filesystem::path p(markdown);
  return (p.parent_path() / (p.stem().string() + "_workspace.svg")).string();
}

// ---- timing ----------------------------------------------------------------------------

TimingAnswer timing_answer(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                           std::optional<double> payload_kg, const TimingOptions& options) {
  const double kg = payload_kg.value_or(task.payload.body.mass);
  WiredTiming wired = fastest_motion_on_wiring(robot, task, catalog, kg, options);
  TimingAnswer a{std::move(wired.robot), task, kg, std::move(wired.timing), 0.0};
  a.grid_error = grid_error_estimate(a.robot, task, a.payload_kg, options, a.result);
  return a;
}

nlohmann::json timing_document(const TimingAnswer& a) {
  nlohmann::json out = timing_json(a.result, a.robot);
  out["grid_error_estimate"] = optional_number(a.grid_error);
  out["robot"] = a.robot.name();
  out["task"] = a.task.name;
  out["payload_kg"] = a.payload_kg;
  add_voltage_warning(out, a.robot, a.task);
  return out;
}

std::string timing_csv(const TimeOptimalTiming& r) {
  std::ostringstream csv;
  csv.precision(12);
  const Eigen::Index n = r.motion.q.rows();
  csv << "t_s,s_s";
  for (const char* name : {"q", "qd", "qdd"})
    for (Eigen::Index j = 0; j < n; ++j) csv << ',' << name << j + 1;
  csv << ",active_joint,active_limit,utilization\n";
  for (Eigen::Index k = 0; k < r.motion.t.size(); ++k) {
    csv << r.motion.t(k) << ',' << r.s(k);
    for (const Eigen::MatrixXd* m : {&r.motion.q, &r.motion.qd, &r.motion.qdd})
      for (Eigen::Index j = 0; j < n; ++j) csv << ',' << (*m)(j, k);
    const ActiveLimit& l = r.active[static_cast<std::size_t>(k)];
    csv << ',' << l.joint + 1 << ',' << timing_limit_name(l.limit) << ',' << l.utilization << '\n';
  }
  return csv.str();
}

// ---- payload ---------------------------------------------------------------------------

std::shared_ptr<const PayloadProblem> payload_problem(const Robot& robot, Task task,
                                                      const ActuatorCatalog& catalog,
                                                      const PayloadQuery& query) {
  if (query.reading) task.search.paper_reading = *query.reading;
  return payload_problem_at_operating_point(robot, task, catalog,
                                            chosen_motion(robot, task, query.timing, catalog))
      .problem;
}

PayloadAnswer payload_answer(std::shared_ptr<const PayloadProblem> problem,
                             const PayloadQuery& query, const PhaseProgress& progress) {
  PayloadAnswer a;
  a.method = query.method;
  a.timing = query.timing;
  a.problem = std::move(problem);
  const PayloadProblem& p = *a.problem;
  // The joints' utilization is shown at the mass asked for, else at the limit found (exact,
  // optimize): worked out once.
  std::optional<double> at_limit;
  if (query.method == "paper") {
    a.result = paper_method(p);
  } else if (query.method == "increment") {
    a.result = increment_method(p);
  } else if (query.method == "exact") {
    const ExactPayload r = exact_method(p);
    at_limit = r.limit.payload_kg;
    a.result = r;
  } else if (query.method == "optimize") {
    const OptimizePayload r = optimize_method(p, query.optimize, progress);
    at_limit = r.motion.payload_kg;
    a.result = r;
  } else {
    throw ArgumentError(
        "method", quoted_value(query.method) + " is not one of exact, increment, paper, optimize");
  }
  a.utilization_payload_kg = query.utilization_at ? query.utilization_at : at_limit;
  if (a.utilization_payload_kg) a.utilization = joint_utilization(p, *a.utilization_payload_kg);
  return a;
}

nlohmann::json payload_document(const PayloadAnswer& a) {
  const PayloadProblem& p = *a.problem;
  nlohmann::json checked = nlohmann::json::array();
  for (int j = 0; j < p.robot.dof(); ++j)
    if (p.limits.checked(j)) checked.push_back(j + 1);
  nlohmann::json out = {{"robot", p.robot.name()},
                        {"task", p.task.name},
                        {"method", a.method},
                        {"time_scale", a.timing.time_scale},
                        {"timing", a.timing.name()},
                        {"duration_s", p.samples.duration},
                        {"samples", p.samples.t.size()},
                        {"check_joints", checked},
                        {"peak_factor", p.task.peak_factor},
                        {"continuous_factor", p.task.continuous_factor},
                        {"payload_com", vector_json(p.task.payload.body.com)}};
  std::visit([&](const auto& r) { out.update(payload_json(p, r)); }, a.result);
  if (a.utilization_payload_kg) {
    out["utilization_payload_kg"] = *a.utilization_payload_kg;
    out["joints"] = utilization_json(p, a.utilization);
    out["t"] = vector_json(p.samples.t);
  }
  add_voltage_warning(out, p.robot, p.task);
  return out;
}

// ---- sweep -----------------------------------------------------------------------------

SweepEvaluator sweep_evaluator(const SweepSpec& spec) {
  const ActuatorCatalog catalog = load_catalog(spec.catalog_file);
  const Robot robot = load_robot(spec.robot_file, &catalog);
  const Task task = load_task(spec.task_file, &robot);
  return SweepEvaluator(spec, robot, task, catalog);
}

}  // namespace armcap
