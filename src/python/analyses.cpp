// armcap's analyses from Python: each takes the program's options as keywords (their values as
// the command line's text, or numbers and lists of them) and returns the dict its command's
// --json prints, from the same query, analysis and document builder (report/command_answers).

#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>

#include "analyses.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/argument_values.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/accuracy.hpp"
#include "armcap/kinematics/inverse_kinematics.hpp"
#include "armcap/model/joint_limits.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/report/datasheet_tables.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/report/replay_answer.hpp"
#include "armcap/report/report.hpp"
#include "models.hpp"
#include "python_values.hpp"

namespace armcap::python {

namespace {

constexpr double kHuge = 1e308;

// --payload: the mass carried in place of the task's (kg, or "250 g"), or nothing for None.
std::optional<double> payload_option(const py::handle& payload) {
  if (const auto text = optional_text(payload, "payload"))
    return parse_payload_argument(*text, "payload");
  return std::nullopt;
}

// --time-scale, --timing and --grid: the motion an analysis takes.
MotionChoice motion_choice(const py::handle& time_scale, const py::handle& timing,
                           const py::handle& grid) {
  MotionChoice c;
  c.time_scale = number_option(time_scale, "time_scale", 1e-3, 1e3);
  c.optimal = choice_option(timing, "timing", {"task", "optimal"}) == "optimal";
  if (!grid.is_none())
    c.grid_points = static_cast<int>(integer_option(grid, "grid", 3, kMaxGridPoints));
  return c;
}

// The analysis run without the GIL, its document returned as Python values.
template <class Analysis>
py::object answered(const Analysis& analysis) {
  nlohmann::json doc;
  {
    py::gil_scoped_release unlocked;
    doc = analysis();
  }
  return to_python(doc);
}

// Where a joint list given by a keyword lies outside the limits: a Python warning, as the
// program prints one on stderr.
void warn_outside_limits(const Robot& robot, const JointVector& q, bool degrees,
                         const char* keyword) {
  for (const std::string& w : outside_limits_warnings(robot, q, degrees, keyword, "pass deg=True"))
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) != 0) throw py::error_already_set();
}

std::optional<std::string> optional_path(const py::handle& value, const char* keyword) {
  if (value.is_none()) return std::nullopt;
  return path_text(value, keyword);
}

}  // namespace

void add_analyses(py::module_& m) {
  using py::arg;

  m.def(
      "validate",
      [](const py::object& files, const py::object& catalog, const py::object& robot,
         const py::object& tip, const py::object& base, bool strict) {
        ValidateQuery query;
        query.files = path_list(files, "files");
        if (!catalog.is_none()) query.catalog = path_text(catalog, "catalog");
        if (!robot.is_none()) query.robot = path_text(robot, "robot");
        if (!tip.is_none()) query.chain.tip = py::str(tip).cast<std::string>();
        if (!base.is_none()) query.chain.base = py::str(base).cast<std::string>();
        query.strict = strict;
        return answered([&] { return validate_document(validate_answer(query)); });
      },
      arg("files"), py::kw_only(), arg("catalog") = py::none(), arg("robot") = py::none(),
      arg("tip") = py::none(), arg("base") = py::none(), arg("strict") = false,
      "Checks robot, task, catalog and sweep files (one path or a list): armcap validate\n"
      "FILE... --json, as a dict, each file's kind, errors and warnings (a bad file is reported\n"
      "there, not raised). catalog: for robot files; robot: to check tasks against; strict:\n"
      "warnings are errors.");

  m.def(
      "fk",
      [](const py::object& robot, const py::object& q, bool frames, bool deg) {
        const auto r = robot_argument(robot);
        const JointVector q0 = parse_joint_list(option_text(q, "q"), r->robot, deg, "q");
        warn_outside_limits(r->robot, q0, deg, "q");
        return to_python(fk_document(r->robot, fk_answer(r->robot, q0, frames)));
      },
      arg("robot"), py::kw_only(), arg("q"), arg("frames") = false, arg("deg") = false,
      "The tool pose for joint values q: armcap fk ROBOT --q Q --json, as a dict (position m,\n"
      "rotation, rpy rad, transform; every link frame with frames=True). For arrays of states,\n"
      "Robot.fk.");

  m.def(
      "jacobian",
      [](const py::object& robot, const py::object& q, const py::object& frame,
         const py::object& qd, const py::object& twist, bool deg) {
        const auto r = robot_argument(robot);
        const JointVector q0 = parse_joint_list(option_text(q, "q"), r->robot, deg, "q");
        warn_outside_limits(r->robot, q0, deg, "q");
        std::optional<JointVector> rates;
        if (const auto text = optional_text(qd, "qd"))
          rates = parse_joint_list(*text, r->robot, deg, "qd", JointQuantity::Rate);
        std::optional<Eigen::VectorXd> wanted;
        if (const auto text = optional_text(twist, "twist"))
          wanted = parse_twist_argument(*text, deg, "twist");
        const std::string f = choice_option(frame, "frame", {"base", "tool"});
        return to_python(
            jacobian_document(r->robot, jacobian_answer(r->robot, q0, f, rates, wanted)));
      },
      arg("robot"), py::kw_only(), arg("q"), arg("frame") = "base", arg("qd") = py::none(),
      arg("twist") = py::none(), arg("deg") = false,
      "The geometric Jacobian at q, its rank, singular values, manipulability and condition\n"
      "number: armcap jacobian ROBOT --q Q --json, as a dict. frame: \"base\" or \"tool\"; qd:\n"
      "joint rates, for the tool twist J·q̇; twist: vx,vy,vz[,wx,wy,wz] (m/s, rad/s), for the\n"
      "joint rates that give it. For arrays of states, Robot.jacobian.");

  m.def(
      "ik",
      [](const py::object& robot, const py::object& xyz, const py::object& units,
         const py::object& pitch, const py::object& roll, const py::object& rpy,
         const py::object& q0, bool deg) {
        const auto r = robot_argument(robot);
        IkText text;
        text.xyz = option_text(xyz, "xyz");
        text.units = choice_option(units, "units", {"m", "cm", "mm"});
        text.pitch = optional_text(pitch, "pitch").value_or("");
        text.roll = optional_text(roll, "roll").value_or("");
        text.rpy = optional_text(rpy, "rpy").value_or("");
        text.q0 = optional_text(q0, "q0").value_or("");
        const IkQuestion q = ik_question(r->robot, text, deg, "");
        return answered([&] {
          return ik_document(r->robot, q.target, q.options,
                             inverse_kinematics(r->robot, q.target, q.options));
        });
      },
      arg("robot"), py::kw_only(), arg("xyz"), arg("units") = "m", arg("pitch") = py::none(),
      arg("roll") = py::none(), arg("rpy") = py::none(), arg("q0") = py::none(), arg("deg") = false,
      "Every joint solution reaching the tool point xyz (base frame; plain numbers in units):\n"
      "armcap ik ROBOT --xyz X,Y,Z --json, as a dict. pitch, roll: the wrist's (rad, or\n"
      "degrees with deg=True); rpy: the tool's orientation for a full pose; q0: the current\n"
      "joint values, kept for joints the target leaves free. Raises NoAnswer out of reach.");

  m.def(
      "accuracy",
      [](const py::object& robot, const py::object& q, const py::object& resolution,
         const py::object& payload, bool deg) {
        const auto r = robot_argument(robot);
        const JointVector q0 = parse_joint_list(option_text(q, "q"), r->robot, deg, "q");
        const JointVector res = parse_joint_resolution(
            resolution.is_none() ? "" : option_text(resolution, "resolution"), r->robot, deg,
            "resolution");
        const double kg = payload.is_none()
                              ? 0.0
                              : parse_payload_argument(option_text(payload, "payload"), "payload");
        return answered([&] {
          return accuracy_document(r->robot,
                                   accuracy_answer(r->robot, q0, res, kg, r->catalog_if_any()));
        });
      },
      arg("robot"), py::kw_only(), arg("q"), arg("resolution") = py::none(),
      arg("payload") = py::none(), arg("deg") = false,
      "How far off the tool point lands when every joint is off by up to ±resolution (one value\n"
      "for all joints or one each; rad or m, degrees with deg=True; default the servos' own),\n"
      "and the sag its servos' controllers leave with payload (kg) lifting and lowering into\n"
      "the pose: armcap accuracy ROBOT --q Q [--resolution R] [--payload KG] --json, as a dict.");

  m.def(
      "simulate",
      [](const py::object& robot, const py::object& torque, const py::object& q0,
         const py::object& qd0, const py::object& duration, const py::object& dt,
         const py::object& step, const py::object& integrator, const py::object& rtol,
         const py::object& atol, bool stop_at_limits, const py::object& out, bool deg) {
        const auto r = robot_argument(robot);
        SimulateText text;
        text.torque = option_text(torque, "torque");
        text.q0 = optional_text(q0, "q0").value_or("");
        text.qd0 = optional_text(qd0, "qd0").value_or("");
        text.duration = option_text(duration, "duration");
        text.dt = option_text(dt, "dt");
        text.step = option_text(step, "step");
        text.integrator = choice_option(integrator, "integrator", {"dopri5", "rk4"});
        // Their ranges are the simulator's (ArgumentError "rtol", "atol").
        text.rtol = number_option(rtol, "rtol", -kHuge, kHuge);
        text.atol = number_option(atol, "atol", -kHuge, kHuge);
        text.stop_at_limits = stop_at_limits;
        const SimulateQuestion q = simulate_question(r->robot, text, deg, "");
        warn_outside_limits(r->robot, q.q0, deg, "q0");
        const std::optional<std::string> csv = optional_path(out, "out");
        return answered([&] {
          const SimulationResult result = simulate_answer(r->robot, q);
          if (csv) write_file_atomically(*csv, simulation_csv(result));
          return simulate_document(r->robot, text.integrator, result);
        });
      },
      arg("robot"), py::kw_only(), arg("torque"), arg("q0") = py::none(), arg("qd0") = py::none(),
      arg("duration") = "1 s", arg("dt") = "0.01 s", arg("step") = "0.1 ms",
      arg("integrator") = "dopri5", arg("rtol") = 1e-10, arg("atol") = 1e-10,
      arg("stop_at_limits") = false, arg("out") = py::none(), arg("deg") = false,
      "The motion under constant joint torques (N·m) from q0, qd0 (default at rest at 0):\n"
      "armcap simulate ROBOT --torque T --json, as a dict (t s, q rad, qd rad/s every dt).\n"
      "integrator: \"dopri5\" (adaptive, rtol and atol) or \"rk4\" (fixed step); out: CSV.");

  m.def(
      "payload",
      [](const py::object& robot, const py::object& task, const py::object& method,
         const py::object& reading, const py::object& time_scale, const py::object& timing,
         const py::object& grid, const py::object& region, const py::object& scales,
         const py::object& for_payload, const py::object& payload) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        PayloadQuery query;
        query.method = choice_option(method, "method", {"exact", "increment", "paper", "optimize"});
        if (!reading.is_none())
          query.reading =
              choice_option(reading, "reading", {"as-printed", "cumulative"}) == "as-printed"
                  ? PaperReading::AsPrinted
                  : PaperReading::Cumulative;
        query.timing = motion_choice(time_scale, timing, grid);
        query.optimize.region = choice_option(region, "region", {"task", "limits"}) == "limits"
                                    ? PoseRegionKind::JointLimits
                                    : PoseRegionKind::Task;
        if (const auto text = optional_text(scales, "scales")) {
          const Eigen::VectorXd k = parse_number_list(*text, "scales");
          query.optimize.scales.assign(k.data(), k.data() + k.size());
        }
        if (const auto text = optional_text(for_payload, "for_payload"))
          query.optimize.for_payload =
              parse_quantity_argument(*text, Dimension::Mass, "for_payload");
        query.utilization_at = payload_option(payload);
        return answered([&] {
          return payload_document(payload_answer(
              payload_problem(r->robot, t->task, r->catalog_if_any(), query), query));
        });
      },
      arg("robot"), arg("task"), py::kw_only(), arg("method") = "exact",
      arg("reading") = py::none(), arg("time_scale") = 1.0, arg("timing") = "task",
      arg("grid") = py::none(), arg("region") = "task", arg("scales") = py::none(),
      arg("for_payload") = py::none(), arg("payload") = py::none(),
      "The largest payload (kg) the arm carries along the task's motion within its torque\n"
      "limits: armcap payload ROBOT TASK --json, as a dict.\n\n"
      "robot, task: objects (load_robot, load_task) or paths. method: \"exact\" (the closed form\n"
      "from τ = τ₀ + m·τ₁), \"increment\" (step the mass), \"paper\" (seed 001's Listing 1) or\n"
      "\"optimize\" (NLopt: this motion, the rated payload, the duration). reading: the paper's\n"
      "reading, \"as-printed\" or \"cumulative\". time_scale: stretch the task's timing (10⁻³ to\n"
      "10³); timing: \"task\" or \"optimal\" (its fastest timing); grid: the fastest timing's "
      "grid\n"
      "points. region, scales, for_payload (kg or \"250 g\"): the optimize method's, as the\n"
      "program's --region, --scales and --for-payload. payload (kg or \"250 g\"): the mass the\n"
      "joints' utilization is shown at, in place of the limit found (the limit does not\n"
      "depend on it).");

  m.def(
      "size",
      [](const py::object& robot, const py::object& task, const py::object& objective,
         const py::object& time_scale, const py::object& timing, const py::object& grid,
         const py::object& payload) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        const Task carried = task_carrying(t->task, payload_option(payload));
        const SizingObjective o =
            sizing_objective(choice_option(objective, "objective", {"mass", "cost", "margin"}));
        const MotionChoice c = motion_choice(time_scale, timing, grid);
        return answered([&] {
          return size_document(size_answer(r->robot, carried, r->catalog_to_choose_from(), o, c));
        });
      },
      arg("robot"), arg("task"), py::kw_only(), arg("objective") = "mass", arg("time_scale") = 1.0,
      arg("timing") = "task", arg("grid") = py::none(), arg("payload") = py::none(),
      "Each joint's servo chosen from the catalog for the task's motion and payload: armcap size\n"
      "ROBOT TASK --json, as a dict. objective: \"mass\" (the lightest that fits), \"cost\" or\n"
      "\"margin\"; time_scale, timing, grid as payload's; payload (kg or \"250 g\") in place of\n"
      "the task's. Raises NoAnswer where nothing fits a\n"
      "joint, InputError where the robot has no catalog (pass catalog= to load_robot).");

  m.def(
      "power",
      [](const py::object& robot, const py::object& task, const py::object& time_scale,
         const py::object& timing, const py::object& grid, const py::object& payload) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        const Task carried = task_carrying(t->task, payload_option(payload));
        const MotionChoice c = motion_choice(time_scale, timing, grid);
        return answered([&] {
          return power_document(power_answer(r->robot, carried, r->catalog_if_any(), c));
        });
      },
      arg("robot"), arg("task"), py::kw_only(), arg("time_scale") = 1.0, arg("timing") = "task",
      arg("grid") = py::none(), arg("payload") = py::none(),
      "The servos' currents (A), power (W) and the supply's, the wiring's voltage drops and the\n"
      "battery's life along the task: armcap power ROBOT TASK --json, as a dict. payload (kg or\n"
      "\"250 g\"): carried in place of the task's.");

  m.def(
      "thermal",
      [](const py::object& robot, const py::object& task, const py::object& time_scale,
         const py::object& timing, const py::object& grid, const py::object& cycles,
         const py::object& duration, const py::object& payload, const py::object& out,
         const py::object& svg) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        const MotionChoice c = motion_choice(time_scale, timing, grid);
        ThermalOptions options;
        if (!cycles.is_none()) {
          if (!duration.is_none())
            throw ArgumentError("duration", "give cycles or duration, not both");
          options.run.cycles = integer_option(cycles, "cycles", 1, kMaxThermalCycles);
        }
        if (const auto text = optional_text(duration, "duration"))
          options.run.duration = parse_duration_argument(*text, "duration");
        const std::optional<double> kg = payload_option(payload);
        const std::optional<std::string> csv = optional_path(out, "out"),
                                         plot = optional_path(svg, "svg");
        options.trace = csv || plot;
        return answered([&] {
          const ThermalAnswer a =
              thermal_answer(r->robot, t->task, r->catalog_if_any(), options, c, kg);
          std::vector<std::pair<std::string, std::string>> files;
          if (csv) files.emplace_back(*csv, thermal_trace_csv(a.result));
          if (plot) files.emplace_back(*plot, thermal_answer_svg(a));
          write_files_atomically(files);
          return thermal_document(a);
        });
      },
      arg("robot"), arg("task"), py::kw_only(), arg("time_scale") = 1.0, arg("timing") = "task",
      arg("grid") = py::none(), arg("cycles") = py::none(), arg("duration") = py::none(),
      arg("payload") = py::none(), arg("out") = py::none(), arg("svg") = py::none(),
      "How hot each servo gets when the task is repeated from cold (°C), when it reaches its\n"
      "limit, and the payload heat allows: armcap thermal ROBOT TASK --json, as a dict.\n"
      "cycles, or duration (s or \"2 h\"; default 1 h): how long the task repeats. payload (kg or\n"
      "\"250 g\"; default the task's). out: a CSV of each cycle's temperatures; svg: their plot.");

  m.def(
      "thermal_fit",
      [](const py::object& log, const py::object& actuator, const py::object& catalog) {
        const std::string path = path_text(log, "log");
        const std::string name = py::str(actuator).cast<std::string>();
        const std::string file =
            catalog.is_none() ? "robots/actuators.json" : path_text(catalog, "catalog");
        return answered([&] { return thermal_fit_document(thermal_fit_answer(path, name, file)); });
      },
      arg("log"), arg("actuator"), arg("catalog") = py::none(),
      "A servo's thermal network (r_winding_housing, r_housing_ambient in K/W; tau_winding,\n"
      "tau_housing in s) fitted to a logged test, a CSV of t (s), temperature (°C) and current\n"
      "(A) or torque (N·m): armcap thermal --fit LOG --actuator NAME --json, as a dict. The heat\n"
      "comes from the catalog entry's electrical data (catalog default robots/actuators.json).");

  m.def(
      "replay",
      [](const py::object& logs, const py::object& actuator, const py::object& catalog,
         const py::object& model, const py::object& vin, const py::object& arm_mass) {
        ReplayQuery q;
        q.logs = path_list(logs, "logs");
        q.actuator = py::str(actuator).cast<std::string>();
        if (!model.is_none()) q.model = path_text(model, "model");
        if (const auto text = optional_text(vin, "vin")) q.vin = *text;
        if (const auto text = optional_text(arm_mass, "arm_mass"))
          q.arm_mass = parse_quantity_argument(*text, Dimension::Mass, "arm_mass");
        const std::string file =
            catalog.is_none() ? "robots/actuators.json" : path_text(catalog, "catalog");
        return answered([&] { return replay_document(replay_answer(q, load_catalog(file))); });
      },
      arg("logs"), arg("actuator"), py::kw_only(), arg("catalog") = py::none(),
      arg("model") = py::none(), arg("vin") = py::none(), arg("arm_mass") = py::none(),
      "Bench logs in BAM's format replayed through the servo's controller, motor and friction,\n"
      "as BAM's rollout does: armcap replay LOG... --actuator NAME --json, as a dict (rad).\n"
      "model: a BAM parameter file in place of the servo's own; vin: a voltage or \"logged\"\n"
      "(default each log's vin); catalog default robots/actuators.json.");

  m.def(
      "timing",
      [](const py::object& robot, const py::object& task, const py::object& payload,
         const py::object& grid, const py::object& kinematic, const py::object& out) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        const std::optional<double> kg = payload_option(payload);
        TimingOptions options;
        if (!grid.is_none())
          options.grid_points = static_cast<int>(integer_option(grid, "grid", 3, kMaxGridPoints));
        options.kinematic = kinematic.cast<bool>();
        const std::optional<std::string> csv = optional_path(out, "out");
        return answered([&] {
          const TimingAnswer a = timing_answer(r->robot, t->task, r->catalog_if_any(), kg, options);
          if (csv) write_file_atomically(*csv, timing_csv(a.result));
          return timing_document(a);
        });
      },
      arg("robot"), arg("task"), py::kw_only(), arg("payload") = py::none(),
      arg("grid") = py::none(), arg("kinematic") = false, arg("out") = py::none(),
      "The fastest timing (s) of the task's path within every joint's torque-speed envelope,\n"
      "velocity and acceleration limits (TOPP-RA): armcap timing ROBOT TASK --json, as a dict.\n"
      "payload: kg or \"250 g\" (default the task's); grid: grid points along the path;\n"
      "kinematic: velocity and acceleration limits only; out: the re-timed motion as CSV.");

  m.def(
      "spec",
      [](const py::object& robot, const py::object& q, const py::object& task,
         const py::object& markdown, const py::object& poses, bool deg,
         const std::string& payload_definition, const py::object& sag_tolerance) {
        const auto r = robot_argument(robot);
        DatasheetOptions options;
        options.survey_poses = integer_option(poses, "poses", 1, 200'000);
        options.quoted_definition = payload_definition;
        if (const auto text = optional_text(sag_tolerance, "sag_tolerance"))
          options.sag_tolerance = sag_tolerance_argument(*text, "sag_tolerance");
        if (const auto text = optional_text(q, "q")) {
          options.force_pose = parse_joint_list(*text, r->robot, deg, "q");
          warn_outside_limits(r->robot, *options.force_pose, deg, "q");
        }
        std::shared_ptr<const TaskObject> t;
        if (!task.is_none()) {
          t = task_argument(task, &r->robot);
          options.task = &t->task;
        }
        const std::string md = markdown.is_none() ? "" : path_text(markdown, "markdown");
        return answered([&] {
          return datasheet_json(
              spec_answer(r->robot, r->catalog_if_any(), options, t ? t->task.file : r->file, md));
        });
      },
      arg("robot"), py::kw_only(), arg("q") = py::none(), arg("task") = py::none(),
      arg("markdown") = py::none(), arg("poses") = DatasheetOptions{}.survey_poses,
      arg("deg") = false, arg("payload_definition") = DatasheetOptions{}.quoted_definition,
      arg("sag_tolerance") = py::none(),
      "The arm's datasheet: mass, reach, DH tables, joint and tool speeds, payload by named\n"
      "definitions, force at the tool, accuracy, current, and the maker's claims beside them:\n"
      "armcap spec ROBOT --json, as a dict. q: the force table's pose (rad, or degrees with\n"
      "deg=True); task: its payload's shape and safety factors; markdown: also write the\n"
      "datasheet there with its workspace plot; poses: the survey grid's size (1 to 200000);\n"
      "sag_tolerance: how far from where it is sent the tool may rest for held_within (m).");

  m.def(
      "dynamics",
      [](const py::object& robot, const py::object& q, const py::object& qd, const py::object& qdd,
         const py::object& payload, const py::object& payload_com, bool deg) {
        const auto r = robot_argument(robot);
        const Robot& arm = r->robot;
        const int n = arm.dof();
        const JointVector q0 = parse_joint_list(option_text(q, "q"), arm, deg, "q");
        warn_outside_limits(arm, q0, deg, "q");
        const auto rates = [&](const py::handle& v, const char* keyword, JointQuantity kind) {
          const auto text = optional_text(v, keyword);
          return text ? parse_joint_list(*text, arm, deg, keyword, kind)
                      : JointVector(JointVector::Zero(n));
        };
        const JointVector v = rates(qd, "qd", JointQuantity::Rate),
                          a = rates(qdd, "qdd", JointQuantity::Acceleration);
        Payload p;
        p.mass = parse_payload_argument(option_text(payload, "payload"), "payload");
        if (const auto text = optional_text(payload_com, "payload_com"))
          p.com = parse_quantity_list(*text, Dimension::Length, 3, "payload_com");
        return answered([&] { return dynamics_document(arm, dynamics_answer(arm, q0, v, a, p)); });
      },
      arg("robot"), py::kw_only(), arg("q"), arg("qd") = py::none(), arg("qdd") = py::none(),
      arg("payload") = 0.0, arg("payload_com") = py::none(), arg("deg") = false,
      "Inverse dynamics at one state and its terms (mass matrix, Coriolis, gravity, friction,\n"
      "rotor inertia, the servos' motor torques): armcap dynamics ROBOT --json, as a dict.\n"
      "q, qd, qdd: one value per joint (rad, rad/s, rad/s²; degrees with deg=True; strings with\n"
      "units as the program takes them); payload: kg or \"200 g\" at payload_com (m, in the last\n"
      "link frame). For arrays of states, Robot.rnea and its siblings.");

  m.def(
      "trajectory",
      [](const py::object& task, const py::object& robot, const py::object& time_scale,
         const py::object& out) {
        std::shared_ptr<const RobotObject> r = robot.is_none() ? nullptr : robot_argument(robot);
        const auto t = task_argument(task, r ? &r->robot : nullptr);
        const double k = number_option(time_scale, "time_scale", 1e-3, 1e3);
        const std::optional<std::string> csv = optional_path(out, "out");
        return answered([&] {
          std::optional<Robot> named;
          if (!r && t->task.robot_file) named = load_robot(*t->task.robot_file);
          const Robot* arm = r ? &r->robot : named ? &*named : nullptr;
          const TrajectoryAnswer a = trajectory_answer(t->task, arm, k);
          if (csv) write_file_atomically(*csv, trajectory_csv(a.samples));
          return trajectory_document(a);
        });
      },
      arg("task"), arg("robot") = py::none(), py::kw_only(), arg("time_scale") = 1.0,
      arg("out") = py::none(),
      "The task's motion sampled (t in s, q, q̇, q̈) and its limits checked against the robot\n"
      "(default: the one the task names): armcap trajectory TASK --json, as a dict. out: every\n"
      "sample as CSV.");

  m.def(
      "workspace",
      [](const py::object& robot, const py::object& samples, const py::object& random,
         const py::object& seed, const py::object& out) {
        const auto r = robot_argument(robot);
        WorkspaceOptions options;
        options.grid = static_cast<int>(integer_option(samples, "samples", 2, 100'000));
        if (!random.is_none())
          options.random = integer_option(random, "random", 1, kMaxWorkspacePoses);
        options.seed = static_cast<unsigned>(integer_option(seed, "seed", 0, 4'294'967'295LL));
        const std::vector<std::string> files =
            out.is_none() ? std::vector<std::string>{} : path_list(out, "out");
        return answered([&] {
          return workspace_document(r->robot, workspace_answer(r->robot, options, true, files));
        });
      },
      arg("robot"), py::kw_only(), arg("samples") = 50, arg("random") = py::none(), arg("seed") = 1,
      arg("out") = py::none(),
      "The tool point's reachable set by sampling the joint limits (m): armcap workspace ROBOT\n"
      "--json, as a dict (its \"seconds\" the sampling's wall time). samples: grid values per\n"
      "joint; random: that many uniform random poses instead; out: a .csv of every pose and/or\n"
      "an .svg of the projections (a path or a list of them).");

  m.def(
      "report",
      [](const py::object& robot, const py::object& task, const py::object& out_dir,
         const py::object& objective, const py::object& timing, const py::object& grid,
         const py::object& payload) {
        const auto r = robot_argument(robot);
        const auto t = task_argument(task, &r->robot);
        const Task carried = task_carrying(t->task, payload_option(payload));
        const std::string dir = path_text(out_dir, "out_dir");
        ReportSettings settings;
        settings.objective =
            sizing_objective(choice_option(objective, "objective", {"mass", "cost", "margin"}));
        const MotionChoice c = motion_choice(py::float_(1.0), timing, grid);
        settings.fastest_timing = c.optimal;
        settings.timing = c.options();
        return answered([&] {
          const Report report =
              build_report(r->robot, carried, r->catalog_to_choose_from(), settings);
          write_report(report, dir);
          return report_json(report);
        });
      },
      arg("robot"), arg("task"), arg("out_dir"), py::kw_only(), arg("objective") = "mass",
      arg("timing") = "task", arg("grid") = py::none(), arg("payload") = py::none(),
      "Writes the design report (report.md, report.json and SVG plots) into out_dir and returns\n"
      "report.json's dict: armcap report ROBOT TASK --out DIR. objective: the servos' choice,\n"
      "\"mass\", \"cost\" or \"margin\"; timing, grid as payload's; payload (kg or \"250 g\") in\n"
      "place of the task's.");
}

}  // namespace armcap::python
