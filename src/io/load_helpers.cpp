#include "io/load_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "armcap/core/number_text.hpp"
#include "armcap/core/text_distance.hpp"
#include "armcap/io/robot_file.hpp"
#include "io/bam_friction.hpp"

namespace armcap::detail {

namespace {

// "a robot" for "armcap.robot/1", ...; "" for a tag armcap does not write.
std::string kind_of_schema(std::string_view tag) {
  if (tag == "armcap.robot/1") return "a robot";
  if (tag == "armcap.task/1") return "a task";
  if (tag == "armcap.catalog/1") return "an actuator catalog";
  if (tag == "armcap.sweep/1") return "a sweep";
  return "";
}

}  // namespace

void expect_schema(const JsonNode& root, const char* expected) {
  if (!root.json().is_object()) return;  // expect_object says what it is
  const JsonNode schema = root.at("schema");
  const std::string tag = schema.string();
  if (tag == expected) return;
  // A file of another kind given in this one's place: say what it is and where it goes.
  if (const std::string kind = kind_of_schema(tag); !kind.empty())
    schema.fail("this is " + kind + " file (\"" + tag + "\"), where " + kind_of_schema(expected) +
                " file (\"" + expected +
                "\") was expected: commands take the robot first, then the task (armcap "
                "payload ROBOT TASK); a catalog goes after --catalog, a sweep to armcap sweep");
  schema.fail("unknown schema " + quoted_value(tag) + ", expected \"" + expected + "\"" +
              did_you_mean(tag, {expected}));
}

double length(const JsonNode& node) {
  return node.quantity(Dimension::Length);
}

double mass(const JsonNode& node) {
  const double v = node.quantity(Dimension::Mass);
  if (v < 0.0) node.fail("must be a non-negative mass, got " + node.shown());
  return v;
}

Eigen::Vector3d position(const JsonNode& node) {
  node.expect_array(3, 3);
  return {length(node.at(std::size_t{0})), length(node.at(std::size_t{1})),
          length(node.at(std::size_t{2}))};
}

PoseDescription pose(const JsonNode& node) {
  node.expect_object({"xyz", "rpy"});
  PoseDescription p;
  if (const auto x = node.find("xyz")) p.xyz = position(*x);
  if (const auto r = node.find("rpy")) p.rpy = r->vector3(Dimension::Angle);
  return p;
}

Supply supply(const JsonNode& node) {
  node.expect_object(
      {"voltage", "current_limit", "capacity", "regeneration", "output_resistance", "chain"});
  Supply s;
  s.voltage = positive(node.at("voltage"), Dimension::Voltage);
  if (const auto c = node.find("current_limit")) s.current_limit = positive(*c, Dimension::Current);
  if (const auto c = node.find("capacity")) s.capacity = positive(*c, Dimension::Charge);
  if (const auto r = node.find("regeneration")) s.regeneration = r->boolean();
  if (const auto r = node.find("output_resistance"))
    s.output_resistance = non_negative(*r, Dimension::Resistance);
  if (const auto c = node.find("chain")) {
    const std::size_t n = c->expect_array(1, kMaxJoints);
    for (std::size_t i = 0; i < n; ++i) {
      const JsonNode segment = c->at(i);
      segment.expect_object({"joint", "resistance", "rating"});
      ChainSegment cs;
      const JsonNode joint = segment.at("joint");
      if (joint.json().is_number())
        cs.joint_number = static_cast<int>(joint.integer(1, kMaxJoints));
      else
        cs.joint_name = joint.name();
      cs.resistance = non_negative(segment.at("resistance"), Dimension::Resistance);
      if (const auto r = segment.find("rating")) cs.rating = positive(*r, Dimension::Current);
      s.chain.push_back(cs);
    }
  }
  return s;
}

double ambient_temperature(const JsonNode& node) {
  const double t = node.quantity(Dimension::Temperature);
  if (t < -50.0 || t > 150.0)
    node.fail("the air around an arm is between -50 °C and 150 °C, got " + node.shown());
  return t;
}

std::vector<MakerClaim> maker_claims(const JsonNode& node) {
  node.expect_object({"payload", "reach", "repeatability", "max_speed", "mass"});  // kClaimKeys
  std::vector<MakerClaim> out;
  for (std::size_t k = 0; k < kClaimKeys.size(); ++k) {
    const auto c = node.find(kClaimKeys[k]);
    if (!c) continue;
    c->expect_object({"value", "source"});
    MakerClaim claim;
    claim.what = static_cast<ClaimKind>(k);
    const JsonNode value = c->at("value");
    switch (claim.what) {
      case ClaimKind::Payload:
      case ClaimKind::Mass:
        claim.value = value.quantity(Dimension::Mass);
        break;
      case ClaimKind::Reach:
      case ClaimKind::Repeatability:
        claim.value = value.quantity(Dimension::Length);
        break;
      case ClaimKind::MaxSpeed:
        claim.value = value.quantity({Dimension::LinearVelocity, Dimension::AngularVelocity});
        // A plain number is SI m/s; a text says by its unit which speed it is.
        claim.angular = value.json().is_string() &&
                        parse_quantity_text(value.string()).dimension == Dimension::AngularVelocity;
        break;
    }
    if (!(claim.value > 0.0))
      value.fail("a maker's claim is a positive figure, got " + value.shown());
    claim.given = value.json().is_string() ? value.string() : value.shown();
    claim.source = c->at("source").string();
    if (claim.source.empty()) c->at("source").fail("must say where the maker states it");
    out.push_back(claim);
  }
  return out;
}

nlohmann::json maker_claims_json(const std::vector<MakerClaim>& claims) {
  nlohmann::json out = nlohmann::json::object();
  for (const MakerClaim& c : claims)
    out[kClaimKeys[static_cast<std::size_t>(c.what)]] = {{"value", c.given}, {"source", c.source}};
  return out;
}

ThermalNetwork thermal_network(const JsonNode& node) {
  node.expect_object({"r_winding_housing", "r_housing_ambient", "tau_winding", "tau_housing",
                      "limit", "source", "estimated"});
  ThermalNetwork t;
  // What a servo's network can be: resistances of a thousandth to a thousand kelvin per watt (a
  // servo sheds from 1 mW to 1 kW per kelvin), time constants of 10 ms to 10⁶ s; outside them
  // the temperatures become infinite or meaningless, not large.
  const auto within = [](const JsonNode& n, Dimension d, double least, double most,
                         const char* what) {
    const double v = positive(n, d);
    if (v < least || v > most)
      n.fail(std::string("a servo's ") + what + " is " + fixed(least, least < 1 ? 3 : 0) + " to " +
             fixed(most, 0) + " " + std::string(si_unit(d)) + ", got " + n.shown());
    return v;
  };
  t.r_winding_housing = within(node.at("r_winding_housing"), Dimension::ThermalResistance, 1e-3,
                               1e3, "thermal resistance");
  t.r_housing_ambient = within(node.at("r_housing_ambient"), Dimension::ThermalResistance, 1e-3,
                               1e3, "thermal resistance");
  t.tau_winding = within(node.at("tau_winding"), Dimension::Time, 1e-2, 1e6, "time constant");
  t.tau_housing = within(node.at("tau_housing"), Dimension::Time, 1e-2, 1e6, "time constant");
  const JsonNode limit = node.at("limit");
  t.limit = limit.quantity(Dimension::Temperature);
  if (t.limit <= 0.0 || t.limit > 300.0)
    limit.fail("a servo's temperature limit is above 0 °C and at most 300 °C, got " +
               limit.shown());
  if (const auto s = node.find("source")) t.source = s->string();
  if (const auto e = node.find("estimated")) t.estimated = e->boolean();
  if (t.estimated && t.source.empty())
    node.fail("is an estimate: say in \"source\" how it was made");
  return t;
}

PositionController position_controller(const JsonNode& node) {
  node.expect_object({"error_gain", "max_duty", "max_velocity", "kp", "source", "notes"});
  PositionController c;
  c.error_gain = positive(node.at("error_gain"), Dimension::Dimensionless);
  const JsonNode duty = node.at("max_duty");
  c.max_duty = positive(duty, Dimension::Dimensionless);
  if (c.max_duty > 1.0)
    duty.fail("is a share of the full duty, above 0 and at most 1, got " + duty.shown());
  if (const auto n = node.find("max_velocity"))
    c.max_velocity = positive(*n, Dimension::AngularVelocity);
  c.kp = positive(node.at("kp"), Dimension::Dimensionless);
  c.source = node.at("source").string();
  if (c.source.empty()) node.at("source").fail("must say where the gains come from");
  if (const auto n = node.find("notes")) n->string();
  return c;
}

RigidBody rigid_body(const JsonNode& node, Warnings* warnings) {
  node.expect_object({"mass", "com", "inertia"});
  RigidBody body;
  body.mass = mass(node.at("mass"));
  if (const auto c = node.find("com")) body.com = position(*c);
  if (const auto i = node.find("inertia")) body.inertia = inertia_tensor(*i, warnings);
  return body;
}

double positive(const JsonNode& node, Dimension dim) {
  const double v = node.quantity(dim);
  if (!(v > 0.0))
    node.fail("must be positive: " + dimension_phrase(dim) + " above zero, got " + node.shown());
  return v;
}

double non_negative(const JsonNode& node, Dimension dim) {
  const double v = node.quantity(dim);
  if (v < 0.0)
    node.fail("must be non-negative: " + dimension_phrase(dim) + " of zero or more, got " +
              node.shown());
  return v;
}

Eigen::Matrix3d inertia_tensor(const JsonNode& node, Warnings* warnings) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (node.json().is_object()) {
    node.expect_object({"xx", "yy", "zz", "xy", "xz", "yz"});
    I(0, 0) = node.at("xx").quantity(Dimension::Inertia);
    I(1, 1) = node.at("yy").quantity(Dimension::Inertia);
    I(2, 2) = node.at("zz").quantity(Dimension::Inertia);
    const auto product = [&](const char* key) {
      const auto n = node.find(key);
      return n ? n->quantity(Dimension::Inertia) : 0.0;
    };
    I(0, 1) = I(1, 0) = product("xy");
    I(0, 2) = I(2, 0) = product("xz");
    I(1, 2) = I(2, 1) = product("yz");
  } else if (node.json().is_array() && !node.json().empty() && node.json()[0].is_array()) {
    node.expect_array(3, 3);
    for (std::size_t r = 0; r < 3; ++r) {
      const JsonNode row = node.at(r);
      row.expect_array(3, 3);
      for (std::size_t c = 0; c < 3; ++c)
        I(static_cast<int>(r), static_cast<int>(c)) = row.at(c).quantity(Dimension::Inertia);
    }
    if ((I - I.transpose()).cwiseAbs().maxCoeff() >
        1e-12 * std::max(1e-12, I.cwiseAbs().maxCoeff()))
      node.fail("inertia tensor must be symmetric");
  } else {
    node.expect_array(3, 3);
    for (std::size_t k = 0; k < 3; ++k)
      I(static_cast<int>(k), static_cast<int>(k)) = node.at(k).quantity(Dimension::Inertia);
  }
  const Eigen::Vector3d moments = principal_moments(I);
  if (!is_positive_semidefinite(I, moments))
    node.fail("inertia tensor must be positive semi-definite; its principal moments are " +
              moments_text(moments));
  if (warnings && breaks_triangle_inequality(moments))
    warnings->push_back(node.file() + ": " + node.path() + ": principal moments " +
                        moments_text(moments) +
                        " break the triangle inequality (no rigid body has them); accepted");
  return I;
}

namespace {

// The servo's current limit and overload protection, once its electrical figures and BAM's kt
// are known (they turn a current into a torque).
void read_protection(const JsonNode& node, Actuator& a) {
  const auto as_torque = [&](const JsonNode& n, double amps) {
    if (!a.torque_at_current(amps))
      n.fail(
          "a current needs the actuator's stall_current, or BAM's kt in its friction, to "
          "become a torque");
    if (amps <= a.no_load_current.value_or(0.0))
      n.fail("must be above the no-load current, got " + n.shown());
  };
  if (const auto n = node.find("current_limit")) {
    a.current_limit = positive(*n, Dimension::Current);
    as_torque(*n, *a.current_limit);
  }
  const auto overload = node.find("overload");
  if (!overload) return;
  overload->expect_object({"torque", "current", "time"});
  const auto torque = overload->find("torque"), current = overload->find("current");
  if (torque.has_value() == current.has_value())
    overload->fail("needs its threshold as \"torque\" or as \"current\" (one of them)");
  if (torque) a.overload_torque = positive(*torque, Dimension::Torque);
  if (current) {
    a.overload_current = positive(*current, Dimension::Current);
    as_torque(*current, *a.overload_current);
  }
  a.overload_time = non_negative(overload->at("time"), Dimension::Time);
}

}  // namespace

Actuator actuator(const JsonNode& node) {
  node.expect_object({"name",
                      "vendor",
                      "voltage",
                      "stall_torque",
                      "no_load_speed",
                      "rated_torque",
                      "mass",
                      "gear_ratio",
                      "rotor_inertia",
                      "armature",
                      "source",
                      "notes",
                      "torque_speed_curve",
                      "cost",
                      "stall_current",
                      "no_load_current",
                      "idle_current",
                      "friction",
                      "current_limit",
                      "overload",
                      "thermal",
                      "resolution",
                      "backlash",
                      "stiffness",
                      "controller"});
  node.require({"name", "vendor", "voltage", "stall_torque", "no_load_speed"});
  Actuator a;
  a.name = node.at("name").name();
  if (a.name.empty()) node.at("name").fail("must not be empty");
  a.vendor = node.at("vendor").string();
  a.voltage = positive(node.at("voltage"), Dimension::Voltage);
  a.stall_torque = positive(node.at("stall_torque"), Dimension::Torque);
  a.no_load_speed = positive(node.at("no_load_speed"), Dimension::AngularVelocity);
  if (const auto n = node.find("rated_torque")) {
    a.rated_torque = positive(*n, Dimension::Torque);
    if (*a.rated_torque > a.stall_torque)
      n->fail("rated (continuous) torque is above the stall torque");
  }
  if (const auto n = node.find("mass")) a.mass = mass(*n);
  if (const auto n = node.find("gear_ratio")) a.gear_ratio = positive(*n, Dimension::Dimensionless);
  if (const auto n = node.find("rotor_inertia"))
    a.rotor_inertia = non_negative(*n, Dimension::Inertia);
  if (const auto n = node.find("armature")) {
    if (a.rotor_inertia)
      n->fail(
          "gives the inertia at the output that \"rotor_inertia\" gives at the motor (times "
          "gear_ratio²): give one of them");
    a.armature = non_negative(*n, Dimension::Inertia);
  }
  if (const auto n = node.find("source")) a.source = n->string();
  if (const auto n = node.find("cost")) {
    a.cost = n->quantity(Dimension::Dimensionless);
    if (!(*a.cost >= 0.0)) n->fail("must be a non-negative price, got " + n->shown());
  }
  if (const auto n = node.find("stall_current")) a.stall_current = positive(*n, Dimension::Current);
  if (const auto n = node.find("no_load_current")) {
    a.no_load_current = non_negative(*n, Dimension::Current);
    if (a.stall_current && *a.no_load_current >= *a.stall_current)
      n->fail("the no-load current must be below the stall current");
  }
  if (const auto n = node.find("idle_current"))
    a.idle_current = non_negative(*n, Dimension::Current);
  if (const auto n = node.find("notes")) n->string();
  if (const auto n = node.find("controller")) a.controller = position_controller(*n);
  if (const auto n = node.find("friction")) {
    read_gearbox_friction(*n, a);
    check_friction_budget(*n, a);
  }
  read_protection(node, a);
  if (const auto n = node.find("thermal")) a.thermal = thermal_network(*n);
  if (const auto n = node.find("resolution")) a.resolution = positive(*n, Dimension::Angle);
  if (const auto n = node.find("backlash")) a.backlash = non_negative(*n, Dimension::Angle);
  if (const auto n = node.find("stiffness")) a.stiffness = positive(*n, Dimension::RotaryStiffness);
  if (const auto curve = node.find("torque_speed_curve")) {
    const std::size_t count = curve->expect_array(2, 1000);
    for (std::size_t i = 0; i < count; ++i) {
      const JsonNode p = curve->at(i);
      p.expect_object({"speed", "torque"});
      TorqueSpeedPoint point{non_negative(p.at("speed"), Dimension::AngularVelocity),
                             non_negative(p.at("torque"), Dimension::Torque)};
      if (i > 0 && point.speed <= a.curve.back().speed)
        p.at("speed").fail("curve points must be in increasing speed");
      a.curve.push_back(point);
    }
  }
  return a;
}

std::string sibling_path(const std::string& relative_to, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (std::filesystem::path(relative_to).parent_path() / p).lexically_normal().string();
}

std::string choice(const JsonNode& node, const std::vector<std::string>& choices) {
  const std::string value = node.string();
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string listed;
  for (const auto& c : choices) listed += (listed.empty() ? "\"" : ", \"") + c + "\"";
  throw node.error("must be one of " + listed + ", got " + quoted_value(value) +
                   did_you_mean(value, choices));
}

}  // namespace armcap::detail
