// Loading robot files and writing them back out.

#include "armcap/io/robot_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/text_distance.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/mjcf_file.hpp"
#include "armcap/io/urdf_file.hpp"
#include "armcap/model/actuator_masses.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/model/supply_wiring.hpp"
#include "io/bam_friction.hpp"
#include "io/input_file.hpp"
#include "io/load_helpers.hpp"

namespace armcap {

namespace {

using detail::JsonNode;

// The catalog is read only when the robot names an actuator, and then once.
class CatalogSource {
 public:
  CatalogSource(const std::string& robot_file, const ActuatorCatalog* given)
      : robot_file_(robot_file), given_(given) {}

  const Actuator& lookup(const JsonNode& name_node) {
    const std::string name = name_node.string();
    const ActuatorCatalog& catalog = get(name_node);
    if (const Actuator* a = catalog.find(name)) return *a;
    throw name_node.error("actuator " + quoted_value(name) + " is not in the catalog " +
                          catalog.file + did_you_mean(name, catalog.names()));
  }

  /// The catalog the robot's actuators came from, if it named any.
  const ActuatorCatalog* used() const { return loaded_ ? loaded_.get() : given_; }

 private:
  const ActuatorCatalog& get(const JsonNode& requester) {
    if (given_) return *given_;
    if (!loaded_) {
      const std::string path = detail::sibling_path(robot_file_, "actuators.json");
      if (!detail::path_exists(path))
        requester.fail(
            "names a catalog actuator, but there is no " + path +
            "; load it with a catalog that has the actuator, or give the actuator inline");
      loaded_ = std::make_unique<ActuatorCatalog>(load_catalog(path));
    }
    return *loaded_;
  }

  std::string robot_file_;
  const ActuatorCatalog* given_;
  std::unique_ptr<ActuatorCatalog> loaded_;
};

JointLimits joint_limits(const std::optional<JsonNode>& node, JointType type, bool continuous,
                         std::optional<double>& effort) {
  const Dimension position = type == JointType::Revolute ? Dimension::Angle : Dimension::Length;
  const Dimension speed =
      type == JointType::Revolute ? Dimension::AngularVelocity : Dimension::LinearVelocity;
  JointLimits limits{-kPi, kPi, std::nullopt, continuous};
  if (!node) return limits;
  node->expect_object({"position", "velocity", "effort"});
  if (const auto e = node->find("effort"))
    effort =
        detail::positive(*e, type == JointType::Revolute ? Dimension::Torque : Dimension::Force);
  if (const auto p = node->find("position"); p && continuous) {
    p->fail("a continuous joint has no position limits");
  } else if (p) {
    p->expect_array(2, 2);
    limits.lower = type == JointType::Revolute ? p->at(std::size_t{0}).quantity(position)
                                               : detail::length(p->at(std::size_t{0}));
    limits.upper = type == JointType::Revolute ? p->at(std::size_t{1}).quantity(position)
                                               : detail::length(p->at(std::size_t{1}));
    if (!(limits.lower < limits.upper))
      p->fail("limits out of order: lower " + p->at(std::size_t{0}).shown() +
              " must be below upper " + p->at(std::size_t{1}).shown());
  } else if (type == JointType::Prismatic) {
    node->at("position");  // a prismatic joint has no natural range: it must be given
  }
  if (const auto v = node->find("velocity")) limits.velocity = detail::positive(*v, speed);
  return limits;
}

DhParameters dh_parameters(const JsonNode& node, JointType type) {
  node.expect_object({"a", "alpha", "d", "offset", "theta"});
  DhParameters p;
  p.a = detail::length(node.at("a"));
  p.alpha = node.at("alpha").quantity(Dimension::Angle);
  p.d = detail::length(node.at("d"));
  if (const auto n = node.find("offset"))
    p.offset = type == JointType::Revolute ? n->quantity(Dimension::Angle) : detail::length(*n);
  if (const auto n = node.find("theta")) {
    if (type == JointType::Revolute)
      n->fail("\"theta\" is the joint variable of a revolute joint; use \"offset\" for its zero");
    p.theta = n->quantity(Dimension::Angle);
  }
  return p;
}

Friction friction(const JsonNode& node, JointType type) {
  node.expect_object({"viscous", "coulomb"});
  const bool revolute = type == JointType::Revolute;
  Friction f;
  if (const auto v = node.find("viscous"))
    f.viscous =
        detail::non_negative(*v, revolute ? Dimension::RotaryDamping : Dimension::LinearDamping);
  if (const auto c = node.find("coulomb"))
    f.coulomb = detail::non_negative(*c, revolute ? Dimension::Torque : Dimension::Force);
  return f;
}

// A joint's actuator: a catalog name, or an actuator object given inline.
void set_actuator(JointDescription& j, const JsonNode& node, CatalogSource& catalogs) {
  if (node.json().is_string()) {
    j.actuator = catalogs.lookup(node);
  } else {
    j.actuator = detail::actuator(node);
    j.actuator_inline = true;
    j.actuator_file = node.file();
    j.actuator_pointer = node.path();
  }
}

// A joint's `kp`: the gain its servo's firmware is written with (Feetech's P_Coefficient,
// Dynamixel's Position P Gain), a positive number in the firmware's own units.
double firmware_gain(const JsonNode& node) {
  const double kp = detail::positive(node, Dimension::Dimensionless);
  if (kp > 1e5) node.fail("a firmware's position gain is at most 100000, got " + node.shown());
  return kp;
}

// URDF semantics: the joint frame is the parent link frame moved by `origin`, the motion about
// or along `axis` in that frame (a zero axis is refused by the Robot, at the same pointer).
JointOrigin joint_origin(const JsonNode& node, const std::optional<JsonNode>& axis) {
  const PoseDescription pose = detail::pose(node);
  JointOrigin o{pose.xyz, pose.rpy, Eigen::Vector3d::UnitZ()};
  if (axis) o.axis = axis->vector3(Dimension::Dimensionless);
  return o;
}

JointDescription joint(const JsonNode& node, CatalogSource& catalogs, Warnings* warnings) {
  node.expect_object({"name", "type", "dh", "origin", "axis", "limits", "link", "friction",
                      "armature", "actuator", "kp"});
  JointDescription j;
  j.name = node.at("name").name();
  if (j.name.empty()) node.at("name").fail("must not be empty");
  bool continuous = false;
  if (const auto t = node.find("type")) {
    const std::string type = detail::choice(*t, {"revolute", "continuous", "prismatic"});
    j.type = type == "prismatic" ? JointType::Prismatic : JointType::Revolute;
    continuous = type == "continuous";
  }
  const auto origin = node.find("origin");
  const auto axis = node.find("axis");
  if (origin) {
    if (node.find("dh")) node.at("dh").fail("a joint gives either \"dh\" or \"origin\", not both");
    j.origin = joint_origin(*origin, axis);
  } else {
    if (axis) axis->fail("\"axis\" goes with \"origin\"; a DH joint moves about its z axis");
    j.dh = dh_parameters(node.at("dh"), j.type);
  }
  j.limits = joint_limits(node.find("limits"), j.type, continuous, j.effort_limit);
  if (const auto l = node.find("link")) j.link = detail::rigid_body(*l, warnings);
  if (const auto f = node.find("friction")) j.friction = friction(*f, j.type);
  if (const auto a = node.find("armature"))
    j.armature = detail::non_negative(
        *a, j.type == JointType::Revolute ? Dimension::Inertia : Dimension::Mass);
  if (const auto a = node.find("actuator")) set_actuator(j, *a, catalogs);
  if (const auto k = node.find("kp")) j.kp = firmware_gain(*k);
  return j;
}

nlohmann::json thermal_json(const ThermalNetwork& t) {
  nlohmann::json out = {{"r_winding_housing", t.r_winding_housing},
                        {"r_housing_ambient", t.r_housing_ambient},
                        {"tau_winding", t.tau_winding},
                        {"tau_housing", t.tau_housing},
                        {"limit", t.limit}};
  if (!t.source.empty()) out["source"] = t.source;
  if (t.estimated) out["estimated"] = true;
  return out;
}

nlohmann::json actuator_to_json(const Actuator& a) {
  nlohmann::json out = {{"name", a.name},
                        {"vendor", a.vendor},
                        {"voltage", a.voltage},
                        {"stall_torque", a.stall_torque},
                        {"no_load_speed", a.no_load_speed},
                        {"gear_ratio", a.gear_ratio}};
  if (a.rated_torque) out["rated_torque"] = *a.rated_torque;
  if (a.mass) out["mass"] = *a.mass;
  if (a.rotor_inertia) out["rotor_inertia"] = *a.rotor_inertia;
  if (a.armature) out["armature"] = *a.armature;
  if (a.cost) out["cost"] = *a.cost;
  if (a.friction) out["friction"] = detail::gearbox_friction_json(a);
  if (a.current_limit) out["current_limit"] = *a.current_limit;
  if (a.thermal) out["thermal"] = thermal_json(*a.thermal);
  if (a.controller) {
    const PositionController& c = *a.controller;
    out["controller"] = {
        {"error_gain", c.error_gain}, {"max_duty", c.max_duty}, {"kp", c.kp}, {"source", c.source}};
    if (c.max_velocity) out["controller"]["max_velocity"] = *c.max_velocity;
  }
  if (a.resolution) out["resolution"] = *a.resolution;
  if (a.backlash) out["backlash"] = *a.backlash;
  if (a.stiffness) out["stiffness"] = *a.stiffness;
  if (a.overload_time) {
    out["overload"] = {{"time", *a.overload_time}};
    if (a.overload_torque) out["overload"]["torque"] = *a.overload_torque;
    if (a.overload_current) out["overload"]["current"] = *a.overload_current;
  }
  if (a.stall_current) out["stall_current"] = *a.stall_current;
  if (a.no_load_current) out["no_load_current"] = *a.no_load_current;
  if (a.idle_current) out["idle_current"] = *a.idle_current;
  if (!a.source.empty()) out["source"] = a.source;
  if (!a.curve.empty()) {
    out["torque_speed_curve"] = nlohmann::json::array();
    for (const auto& p : a.curve)
      out["torque_speed_curve"].push_back({{"speed", p.speed}, {"torque", p.torque}});
  }
  return out;
}

Robot built(RobotDescription d, const std::string& path) {
  // Where a servo with BAM's gearbox friction replaces what the file gave for the joint (an
  // MJCF's frictionloss and damping, a URDF's <dynamics>, a JSON joint's friction), say so.
  for (const JointDescription& j : d.joints) {
    const Friction used = joint_friction(j.actuator ? &*j.actuator : nullptr, j.friction);
    if (used.viscous == j.friction.viscous && used.coulomb == j.friction.coulomb) continue;
    const bool revolute = j.type == JointType::Revolute;
    std::string given;
    if (j.friction.viscous != 0.0)
      given = fixed(j.friction.viscous, 4) + (revolute ? " N·m·s/rad" : " N·s/m") + " viscous";
    if (j.friction.coulomb != 0.0)
      given += (given.empty() ? "" : ", ") + fixed(j.friction.coulomb, 4) +
               (revolute ? " N·m" : " N") + " Coulomb";
    d.notes.push_back("joint " + j.name + ": the file's friction (" + given + ") gives way to " +
                      j.actuator->name + "'s gearbox friction (BAM)");
  }
  try {
    return Robot(std::move(d));
  } catch (const InputError& e) {  // invariants the loader did not already check
    throw InputError(path, e.path(), e.message());
  }
}

// A robot of catalog servos with a supply of its own: the supply's voltage must be one its
// servos are described at (robot_at_supply), checked here so that no command fails on it later
// without naming this file.
Robot with_supply_checked(Robot robot, const std::string& path, const CatalogSource& catalogs) {
  if (robot.description().supply)
    in_file(path, [&] { return chain_joints(robot, *robot.description().supply); });
  if (robot.description().supply && catalogs.used()) {
    try {
      robot_at_supply(robot, Task{}, *catalogs.used());
    } catch (const InputError& e) {
      throw InputError(path, "/supply/voltage", e.message());
    }
  }
  return robot;
}

// "actuators_in_link_masses": the servo the file's link masses were drawn with (one catalog name
// or inline entry for every joint with an actuator, or an object of joint name: servo), where
// the overlay's actuator replaces it. Each joint's change of servo mass (kg), to be fixed where
// the servo sits (with_masses_at_joints): its new servo's mass less the one drawn.
template <class PerJoint>
std::vector<double> swapped_servo_masses(const JsonNode& root, RobotDescription& d,
                                         CatalogSource& catalogs, const PerJoint& per_joint) {
  std::vector<double> swapped(d.joints.size(), 0.0);
  const auto given = root.find("actuators_in_link_masses");
  if (!given) return swapped;
  if (!d.link_masses_include_actuators)
    given->fail(
        "names the servos the link masses include, but \"link_masses_include_actuators\" "
        "is false: the servos' own masses are added instead");
  const auto swap = [&](JointDescription& j, const JsonNode& node) {
    JointDescription drawn;
    set_actuator(drawn, node, catalogs);
    if (!j.actuator)
      node.fail("joint " + quoted_value(j.name) +
                " has no actuator in place of it (give it one in \"actuators\")");
    for (const Actuator* a : {&*drawn.actuator, &*j.actuator})
      if (!a->mass) node.fail("a servo swap needs both servos' masses; " + a->name + " gives none");
    const auto k = static_cast<std::size_t>(&j - d.joints.data());
    swapped[k] = *j.actuator->mass - *drawn.actuator->mass;
    if (k > 0 && d.joints[k - 1].link.mass + swapped[k] <= 0.0)
      node.fail("the link before joint " + quoted_value(j.name) + " (" +
                fixed(d.joints[k - 1].link.mass, 4) + " kg) is lighter than the " +
                fixed(-swapped[k], 4) + " kg the swap takes out");
  };
  if (given->json().is_object() && !given->json().contains("name")) {
    per_joint("actuators_in_link_masses", "servo", swap);
  } else {
    for (JointDescription& j : d.joints)
      if (j.actuator) swap(j, *given);
  }
  return swapped;
}

// A URDF's or an MJCF's chain, from the file's path and text (urdf_description,
// mjcf_description).
using TreeReader = RobotDescription (*)(const std::string&, const std::string&, const UrdfChain&,
                                        std::vector<std::string>*);

// What an overlay adds to the tree file's chain: the chain itself, held joints, actuators by
// joint name, a tool point and where payloads go (both in the tip's frame), gravity, a supply.
// `keys` are the fields the overlay's kind allows; `tree` the file it overlays, `text` its text,
// `read` its format's reader.
Robot overlaid_tree(const JsonNode& root, std::initializer_list<std::string_view> keys,
                    const std::string& tree, const std::string& text, TreeReader read,
                    const std::string& path, CatalogSource& catalogs, const UrdfChain& given,
                    Warnings* warnings) {
  root.expect_object(keys);
  UrdfChain chain = given;
  if (const auto t = root.find("tip"); t && chain.tip.empty()) chain.tip = t->string();
  if (const auto b = root.find("base"); b && chain.base.empty()) chain.base = b->string();
  if (const auto f = root.find("frozen")) {
    if (!f->json().is_object()) f->fail("must be an object of joint name: value");
    for (const auto& item : f->json().items())
      chain.frozen[item.key()] = f->at(item.key()).quantity({Dimension::Angle, Dimension::Length});
  }
  RobotDescription d = read(tree, text, chain, warnings);
  if (const auto n = root.find("name")) d.name = n->name();
  if (const auto s = root.find("source")) d.source = s->string() + " (" + d.source + ")";
  if (const auto g = root.find("gravity")) d.gravity = g->vector3(Dimension::LinearAcceleration);
  const Eigen::Isometry3d tip = pose_transform(d.tool);
  if (const auto t = root.find("tool"))
    d.tool = transform_pose(tip * pose_transform(detail::pose(*t)));
  if (const auto p = root.find("payload_frame"))
    d.payload_frame = transform_pose(tip * pose_transform(detail::pose(*p)));
  // An object of joint name: value, each naming a joint of the chain.
  const auto per_joint = [&](const char* key, const char* what, const auto& apply) {
    const auto a = root.find(key);
    if (!a) return;
    if (!a->json().is_object()) a->fail(std::string("must be an object of joint name: ") + what);
    for (const auto& item : a->json().items()) {
      const std::string& name = item.key();
      const JsonNode node = a->at(name);
      const auto joint = std::find_if(d.joints.begin(), d.joints.end(),
                                      [&](const JointDescription& j) { return j.name == name; });
      if (joint == d.joints.end()) {
        std::vector<std::string> names;
        for (const auto& j : d.joints) names.push_back(j.name);
        node.fail("no joint " + quoted_value(name) + " on the chain" + did_you_mean(name, names));
      }
      apply(*joint, node);
    }
  };
  per_joint("actuators", "actuator",
            [&](JointDescription& j, const JsonNode& node) { set_actuator(j, node, catalogs); });
  // A link's inertia about its center of mass in its joint's frame, in place of the file's
  // (what an MJCF written by armcap keeps where MuJoCo would balance the moments).
  per_joint("inertia", "inertia", [&](JointDescription& j, const JsonNode& node) {
    j.link.inertia = detail::inertia_tensor(node, warnings);
  });
  // The joint's own armature, which URDF has no element for (an MJCF joint's `armature`).
  per_joint("armature", "armature", [](JointDescription& j, const JsonNode& node) {
    j.armature = detail::non_negative(
        node, j.type == JointType::Revolute ? Dimension::Inertia : Dimension::Mass);
  });
  // The firmware gain its owner writes: one for every joint, or an object of joint name: gain.
  if (const auto k = root.find("kp"); k && k->json().is_number()) {
    for (auto& j : d.joints) j.kp = firmware_gain(*k);
  } else {
    per_joint("kp", "firmware gain kp",
              [](JointDescription& j, const JsonNode& node) { j.kp = firmware_gain(node); });
  }
  if (const auto m = root.find("link_masses_include_actuators"))
    d.link_masses_include_actuators = m->boolean();
  const std::vector<double> swapped = swapped_servo_masses(root, d, catalogs, per_joint);
  if (const auto s = root.find("supply")) d.supply = detail::supply(*s);
  if (const auto a = root.find("ambient_temperature"))
    d.ambient_temperature = detail::ambient_temperature(*a);
  if (const auto c = root.find("claims")) d.claims = detail::maker_claims(*c);
  return with_supply_checked(with_masses_at_joints(built(std::move(d), path), swapped), path,
                             catalogs);
}

// An overlay robot file names a URDF or an MJCF file (`key`) and adds what the vendor's file
// lacks.
Robot load_overlay(const JsonNode& root, const std::string& key, const std::string& path,
                   CatalogSource& catalogs, const UrdfChain& given, Warnings* warnings) {
  if (key == "urdf" && root.has("mjcf"))
    root.at("mjcf").fail("an overlay names a URDF or an MJCF file, not both");
  const JsonNode file_node = root.at(key);
  const std::string named = file_node.string();
  const bool mjcf = key == "mjcf";
  if (named.empty())
    file_node.fail(std::string("must name the ") + (mjcf ? "MJCF" : "URDF") + " file, got \"\"");
  const std::string tree = detail::sibling_path(path, named);
  // The tree file's own errors name it and its line; one that is not there at all is this
  // file's error.
  try {
    detail::require_regular_file(tree);
  } catch (const InputError&) {
    file_node.fail("names " + quoted_value(tree) + ", which " +
                   (detail::path_exists(tree) ? "is not a regular file" : "does not exist"));
  }
  return overlaid_tree(
      root,
      {"schema", "name", "source", key, "tip", "base", "frozen", "actuators", "armature", "inertia",
       "tool", "payload_frame", "gravity", "supply", "ambient_temperature",
       "link_masses_include_actuators", "actuators_in_link_masses", "claims", "kp"},
      tree, detail::read_input_file(tree, "XML"),
      mjcf ? TreeReader{&mjcf_description} : TreeReader{&urdf_description}, path, catalogs, given,
      warnings);
}

// A tree file's own overlay, `json`, as `convert --to urdf` and `--to mjcf` write it (an <armcap>
// element, a comment): errors in it name the file and `where`.
Robot own_overlay(const std::string& path, const std::string& text, const std::string& json,
                  const std::string& where, TreeReader read, const ActuatorCatalog* catalog,
                  Warnings* warnings, const UrdfChain& chain) {
  const std::string label = path + " " + where;
  const nlohmann::json doc = detail::parse_json_text(json, label);
  const JsonNode root(doc, label);
  detail::expect_schema(root, kRobotSchema);
  CatalogSource catalogs(path, catalog);
  return overlaid_tree(
      root,
      {"schema", "name", "source", "tip", "base", "frozen", "actuators", "armature", "inertia",
       "tool", "payload_frame", "gravity", "supply", "ambient_temperature",
       "link_masses_include_actuators", "actuators_in_link_masses", "claims", "kp"},
      path, text, read, path, catalogs, chain, warnings);
}

// A URDF, read once, that may carry its own overlay in an <armcap> element.
Robot load_urdf(const std::string& path, const std::string& text, const ActuatorCatalog* catalog,
                Warnings* warnings, const UrdfChain& chain) {
  const std::optional<std::string> own = urdf_armcap_element(path, text);
  if (!own) return built(urdf_description(path, text, chain, warnings), path);
  return own_overlay(path, text, *own, "<armcap>", &urdf_description, catalog, warnings, chain);
}

// An .xml file: MJCF by its <mujoco> root (with its own overlay in a comment, when armcap wrote
// it), else a URDF (whose reader names what is wrong).
Robot load_xml(const std::string& path, const ActuatorCatalog* catalog, Warnings* warnings,
               const UrdfChain& chain) {
  const std::string text = detail::read_input_file(path, "XML");
  if (!is_mjcf_text(text)) return load_urdf(path, text, catalog, warnings, chain);
  const std::optional<std::string> own = mjcf_armcap_overlay(text);
  if (!own) return built(mjcf_description(path, text, chain, warnings), path);
  return own_overlay(path, text, *own, std::string("<!-- ") + kMjcfOverlayMark + " -->",
                     &mjcf_description, catalog, warnings, chain);
}

}  // namespace

Robot load_robot(const std::string& path, const ActuatorCatalog* catalog, Warnings* warnings,
                 const UrdfChain& chain) {
  if (is_urdf_path(path))
    return load_urdf(path, detail::read_input_file(path, "XML"), catalog, warnings, chain);
  if (is_xml_path(path)) return load_xml(path, catalog, warnings, chain);
  const nlohmann::json doc = detail::read_json_file(path);
  const JsonNode root(doc, path);
  CatalogSource catalogs(path, catalog);
  for (const char* key : {"urdf", "mjcf"})
    if (root.json().is_object() && root.has(key)) {
      detail::expect_schema(root, kRobotSchema);
      return load_overlay(root, key, path, catalogs, chain, warnings);
    }
  if (!chain.tip.empty() || !chain.base.empty())
    throw ArgumentError(chain.tip.empty() ? "base" : "tip",
                        "chooses a chain of a URDF or MJCF robot; " + path + " is a robot file");
  detail::expect_schema(root, kRobotSchema);
  root.expect_object({"schema", "name", "source", "convention", "gravity", "base", "joints", "tool",
                      "payload_frame", "supply", "ambient_temperature",
                      "link_masses_include_actuators", "claims"});
  RobotDescription d;
  d.name = root.at("name").name();
  if (const auto s = root.find("source")) d.source = s->string();
  if (const auto c = root.find("convention"))
    d.convention = detail::choice(*c, {"standard", "modified"}) == "standard"
                       ? DhConvention::Standard
                       : DhConvention::Modified;
  if (const auto g = root.find("gravity")) {
    d.gravity = g->vector3(Dimension::LinearAcceleration);
    if (d.gravity.norm() > 100.0) g->fail("gravity above 100 m/s²; check the unit");
  }
  const JsonNode joints = root.at("joints");
  const std::size_t n = joints.expect_array(1, kMaxJoints);
  std::set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    d.joints.push_back(joint(joints.at(i), catalogs, warnings));
    if (!names.insert(d.joints.back().name).second)
      joints.at(i).at("name").fail("joint name \"" + d.joints.back().name + "\" is used twice");
  }
  if (const auto t = root.find("tool")) d.tool = detail::pose(*t);
  if (const auto b = root.find("base")) d.base = detail::pose(*b);
  if (const auto f = root.find("payload_frame")) d.payload_frame = detail::pose(*f);
  if (const auto s = root.find("supply")) d.supply = detail::supply(*s);
  if (const auto a = root.find("ambient_temperature"))
    d.ambient_temperature = detail::ambient_temperature(*a);
  if (const auto c = root.find("claims")) d.claims = detail::maker_claims(*c);
  if (const auto m = root.find("link_masses_include_actuators"))
    d.link_masses_include_actuators = m->boolean();
  return with_supply_checked(built(std::move(d), path), path, catalogs);
}

namespace {

nlohmann::json pose_json(const PoseDescription& p) {
  return nlohmann::json{{"xyz", vector_json(p.xyz)}, {"rpy", vector_json(p.rpy)}};
}

nlohmann::json supply_json(const Supply& supply) {
  nlohmann::json out = {{"voltage", supply.voltage}, {"regeneration", supply.regeneration}};
  if (supply.current_limit) out["current_limit"] = *supply.current_limit;
  if (supply.capacity) out["capacity"] = *supply.capacity;
  if (supply.output_resistance > 0.0) out["output_resistance"] = supply.output_resistance;
  for (const ChainSegment& s : supply.chain) {
    nlohmann::json segment = {{"resistance", s.resistance}};
    if (s.joint_number > 0)
      segment["joint"] = s.joint_number;
    else
      segment["joint"] = s.joint_name;
    if (s.rating) segment["rating"] = *s.rating;
    out["chain"].push_back(segment);
  }
  return out;
}

}  // namespace

nlohmann::json urdf_overlay_json(const Robot& robot) {
  const RobotDescription& d = robot.description();
  nlohmann::json out = {{"schema", kRobotSchema},
                        {"tip", "tool_link"},
                        {"gravity", vector_json(d.gravity)},
                        {"link_masses_include_actuators", d.link_masses_include_actuators}};
  if (!d.source.empty()) out["source"] = d.source;
  const Eigen::Isometry3d payload_in_tool =
      pose_transform(d.tool).inverse() * pose_transform(d.payload_frame);
  if (!payload_in_tool.isApprox(Eigen::Isometry3d::Identity(), 1e-15))
    out["payload_frame"] = pose_json(transform_pose(payload_in_tool));
  if (d.supply) out["supply"] = supply_json(*d.supply);
  if (d.ambient_temperature) out["ambient_temperature"] = *d.ambient_temperature;
  if (!d.claims.empty()) out["claims"] = detail::maker_claims_json(d.claims);
  nlohmann::json actuators = nlohmann::json::object();
  for (const auto& j : d.joints)
    if (j.actuator) actuators[j.name] = actuator_to_json(*j.actuator);
  if (!actuators.empty()) out["actuators"] = actuators;
  nlohmann::json gains = nlohmann::json::object();
  for (const auto& j : d.joints)
    if (j.kp) gains[j.name] = *j.kp;
  if (!gains.empty()) out["kp"] = gains;
  nlohmann::json armature = nlohmann::json::object();
  for (const auto& j : d.joints)
    if (j.armature > 0.0) armature[j.name] = j.armature;
  if (!armature.empty()) out["armature"] = armature;
  return out;
}

nlohmann::json robot_to_json(const Robot& robot) {
  const RobotDescription& d = robot.description();
  nlohmann::json out = {
      {"schema", kRobotSchema},
      {"name", d.name},
      {"source", d.source},
      {"convention", d.convention == DhConvention::Standard ? "standard" : "modified"},
      {"gravity", vector_json(d.gravity)},
      {"link_masses_include_actuators", d.link_masses_include_actuators},
      {"tool", pose_json(d.tool)}};
  if (!is_identity(d.base)) out["base"] = pose_json(d.base);
  if (!is_identity(d.payload_frame)) out["payload_frame"] = pose_json(d.payload_frame);
  if (d.supply) out["supply"] = supply_json(*d.supply);
  if (d.ambient_temperature) out["ambient_temperature"] = *d.ambient_temperature;
  if (!d.claims.empty()) out["claims"] = detail::maker_claims_json(d.claims);
  out["joints"] = nlohmann::json::array();
  for (const auto& j : d.joints) {
    const Eigen::Matrix3d& I = j.link.inertia;
    nlohmann::json limits;
    if (!j.limits.continuous) limits["position"] = {j.limits.lower, j.limits.upper};
    if (j.limits.velocity) limits["velocity"] = *j.limits.velocity;
    if (j.effort_limit) limits["effort"] = *j.effort_limit;
    nlohmann::json js = {{"name", j.name},
                         {"type", j.type == JointType::Prismatic ? "prismatic"
                                  : j.limits.continuous          ? "continuous"
                                                                 : "revolute"}};
    if (j.origin) {
      js["origin"] = pose_json({j.origin->xyz, j.origin->rpy});
      js["axis"] = vector_json(j.origin->axis);
    } else {
      js["dh"] = {{"a", j.dh.a}, {"alpha", j.dh.alpha}, {"d", j.dh.d}, {"offset", j.dh.offset}};
      if (j.type == JointType::Prismatic) js["dh"]["theta"] = j.dh.theta;
    }
    if (!limits.empty()) js["limits"] = limits;
    js["link"] = {{"mass", j.link.mass},
                  {"com", vector_json(j.link.com)},
                  {"inertia",
                   {{"xx", I(0, 0)},
                    {"yy", I(1, 1)},
                    {"zz", I(2, 2)},
                    {"xy", I(0, 1)},
                    {"xz", I(0, 2)},
                    {"yz", I(1, 2)}}}};
    js["friction"] = {{"viscous", j.friction.viscous}, {"coulomb", j.friction.coulomb}};
    if (j.armature > 0.0) js["armature"] = j.armature;
    if (j.kp) js["kp"] = *j.kp;
    if (j.actuator)
      js["actuator"] =
          j.actuator_inline ? actuator_to_json(*j.actuator) : nlohmann::json(j.actuator->name);
    out["joints"].push_back(js);
  }
  return out;
}

}  // namespace armcap
