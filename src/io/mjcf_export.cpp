// Writing a robot as MJCF.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/model/origin_form.hpp"
#include "core/xml_text.hpp"
#include "io/embedded_json.hpp"

namespace armcap {

namespace {

// MuJoCo refuses a moving body whose mass or any principal moment is below 1e-15 (mjMINVAL):
// a massless link or a point mass is written with this much instead, far below what a torque
// or a pose of the arm shows.
constexpr double kLeastMass = 1e-14;    // kg
constexpr double kLeastMoment = 1e-14;  // kg·m²

class MjcfWriter {
 public:
  explicit MjcfWriter(std::vector<std::string>* notes) : notes_(notes) { out_.precision(17); }

  std::string write(const Robot& robot) {
    const RobotDescription& d = robot.description();
    out_ << "<!-- " << detail::xml_comment_text(d.name)
         << ", written by armcap from its robot description.";
    if (!d.source.empty()) out_ << "\n     Source: " << detail::xml_comment_text(d.source);
    out_ << " -->\n"
         << "<mujoco model=\"" << detail::xml_escape(d.name) << "\">\n"
         << "  <compiler angle=\"radian\" autolimits=\"true\""
         << (std::any_of(d.joints.begin(), d.joints.end(),
                         [](const JointDescription& j) {
                           return breaks_triangle_inequality(principal_moments(j.link.inertia));
                         })
                 ? " balanceinertia=\"true\""
                 : "")
         << "/>\n"
         << "  <option gravity=\"" << vector(d.gravity) << "\"/>\n";
    overlay(robot);
    out_ << "  <worldbody>\n";
    std::string indent = "    ";
    for (int i = 0; i < robot.dof(); ++i) {
      body(robot.joint(i), i + 1, indent);
      indent += "  ";
    }
    const Eigen::Isometry3d tool = robot.tool();
    out_ << indent << "<site name=\"tool\"" << placed(tool) << "/>\n";
    for (int i = robot.dof(); i > 0; --i) {
      indent.resize(indent.size() - 2);
      out_ << indent << "</body>\n";
    }
    out_ << "  </worldbody>\n";
    actuators(robot);
    out_ << "</mujoco>\n";
    return out_.str();
  }

 private:
  // What MJCF has no place for (the servos in full, the supply, the tip it was written for),
  // as the overlay armcap reads back from the file (mjcf_armcap_overlay); MuJoCo skips a
  // comment. A comment may not hold "--", which JSON has only inside strings, where \u002d is
  // the same character.
  void overlay(const Robot& robot) {
    nlohmann::json json = urdf_overlay_json(robot);
    json["tip"] = "tool";
    // Moments MuJoCo balances: armcap reads the link's own back.
    for (const JointDescription& j : robot.description().joints)
      if (breaks_triangle_inequality(principal_moments(j.link.inertia))) {
        const Eigen::Matrix3d& I = j.link.inertia;
        json["inertia"][j.name] = {{"xx", I(0, 0)}, {"yy", I(1, 1)}, {"zz", I(2, 2)},
                                   {"xy", I(0, 1)}, {"xz", I(0, 2)}, {"yz", I(1, 2)}};
        if (notes_)
          notes_->push_back("joint " + j.name + "'s link has principal moments " +
                            moments_text(principal_moments(I)) +
                            " that break the triangle inequality: MuJoCo simulates them balanced "
                            "(balanceinertia), armcap reads the link's own from the overlay");
      }
    out_ << "  <!-- " << kMjcfOverlayMark
         << ": the actuators, supply and tip of the robot it was written from.\n    "
         << detail::embedded_json(json, "--", "\\u002d", "    ") << "\n  -->\n";
  }

  std::string vector(const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(17);
    s << detail::unsigned_zero(v.x()) << ' ' << detail::unsigned_zero(v.y()) << ' '
      << detail::unsigned_zero(v.z());
    return s.str();
  }

  // pos and quat attributes of a transform (quat left out where there is no rotation).
  std::string placed(const Eigen::Isometry3d& t) {
    std::string out = " pos=\"" + vector(t.translation()) + "\"";
    if (!t.linear().isIdentity(0.0)) {
      const Eigen::Quaterniond q(t.linear());
      std::ostringstream s;
      s.precision(17);
      s << detail::unsigned_zero(q.w()) << ' ' << detail::unsigned_zero(q.x()) << ' '
        << detail::unsigned_zero(q.y()) << ' ' << detail::unsigned_zero(q.z());
      out += " quat=\"" + s.str() + "\"";
    }
    return out;
  }

  // The link's inertia by its principal axes, computed here so that MuJoCo takes the moments as
  // they are rather than diagonalizing them itself.
  void inertial(const RigidBody& b, const std::string& indent) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(b.inertia);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = axes;
    frame.translation() = b.com;
    Eigen::Vector3d moments = eigen.eigenvalues();
    const bool floored = b.mass < kLeastMass || moments.minCoeff() < kLeastMoment;
    if (breaks_triangle_inequality(principal_moments(b.inertia)))
      out_ << indent
           << "<!-- These moments break the triangle inequality (no rigid body has "
              "them); MuJoCo refuses them unless it balances them (balanceinertia), "
              "so here its dynamics differ from armcap's. -->\n";
    for (int k = 0; k < 3; ++k) moments(k) = std::max(moments(k), kLeastMoment);
    if (floored)
      out_ << indent << "<!-- MuJoCo needs mass and moments above 1e-15: " << kLeastMass
           << " stands for less -->\n";
    out_ << indent << "<inertial" << placed(frame) << " mass=\"" << std::max(b.mass, kLeastMass)
         << "\" diaginertia=\"" << vector(moments) << "\"/>\n";
  }

  void body(const JointDescription& j, int number, const std::string& indent) {
    const Eigen::Isometry3d origin = pose_transform({j.origin->xyz, j.origin->rpy});
    out_ << indent << "<body name=\"link" << number << "\"" << placed(origin) << ">\n";
    const std::string inner = indent + "  ";
    inertial(j.link, inner);
    const Actuator* a = j.actuator ? &*j.actuator : nullptr;
    const double armature = joint_armature(a, j.armature);
    if (armature > 0.0)
      out_ << inner << "<!-- armature: "
           << (a && a->output_inertia() > 0.0
                   ? detail::xml_comment_text(a->name) + "'s output inertia"
                   : std::string("the joint's own"))
           << " -->\n";
    out_ << inner << "<joint name=\"" << detail::xml_escape(j.name) << "\" type=\""
         << (j.type == JointType::Prismatic ? "slide" : "hinge") << "\" axis=\""
         << vector(j.origin->axis) << "\"";
    if (j.limits.continuous)
      out_ << " limited=\"false\"";
    else
      out_ << " range=\"" << j.limits.lower << ' ' << j.limits.upper << "\"";
    // The friction the dynamics applies: none beside a servo with BAM's (joint_friction).
    const Friction friction = joint_friction(a, j.friction);
    out_ << " armature=\"" << armature << "\" damping=\"" << friction.viscous
         << "\" frictionloss=\"" << friction.coulomb << "\"/>\n";
  }

  // A motor per joint with a servo or an effort limit: its control is the joint torque, bounded
  // by the stall torque (or the limit).
  void actuators(const Robot& robot) {
    std::ostringstream motors;
    motors.precision(17);
    for (int i = 0; i < robot.dof(); ++i) {
      const JointDescription& j = robot.joint(i);
      if (!j.actuator && !j.effort_limit) continue;
      const double limit = j.actuator ? j.actuator->stall_torque : *j.effort_limit;
      const std::string source =
          j.actuator ? j.actuator->name + "'s stall torque (its catalog entry)" : j.effort_source;
      motors << "    <!-- " << detail::xml_comment_text(j.name) << ": "
             << detail::xml_comment_text(source) << " -->\n"
             << "    <motor name=\"" << detail::xml_escape(j.name) << "\" joint=\""
             << detail::xml_escape(j.name) << "\" gear=\"1\" forcerange=\"" << -limit << ' '
             << limit << "\" ctrlrange=\"" << -limit << ' ' << limit << "\"/>\n";
    }
    if (!motors.str().empty()) out_ << "  <actuator>\n" << motors.str() << "  </actuator>\n";
  }

  std::ostringstream out_;
  std::vector<std::string>* notes_;
};

}  // namespace

std::string robot_to_mjcf(const Robot& robot, std::vector<std::string>* notes) {
  return MjcfWriter(notes).write(origin_form(robot));
}

}  // namespace armcap
