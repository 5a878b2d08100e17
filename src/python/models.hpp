#pragma once
// The Python objects for armcap's models: Robot (the robot as loaded, with its dynamics model
// and the catalog its analyses read) and Task.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "armcap/dynamics/model.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/task.hpp"

namespace armcap::python {

namespace py = pybind11;

/// armcap.Robot: a robot as `load_robot` read it, the file and catalog it came from, and the
/// dynamics model its kernels evaluate (built once).
struct RobotObject {
  Robot robot;
  DynamicsModel model;
  std::string file;
  std::string catalog;  // the catalog asked for; empty: actuators.json beside the file, if any
  UrdfChain chain;

  /// The catalog its analyses read (catalog_if_any) or choose from (catalog_to_choose_from).
  ActuatorCatalog catalog_if_any() const;
  ActuatorCatalog catalog_to_choose_from() const;
};

/// armcap.Task: a task as `load_task` read it.
struct TaskObject {
  Task task;
};

/// The Robot a `robot` argument names: a Robot, or a path loaded as load_robot would (actuators
/// from the catalog beside it).
std::shared_ptr<const RobotObject> robot_argument(const py::handle& robot);
/// The Task a `task` argument names: a Task, or a path loaded and checked against `robot`.
std::shared_ptr<const TaskObject> task_argument(const py::handle& task, const Robot* robot);

/// Defines Robot (with its kernels), Task, load_robot and load_task.
void add_models(py::module_& m);
/// Robot's kernels: fk, jacobian, rnea, mass_matrix, gravity, motor_torque (kernels.cpp).
void add_kernels(py::class_<RobotObject, std::shared_ptr<RobotObject>>& robot);

}  // namespace armcap::python
