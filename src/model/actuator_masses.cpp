#include "armcap/model/actuator_masses.hpp"

namespace armcap {

namespace {

// A rigid body with a point mass joined to it: the combined center and, by the parallel-axis
// theorem, the inertia about it.
void add_point_mass(RigidBody& body, double mass, const Eigen::Vector3d& at) {
  const double total = body.mass + mass;
  if (total <= 0.0) return;
  const Eigen::Vector3d com = (body.mass * body.com + mass * at) / total;
  body.inertia +=
      parallel_axis_inertia(body.mass, body.com - com) + parallel_axis_inertia(mass, at - com);
  body.com = com;
  body.mass = total;
}

}  // namespace

Robot with_masses_at_joints(const Robot& robot, const std::vector<double>& masses) {
  RobotDescription d = robot.description();
  for (int j = 1; j < robot.dof(); ++j) {
    const double m = masses[static_cast<std::size_t>(j)];
    if (m != 0.0)
      add_point_mass(d.joints[static_cast<std::size_t>(j - 1)].link, m,
                     robot.placement(j).before.translation());
  }
  return Robot(d);
}

Robot with_actuator_masses(const Robot& robot, const std::vector<const Actuator*>& actuators) {
  std::vector<double> masses(actuators.size(), 0.0);
  for (std::size_t j = 0; j < actuators.size(); ++j)
    if (actuators[j] && actuators[j]->mass) masses[j] = *actuators[j]->mass;
  Robot out = with_masses_at_joints(robot, masses);
  RobotDescription d = out.description();
  d.link_masses_include_actuators = true;  // now they do: never added twice
  return Robot(d);
}

Robot with_own_actuator_masses(const Robot& robot) {
  if (robot.description().link_masses_include_actuators) return robot;
  std::vector<const Actuator*> own;
  for (int j = 0; j < robot.dof(); ++j)
    own.push_back(robot.joint(j).actuator ? &*robot.joint(j).actuator : nullptr);
  return with_actuator_masses(robot, own);
}

}  // namespace armcap
