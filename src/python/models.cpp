// Loading robots and tasks from Python, and what their objects say of themselves.

#include "models.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <sstream>

#include "armcap/core/number_text.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/task_file.hpp"
#include "python_values.hpp"

namespace armcap::python {

ActuatorCatalog RobotObject::catalog_if_any() const {
  return armcap::catalog_if_any(file, catalog);
}

ActuatorCatalog RobotObject::catalog_to_choose_from() const {
  return armcap::catalog_to_choose_from(file, catalog);
}

namespace {

std::shared_ptr<RobotObject> load(const std::string& path, const std::string& tip,
                                  const std::string& base, const std::string& catalog) {
  py::gil_scoped_release unlocked;
  const UrdfChain chain{tip, base, {}};
  Robot robot = [&] {
    if (catalog.empty()) return load_robot(path, nullptr, nullptr, chain);
    const ActuatorCatalog c = load_catalog(catalog);
    return load_robot(path, &c, nullptr, chain);
  }();
  DynamicsModel model(robot);
  return std::make_shared<RobotObject>(
      RobotObject{std::move(robot), std::move(model), path, catalog, chain});
}

std::string robot_repr(const RobotObject& r) {
  const Robot& robot = r.robot;
  std::map<std::string, int> servos;
  int revolute = 0;
  double mass = 0.0;
  for (int i = 0; i < robot.dof(); ++i) {
    const JointDescription& j = robot.joint(i);
    revolute += j.type == JointType::Revolute ? 1 : 0;
    mass += j.link.mass;
    if (j.actuator) ++servos[j.actuator->name];
  }
  std::ostringstream out;
  out << "<armcap.Robot " << py::repr(py::str(robot.name())).cast<std::string>() << ": "
      << robot.dof() << " joints (";
  if (revolute > 0) out << revolute << " revolute" << (revolute < robot.dof() ? ", " : "");
  if (revolute < robot.dof()) out << robot.dof() - revolute << " prismatic";
  out << "), links " << fixed(mass, 3) << " kg";
  if (!servos.empty()) {
    out << ", servos";
    for (const auto& [name, count] : servos) out << " " << name << " ×" << count;
  }
  out << ", from " << r.file << ">";
  return out.str();
}

std::string task_repr(const Task& t) {
  std::ostringstream out;
  out << "<armcap.Task " << py::repr(py::str(t.name)).cast<std::string>() << ": "
      << (t.trajectory.space == TrajectorySpace::Cartesian ? "Cartesian" : "joint-space") << ", "
      << t.trajectory.waypoints.size() << " waypoints, payload " << fixed(t.payload.body.mass, 4)
      << " kg, from " << t.file << ">";
  return out.str();
}

}  // namespace

std::shared_ptr<const RobotObject> robot_argument(const py::handle& robot) {
  if (py::isinstance<RobotObject>(robot)) return robot.cast<std::shared_ptr<RobotObject>>();
  return load(path_text(robot, "robot"), "", "", "");
}

std::shared_ptr<const TaskObject> task_argument(const py::handle& task, const Robot* robot) {
  if (py::isinstance<TaskObject>(task)) return task.cast<std::shared_ptr<TaskObject>>();
  const std::string path = path_text(task, "task");
  py::gil_scoped_release unlocked;
  return std::make_shared<TaskObject>(TaskObject{load_task(path, robot)});
}

void add_models(py::module_& m) {
  py::class_<RobotObject, std::shared_ptr<RobotObject>> robot(
      m, "Robot",
      "A serial arm as load_robot read it: its joints, links, servos and supply, the file and\n"
      "catalog it came from, and the kernels of its kinematics and dynamics (SI units: m, rad,\n"
      "kg, N·m; q as one state of shape (n,) or N states of shape (N, n)).");
  robot
      .def_property_readonly(
          "name", [](const RobotObject& r) { return r.robot.name(); }, "The robot's name.")
      .def_property_readonly(
          "dof", [](const RobotObject& r) { return r.robot.dof(); }, "The number of joints, n.")
      .def_property_readonly(
          "joint_names",
          [](const RobotObject& r) {
            std::vector<std::string> names;
            for (int i = 0; i < r.robot.dof(); ++i) names.push_back(r.robot.joint(i).name);
            return names;
          },
          "Each joint's name, from the first joint (at the base) to the last.")
      .def_property_readonly(
          "joint_types",
          [](const RobotObject& r) {
            std::vector<std::string> types;
            for (int i = 0; i < r.robot.dof(); ++i)
              types.push_back(r.robot.joint(i).type == JointType::Revolute ? "revolute"
                                                                           : "prismatic");
            return types;
          },
          "Each joint's type: \"revolute\" (q in rad) or \"prismatic\" (q in m).")
      .def_property_readonly(
          "limits",
          [](const RobotObject& r) {
            py::array_t<double> limits({r.robot.dof(), 2});
            auto out = limits.mutable_unchecked<2>();
            for (int i = 0; i < r.robot.dof(); ++i) {
              out(i, 0) = r.robot.joint(i).limits.lower;
              out(i, 1) = r.robot.joint(i).limits.upper;
            }
            return limits;
          },
          "The joints' position limits, shape (n, 2): lower and upper, rad (m for a prismatic\n"
          "joint). A continuous joint's are -π and π.")
      .def_property_readonly(
          "actuators",
          [](const RobotObject& r) {
            std::vector<py::object> names;
            for (int i = 0; i < r.robot.dof(); ++i)
              names.push_back(r.robot.joint(i).actuator
                                  ? py::object(py::str(r.robot.joint(i).actuator->name))
                                  : py::object(py::none()));
            return names;
          },
          "Each joint's servo by its catalog name, or None for a joint without one.")
      .def_property_readonly(
          "file", [](const RobotObject& r) { return r.file; }, "The file it was loaded from.")
      .def_property_readonly(
          "catalog",
          [](const RobotObject& r) {
            return r.catalog.empty() ? py::object(py::none()) : py::object(py::str(r.catalog));
          },
          "The catalog given to load_robot, or None: actuators.json beside the file, if any.")
      .def("__repr__", &robot_repr);
  add_kernels(robot);

  py::class_<TaskObject, std::shared_ptr<TaskObject>>(
      m, "Task",
      "A task as load_task read it: its path (joint-space or Cartesian waypoints and their\n"
      "timing), its payload, limits and safety factors, and its supply.")
      .def_property_readonly(
          "name", [](const TaskObject& t) { return t.task.name; }, "The task's name.")
      .def_property_readonly(
          "file", [](const TaskObject& t) { return t.task.file; }, "The file it was loaded from.")
      .def_property_readonly(
          "payload_kg", [](const TaskObject& t) { return t.task.payload.body.mass; },
          "The payload's mass, kg.")
      .def_property_readonly(
          "robot_file",
          [](const TaskObject& t) {
            return t.task.robot_file ? py::object(py::str(*t.task.robot_file))
                                     : py::object(py::none());
          },
          "The robot the task names, or None.")
      .def("__repr__", [](const TaskObject& t) { return task_repr(t.task); });

  m.def(
      "load_robot",
      [](const py::object& path, const py::object& tip, const py::object& base,
         const py::object& catalog) {
        return load(path_text(path, "path"), tip.is_none() ? "" : path_text(tip, "tip"),
                    base.is_none() ? "" : path_text(base, "base"),
                    catalog.is_none() ? "" : path_text(catalog, "catalog"));
      },
      py::arg("path"), py::arg("tip") = py::none(), py::arg("base") = py::none(),
      py::arg("catalog") = py::none(),
      "Loads a robot: a robot file (robots/*.json), a URDF file (*.urdf), a MuJoCo MJCF file\n"
      "(*.xml) or an overlay robot file naming a URDF or MJCF file, as the program does.\n\n"
      "tip, base: a URDF's or MJCF's chain, its last and first link or body (the program's\n"
      "--tip and --base). catalog: the actuator catalog the robot's servo names are looked up\n"
      "in and its analyses read (default: actuators.json beside the file).\n"
      "Raises InputError (with file and pointer) for a file that is not a robot.");
  m.def(
      "load_task",
      [](const py::object& path, const py::object& robot) {
        const std::shared_ptr<const RobotObject> r =
            robot.is_none() ? nullptr : robot_argument(robot);
        return task_argument(py::str(path_text(path, "path")), r ? &r->robot : nullptr);
      },
      py::arg("path"), py::arg("robot") = py::none(),
      "Loads a task (robots/tasks/*.json). With a robot (a Robot or its path) its joint counts,\n"
      "types and check_joints are checked against it; without one, against the robot the task\n"
      "names, if it does. Raises InputError for a file that is not a task.");
}

}  // namespace armcap::python
