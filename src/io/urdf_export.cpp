// Writing a robot as URDF.

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "armcap/io/robot_file.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/model/origin_form.hpp"
#include "core/xml_text.hpp"
#include "io/embedded_json.hpp"

namespace armcap {

namespace {

class UrdfWriter {
 public:
  UrdfWriter() { out_.precision(17); }

  std::string write(const Robot& robot) {
    const RobotDescription& d = robot.description();
    out_ << "<?xml version=\"1.0\"?>\n<!-- " << detail::xml_comment_text(d.name)
         << ", written by armcap from its robot description.";
    if (!d.source.empty()) out_ << "\n     Source: " << detail::xml_comment_text(d.source);
    out_ << " -->\n<robot name=\"" << detail::xml_escape(d.name) << "\">\n";
    out_ << "  <link name=\"base_link\"/>\n";
    std::string parent = "base_link";
    for (int i = 0; i < robot.dof(); ++i) {
      const std::string child = "link" + std::to_string(i + 1);
      joint(robot.joint(i), parent, child);
      link(child, robot.joint(i).link);
      parent = child;
    }
    out_ << "  <joint name=\"tool\" type=\"fixed\">\n    <parent link=\"" << parent
         << "\"/>\n    <child link=\"tool_link\"/>\n";
    origin(transform_pose(robot.tool()));
    out_ << "  </joint>\n  <link name=\"tool_link\"/>\n";
    armcap_element(robot);
    out_ << "</robot>\n";
    return out_.str();
  }

 private:
  // What URDF has no place for (the servos, gravity, the tip it was written for), as the
  // overlay armcap reads back from it; other readers skip an element they do not know. In
  // CDATA, so that the JSON keeps its spacing; a '>' can only be inside a JSON string, where
  // \u003e is the same character and "]]>" cannot end the section early.
  void armcap_element(const Robot& robot) {
    out_ << "  <!-- For armcap: the actuators, gravity and tip of the robot it was written from."
            " -->\n  <armcap><![CDATA[\n    "
         << detail::embedded_json(urdf_overlay_json(robot), ">", "\\u003e", "    ")
         << "\n  ]]></armcap>\n";
  }

  void origin(const PoseDescription& p) {
    out_ << "    <origin xyz=\"" << detail::unsigned_zero(p.xyz.x()) << ' '
         << detail::unsigned_zero(p.xyz.y()) << ' ' << detail::unsigned_zero(p.xyz.z())
         << "\" rpy=\"" << detail::unsigned_zero(p.rpy.x()) << ' '
         << detail::unsigned_zero(p.rpy.y()) << ' ' << detail::unsigned_zero(p.rpy.z()) << "\"/>\n";
  }

  void joint(const JointDescription& j, const std::string& parent, const std::string& child) {
    const char* type = j.type == JointType::Prismatic ? "prismatic"
                       : j.limits.continuous          ? "continuous"
                                                      : "revolute";
    out_ << "  <joint name=\"" << detail::xml_escape(j.name) << "\" type=\"" << type << "\">\n"
         << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n";
    origin({j.origin->xyz, j.origin->rpy});
    out_ << "    <axis xyz=\"" << j.origin->axis.x() << ' ' << j.origin->axis.y() << ' '
         << j.origin->axis.z() << "\"/>\n";
    const double effort = j.actuator ? j.actuator->stall_torque : j.effort_limit.value_or(0.0);
    // The file's own velocity limit where it is the lower (a URDF's limit read back is the
    // joint's limit, so the round trip keeps it), else the servo's no-load speed.
    double velocity = j.actuator ? j.actuator->no_load_speed : j.limits.velocity.value_or(0.0);
    if (j.limits.velocity && (!j.actuator || *j.limits.velocity < velocity))
      velocity = *j.limits.velocity;
    out_ << "    <limit";
    if (!j.limits.continuous)
      out_ << " lower=\"" << j.limits.lower << "\" upper=\"" << j.limits.upper << "\"";
    out_ << " effort=\"" << effort << "\" velocity=\"" << velocity << "\"/>\n";
    // The friction the dynamics applies: none beside a servo with BAM's (joint_friction), so
    // that the file read without armcap's overlay is the same arm.
    const Friction friction = joint_friction(j.actuator ? &*j.actuator : nullptr, j.friction);
    if (friction.viscous != 0.0 || friction.coulomb != 0.0)
      out_ << "    <dynamics damping=\"" << friction.viscous << "\" friction=\"" << friction.coulomb
           << "\"/>\n";
    out_ << "  </joint>\n";
  }

  void link(const std::string& name, const RigidBody& b) {
    const Eigen::Matrix3d& I = b.inertia;
    out_ << "  <link name=\"" << name << "\">\n    <inertial>\n      <origin xyz=\"" << b.com.x()
         << ' ' << b.com.y() << ' ' << b.com.z() << "\" rpy=\"0 0 0\"/>\n      <mass value=\""
         << b.mass << "\"/>\n      <inertia ixx=\"" << I(0, 0) << "\" ixy=\"" << I(0, 1)
         << "\" ixz=\"" << I(0, 2) << "\" iyy=\"" << I(1, 1) << "\" iyz=\"" << I(1, 2)
         << "\" izz=\"" << I(2, 2) << "\"/>\n    </inertial>\n  </link>\n";
  }

  std::ostringstream out_;
};

}  // namespace

std::string robot_to_urdf(const Robot& robot) {
  return UrdfWriter().write(origin_form(robot));
}

}  // namespace armcap
