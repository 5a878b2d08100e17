// A tree of links (urdfdom's model of a URDF, or an MJCF's bodies in the same form) to one
// serial chain: the chain's joints, the bodies riding on each chain link, and the tip's frame as
// the tool point.

#include "io/tree_chain.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/text_distance.hpp"
#include "armcap/core/units.hpp"

namespace armcap::detail {

namespace {

using urdf::Joint;

Eigen::Vector3d axis_of(const Joint& j) {
  return {j.axis.x, j.axis.y, j.axis.z};
}

bool movable(const Joint& j) {
  return j.type == Joint::REVOLUTE || j.type == Joint::CONTINUOUS || j.type == Joint::PRISMATIC;
}

class ChainBuilder {
 public:
  ChainBuilder(std::string path, const urdf::ModelInterface& model, const UrdfChain& chain,
               const TreeFormat& format, std::vector<std::string>* warnings)
      : path_(std::move(path)),
        model_(model),
        chain_(chain),
        format_(format),
        warnings_(warnings) {}

  RobotDescription build() {
    for (const auto& held_joint : chain_.frozen)
      if (!model_.getJoint(held_joint.first)) {
        std::vector<std::string> names;
        for (const auto& j : model_.joints_) names.push_back(j.first);
        fail("frozen", "no joint " + quoted_value(held_joint.first) + " in the file" +
                           did_you_mean(held_joint.first, names));
      }
    const urdf::LinkConstSharedPtr base = base_link();
    const urdf::LinkConstSharedPtr tip = tip_link(base);
    chain_links(base, tip);
    RobotDescription d;
    d.name = model_.getName();
    d.source = format_.name + " " + std::filesystem::path(path_).filename().string() + ", chain " +
               base->name + " -> " + tip->name;
    bodies_.assign(joints_.size(), {});
    ride(base, -1, Eigen::Isometry3d::Identity());
    for (std::size_t k = 0; k < joints_.size(); ++k) {
      JointDescription j = joints_[k];
      j.link = merged(bodies_[k]);
      d.joints.push_back(j);
    }
    // The tip link's frame is the tool point and where payloads are given.
    d.tool = transform_pose(tip_in_last_);
    d.payload_frame = d.tool;
    d.notes = notes_;
    if (!ground_links_.empty())
      d.notes.push_back("fixed to the base, moved by no joint: " + ground_links_);
    std::string names;
    for (const JointDescription& j : joints_) names += (names.empty() ? "" : ", ") + j.name;
    d.notes.insert(d.notes.begin(), "chain " + base->name + " -> " + tip->name + ", " +
                                        std::to_string(joints_.size()) + " joints: " + names);
    warn_gripper_at_the_end(tip);
    return d;
  }

 private:
  struct Part {
    std::string link;
    double mass;
    Eigen::Vector3d com;      // in the chain link's frame
    Eigen::Matrix3d inertia;  // about com, in the chain link's axes
  };

  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw InputError(path_, element, message);
  }
  void warn(const std::string& element, const std::string& message) const {
    if (warnings_) warnings_->push_back(path_ + ": " + element + ": " + message);
  }

  urdf::LinkConstSharedPtr link_named(const std::string& name, const char* option) const {
    if (const auto l = model_.getLink(name)) return l;
    std::vector<std::string> names;
    for (const auto& [n, l] : model_.links_) names.push_back(n);
    fail(option, "no " + format_.link + " " + quoted_value(name) + " in the file" +
                     did_you_mean(name, names));
  }

  urdf::LinkConstSharedPtr base_link() const {
    return chain_.base.empty() ? model_.getRoot() : link_named(chain_.base, "base");
  }

  std::string kind_of(const Joint& j) const {
    if (const auto k = format_.joint_kinds.find(j.name); k != format_.joint_kinds.end())
      return k->second;
    return j.type == Joint::FLOATING ? "floating" : "planar";
  }

  bool held(const Joint& j) const { return !movable(j) || chain_.frozen.count(j.name) > 0; }

  // The tip: given, or the deepest link moved by a joint that is neither held nor a mimic,
  // when those links lie on one path.
  // A default chain (no tip given) that ends in a gripper's jaw or finger joint: a prismatic
  // joint, one a mimic joint follows (the other jaw), or a revolute one whose name or whose
  // link's says so (jaw, gripper, finger). The Unitree Z1's and the Panda's default chains end
  // so, one joint more than the arm has, and the SO-101's URDF and SO-ARM100's MJCF in a
  // revolute jaw, which puts the payload point on the moving jaw.
  void warn_gripper_at_the_end(const urdf::LinkConstSharedPtr& tip) const {
    if (!chain_.tip.empty() || joints_.empty()) return;
    const JointDescription& last = joints_.back();
    std::string follower;
    for (const auto& [name, j] : model_.joints_)
      if (j->mimic && j->mimic->joint_name == last.name) follower = name;
    urdf::LinkConstSharedPtr before = tip;
    while (before && !(before->parent_joint && before->parent_joint->name == last.name))
      before = before->getParent();
    const std::string joint_word = gripper_word(last.name),
                      link_word = before ? gripper_word(before->name) : "";
    const std::string why = !follower.empty() ? "mimic joint " + follower + " follows it"
                            : last.type == JointType::Prismatic ? "prismatic"
                            : !joint_word.empty()               ? "its name says " + joint_word
                            : !link_word.empty() ? "its link's name says " + link_word
                                                 : "";
    if (why.empty()) return;
    const std::string parent = before && before->getParent() ? before->getParent()->name : "";
    warn("joint " + last.name, "the default chain ends in it, a gripper or finger joint (" + why +
                                   "), so the payload point rides on it; --tip " + parent +
                                   " leaves it out");
  }

  // The word of a gripper's joint or link in `names` (case aside), or "".
  static std::string gripper_word(std::string names) {
    std::transform(names.begin(), names.end(), names.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* word : {"jaw", "gripper", "finger"})
      if (names.find(word) != std::string::npos) return word;
    return "";
  }

  urdf::LinkConstSharedPtr tip_link(const urdf::LinkConstSharedPtr& base) const {
    if (!chain_.tip.empty()) {
      const auto tip = link_named(chain_.tip, "tip");
      for (auto l = tip; l; l = l->getParent())
        if (l == base) return tip;
      fail("tip", format_.link + " \"" + chain_.tip + "\" is not below the base " + format_.link +
                      " \"" + base->name + "\"");
    }
    std::vector<urdf::LinkConstSharedPtr> moved;
    const std::function<void(const urdf::LinkConstSharedPtr&)> walk =
        [&](const urdf::LinkConstSharedPtr& l) {
          for (const auto& c : l->child_links) {
            if (!held(*c->parent_joint) && !c->parent_joint->mimic) moved.push_back(c);
            walk(c);
          }
        };
    walk(base);
    if (moved.empty())
      fail("", "no movable joint below the base " + format_.link + " \"" + base->name + "\"");
    const auto below = [](const urdf::LinkConstSharedPtr& a, const urdf::LinkConstSharedPtr& b) {
      for (auto l = a->getParent(); l; l = l->getParent())
        if (l == b) return true;
      return false;
    };
    std::vector<std::string> tips;
    for (const auto& m : moved)
      if (std::none_of(moved.begin(), moved.end(), [&](const auto& o) { return below(o, m); }))
        tips.push_back(m->name);
    if (tips.size() > 1) {
      std::string list;
      for (const auto& t : tips) list += (list.empty() ? "" : ", ") + t;
      fail("tip",
           "the movable joints branch; choose the chain with --tip (or \"tip\" in an "
           "overlay): candidate tips are " +
               list);
    }
    return model_.getLink(tips.front());
  }

  // Walks the path base -> tip: each movable, not held joint becomes a robot joint; fixed and
  // held joints fold into the next joint's origin or into the tool point.
  void chain_links(const urdf::LinkConstSharedPtr& base, const urdf::LinkConstSharedPtr& tip) {
    std::vector<urdf::LinkConstSharedPtr> path;
    for (auto l = tip; l != base; l = l->getParent()) path.push_back(l);
    std::reverse(path.begin(), path.end());
    Eigen::Isometry3d in_segment = Eigen::Isometry3d::Identity();
    for (const auto& link : path) {
      const Joint& j = *link->parent_joint;
      on_chain_.insert(&j);
      if (j.type == Joint::FLOATING || j.type == Joint::PLANAR)
        fail("joint " + j.name, "is a " + kind_of(j) +
                                    " joint on the chain; armcap models serial chains of "
                                    "revolute and prismatic joints");
      if (held(j)) {
        in_segment = in_segment * joint_motion(j);
        continue;
      }
      joints_.push_back(chain_joint(j, in_segment * pose_of(j.parent_to_joint_origin_transform)));
      in_segment = Eigen::Isometry3d::Identity();
    }
    if (joints_.empty()) fail("tip", "no movable joint between the base and the tip");
    tip_in_last_ = in_segment;
  }

  // Every number was checked before urdfdom read it (check_urdf_numbers): what is left are the
  // relations between them.
  JointDescription chain_joint(const Joint& u, const Eigen::Isometry3d& origin) const {
    JointDescription j;
    j.name = u.name;
    j.type = u.type == Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    const PoseDescription pose = transform_pose(origin);
    j.origin = JointOrigin{pose.xyz, pose.rpy, checked_axis(u)};
    j.limits = {-kPi, kPi, std::nullopt, u.type == Joint::CONTINUOUS};
    if (u.limits) {
      if (u.type != Joint::CONTINUOUS) {
        if (!(u.limits->lower < u.limits->upper))
          fail("joint " + u.name, "limit lower " + std::to_string(u.limits->lower) +
                                      " is not below upper " + std::to_string(u.limits->upper));
        j.limits.lower = u.limits->lower;
        j.limits.upper = u.limits->upper;
      }
      if (u.limits->velocity > 0.0) j.limits.velocity = u.limits->velocity;
      if (u.limits->effort > 0.0)
        j.effort_limit = u.limits->effort;
      else if (format_.warn_zero_effort)
        warn("joint " + u.name, "effort=\"0\": no torque limit from the file");
    } else if (u.type != Joint::CONTINUOUS) {
      fail("joint " + u.name, format_.no_limit);
    }
    if (u.dynamics) {
      j.friction = {u.dynamics->damping, u.dynamics->friction};
    }
    return j;
  }

  Eigen::Vector3d checked_axis(const Joint& j) const {
    const Eigen::Vector3d axis = axis_of(j);
    const double norm = axis.norm();
    if (!std::isfinite(norm) || norm < 1e-9)
      fail("joint " + j.name, "has a zero <axis>; a joint needs a direction to move along");
    return axis / norm;
  }

  // The value a held joint keeps: the overlay's, a mimic's multiple of its master's, or 0.
  double held_value(const Joint& j) const {
    if (const auto f = chain_.frozen.find(j.name); f != chain_.frozen.end()) return f->second;
    if (j.mimic) {
      const auto master = chain_.frozen.find(j.mimic->joint_name);
      const double m = master == chain_.frozen.end() ? 0.0 : master->second;
      return j.mimic->multiplier * m + j.mimic->offset;
    }
    return 0.0;
  }

  // Parent link frame -> child link frame of a joint held at its value.
  Eigen::Isometry3d joint_motion(const Joint& j) const {
    Eigen::Isometry3d t = pose_of(j.parent_to_joint_origin_transform);
    if (!movable(j)) return t;
    const double v = held_value(j);
    if (v == 0.0) return t;
    const Eigen::Vector3d axis = checked_axis(j);
    if (j.type == Joint::PRISMATIC)
      t.translate(v * axis);
    else
      t.rotate(Eigen::AngleAxisd(v, axis));
    return t;
  }

  // Depth-first from the base: every link's inertial, placed in the frame of the chain link it
  // rides on (segment -1 is the base, which moves nothing).
  void ride(const urdf::LinkConstSharedPtr& link, int segment,
            const Eigen::Isometry3d& in_segment) {
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      if (segment < 0) {
        ground_links_ += (ground_links_.empty() ? "" : ", ") + link->name;
      } else {
        const Eigen::Isometry3d frame = in_segment * pose_of(in.origin);
        Eigen::Matrix3d I;
        I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
        const Eigen::Vector3d moments = principal_moments(I);
        if (!is_positive_semidefinite(I, moments))
          fail(format_.link + " " + link->name,
               "<inertia> must be positive semi-definite; its principal "
               "moments are " +
                   moments_text(moments));
        if (breaks_triangle_inequality(moments))
          warn(format_.link + " " + link->name,
               "principal moments " + moments_text(moments) +
                   " break the triangle inequality (no rigid body has "
                   "them); accepted");
        bodies_[static_cast<std::size_t>(segment)].push_back(
            {link->name, in.mass, frame.translation(),
             frame.linear() * I * frame.linear().transpose()});
      }
    }
    for (const auto& child : link->child_links) {
      const Joint& j = *child->parent_joint;
      const bool chain_joint = on_chain_.count(&j) > 0 && !held(j);
      if (chain_joint) {
        ride(child, segment + 1, Eigen::Isometry3d::Identity());
        continue;
      }
      if (movable(j) && segment >= 0 && on_chain_.count(&j) == 0)
        notes_.push_back("joint " + j.name + " (off the chain) held at " +
                         (j.type == Joint::PRISMATIC
                              ? fixed(held_value(j) * 1e3, 1) + " mm"
                              : fixed(held_value(j) * 180.0 / kPi, 1) + "°") +
                         "; " + format_.link + " " + child->name + " rides on " +
                         joints_[static_cast<std::size_t>(segment)].name + "'s link");
      ride(child, segment, in_segment * joint_motion(j));
    }
  }

  // One body from the parts riding on a chain link: masses add, the center of mass is their
  // mean, the inertias move to it by the parallel-axis rule.
  RigidBody merged(const std::vector<Part>& parts) {
    RigidBody b;
    for (const Part& p : parts) {
      b.mass += p.mass;
      b.com += p.mass * p.com;
    }
    if (b.mass > 0.0) b.com /= b.mass;
    for (const Part& p : parts)
      b.inertia += p.inertia + parallel_axis_inertia(p.mass, p.com - b.com);
    if (parts.size() > 1) {
      std::string names;
      for (const Part& p : parts) names += (names.empty() ? "" : ", ") + p.link;
      notes_.push_back("merged into one body: " + names);
    }
    return b;
  }

  std::string path_;
  const urdf::ModelInterface& model_;
  const UrdfChain& chain_;
  const TreeFormat& format_;
  std::vector<std::string>* warnings_;
  std::vector<JointDescription> joints_;
  std::set<const Joint*> on_chain_;
  std::vector<std::vector<Part>> bodies_;
  Eigen::Isometry3d tip_in_last_ = Eigen::Isometry3d::Identity();
  std::vector<std::string> notes_;
  std::string ground_links_;
};

}  // namespace

Eigen::Isometry3d pose_of(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const auto& r = p.rotation;
  // An exact identity where the file has no rotation: the dynamics recognize it.
  if (!(r.x == 0.0 && r.y == 0.0 && r.z == 0.0))
    t.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

RobotDescription tree_chain(const std::string& path, const urdf::ModelInterface& model,
                            const UrdfChain& chain, const TreeFormat& format,
                            std::vector<std::string>* warnings) {
  return ChainBuilder(path, model, chain, format, warnings).build();
}

}  // namespace armcap::detail
