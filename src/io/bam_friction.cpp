// BAM's parameter files as armcap reads them. BAM's own loader (bam/model.py,
// load_parameters_from_dict) takes from the file the parameters its model has and ignores the
// rest; here a parameter the model does not have is refused, so that a value that would change
// nothing is never given by mistake, and every parameter the model has is required.

#include "io/bam_friction.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "armcap/core/number_text.hpp"
#include "io/load_helpers.hpp"

namespace armcap::detail {

namespace {

// The parameters of BAM's models (bam/model.py, Model.set_actuator), and which models have each.
struct Parameter {
  std::string_view name;
  double GearboxFriction::*field;
  Dimension dim;
  std::string_view models;  // digits of the models that have it
};
constexpr std::array<Parameter, 13> kParameters{{
    {"friction_base", &GearboxFriction::friction_base, Dimension::Torque, "123456"},
    {"friction_stribeck", &GearboxFriction::friction_stribeck, Dimension::Torque, "2456"},
    {"load_friction_base", &GearboxFriction::load_friction_base, Dimension::Dimensionless, "34"},
    {"load_friction_stribeck", &GearboxFriction::load_friction_stribeck, Dimension::Dimensionless,
     "4"},
    {"load_friction_motor", &GearboxFriction::load_friction_motor, Dimension::Dimensionless, "56"},
    {"load_friction_external", &GearboxFriction::load_friction_external, Dimension::Dimensionless,
     "56"},
    {"load_friction_motor_stribeck", &GearboxFriction::load_friction_motor_stribeck,
     Dimension::Dimensionless, "56"},
    {"load_friction_external_stribeck", &GearboxFriction::load_friction_external_stribeck,
     Dimension::Dimensionless, "56"},
    {"load_friction_motor_quad", &GearboxFriction::load_friction_motor_quad,
     Dimension::Dimensionless, "6"},
    {"load_friction_external_quad", &GearboxFriction::load_friction_external_quad,
     Dimension::Dimensionless, "6"},
    {"dtheta_stribeck", &GearboxFriction::dtheta_stribeck, Dimension::AngularVelocity, "2456"},
    {"alpha", &GearboxFriction::alpha, Dimension::Dimensionless, "2456"},
    {"friction_viscous", &GearboxFriction::friction_viscous, Dimension::RotaryDamping, "123456"},
}};

std::string models_text(std::string_view digits) {
  std::string text;
  for (std::size_t i = 0; i < digits.size(); ++i)
    text += std::string(i == 0 ? "" : i + 1 == digits.size() ? " and " : ", ") + "m" + digits[i];
  return text;
}

BamParameters read_bam_object(const JsonNode& node, const std::string& source) {
  node.expect_object({"model", "kt", "R", "armature", "q_offset", "actuator", "source", "notes",
                      "friction_base", "friction_stribeck", "load_friction_base",
                      "load_friction_stribeck", "load_friction_motor", "load_friction_external",
                      "load_friction_motor_stribeck", "load_friction_external_stribeck",
                      "load_friction_motor_quad", "load_friction_external_quad", "dtheta_stribeck",
                      "alpha", "friction_viscous",
                      // The firmware controller's, as BAM's STS3215 class takes them.
                      "error_gain_ratio", "max_velocity"});
  BamParameters p;
  GearboxFriction& f = p.friction;
  const std::string model = choice(node.at("model"), {"m1", "m2", "m3", "m4", "m5", "m6"});
  f.model = model[1] - '0';
  for (const Parameter& par : kParameters) {
    const bool has = par.models.find(model[1]) != std::string_view::npos;
    const auto n = node.find(par.name);
    if (!has && n)
      n->fail("BAM's " + model + " has no " + std::string(par.name) + " (" +
              models_text(par.models) + " have it)");
    if (!has) continue;
    if (!n) node.fail("BAM's " + model + " needs \"" + std::string(par.name) + "\"");
    const bool stribeck_shape = par.name == "dtheta_stribeck" || par.name == "alpha";
    f.*par.field = stribeck_shape ? positive(*n, par.dim) : non_negative(*n, par.dim);
  }
  if (const auto n = node.find("q_offset")) p.q_offset = n->number();
  if (const auto n = node.find("actuator")) n->string();
  if (const auto n = node.find("notes")) n->string();
  f.source = source;
  if (const auto n = node.find("source")) f.source = n->string();
  if (const auto n = node.find("error_gain_ratio"))
    p.error_gain_ratio = positive(*n, Dimension::Dimensionless);
  if (const auto n = node.find("max_velocity"))
    p.max_velocity = positive(*n, Dimension::AngularVelocity);
  if (const auto n = node.find("armature")) p.armature = non_negative(*n, Dimension::Inertia);
  // kt (N·m/A) and R (ohm) as BAM writes them: plain SI numbers, within what a motor has.
  const auto motor_constant = [](const JsonNode& n, double least, double most, const char* what) {
    const double v = positive(n, Dimension::Dimensionless);
    if (v < least || v > most) n.fail(std::string("a servo's ") + what + ", got " + n.shown());
    return v;
  };
  if (const auto n = node.find("kt"))
    p.kt = motor_constant(*n, 1e-4, 1e3, "torque constant kt is 0.0001 to 1000 N·m/A");
  if (const auto n = node.find("R"))
    p.R = motor_constant(*n, 1e-3, 1e3, "winding resistance R is 0.001 to 1000 ohm");
  // The budget's share of the motor's own torque, at rest where the Stribeck terms are whole:
  // from 1 on, the friction grows as fast as the torque that drives the load, and the gears lock.
  const double motor_share =
      f.directional() ? f.load_friction_motor + f.load_friction_motor_stribeck
                      : f.load_friction_base + (f.stribeck() ? f.load_friction_stribeck : 0.0);
  if (f.load_dependent() && motor_share >= 1.0)
    node.fail("the budget's shares of the motor torque add up to " + std::to_string(motor_share) +
              " at rest: from 1 on the gears lock whenever the motor drives the load (BAM's fits "
              "stay below 1)");
  return p;
}

}  // namespace

BamParameters read_bam_parameters(const JsonNode& node) {
  if (!node.json().is_object()) node.fail("must be a BAM parameter object or {\"bam\": FILE}");
  if (!node.has("bam")) return read_bam_object(node, node.file() + " " + node.path());
  node.expect_object({"bam"});
  const std::string named = node.at("bam").string();
  const std::string path = sibling_path(node.file(), named);
  nlohmann::json doc;
  try {
    doc = read_json_file(path);
  } catch (const InputError& e) {  // said where it is named, so the user finds the reference
    node.at("bam").fail("the BAM file " + path + ": " + e.message());
  }
  return read_bam_object(JsonNode(doc, path), named);
}

void read_gearbox_friction(const JsonNode& node, Actuator& a) {
  const BamParameters p = read_bam_parameters(node);
  // Every value is checked, whether the catalog entry's own replaces it or not: a file that is
  // read is a file that is right.
  if (p.armature && !a.armature && !a.rotor_inertia) a.armature = p.armature;
  if (p.kt && !a.torque_constant) a.torque_constant = p.kt;
  if (p.R && !a.winding_resistance) a.winding_resistance = p.R;
  a.friction = p.friction;
  if (!p.error_gain_ratio && !p.max_velocity) return;
  // Checked here, so the controller is read before the friction.
  if (!a.controller)
    node.fail(
        "its BAM file gives the firmware controller's error_gain_ratio or max_velocity: "
        "give the actuator a \"controller\" (error_gain, max_duty, kp) for them to refine");
  apply_bam_controller(p, *a.controller);
}

}  // namespace armcap::detail

namespace armcap {

BamParameters read_bam_file(const std::string& path) {
  return detail::read_bam_object(detail::JsonNode(detail::read_json_file(path), path), path);
}

void apply_bam_controller(const BamParameters& p, PositionController& c) {
  // BAM's STS3215: duty = error · kp · error_gain · error_gain_ratio, toward a goal moved at
  // most max_velocity a second.
  c.fit = ControllerFit{p.error_gain_ratio.value_or(1.0), p.max_velocity};
}

}  // namespace armcap

namespace armcap::detail {

void check_friction_budget(const JsonNode& node, const Actuator& a) {
  const GearboxFriction& f = a.friction.value();
  const double stall = a.stall_torque;
  double most = 0.0;
  for (const double tm : {-stall, 0.0, stall})
    for (const double te : {-stall, 0.0, stall}) most = std::max(most, f.budget(tm, te, 1.0));
  if (most > kMostBudgetPerStall * stall)
    node.fail("BAM's friction budget reaches " + fixed(most, 3) + " N·m with the stall torque (" +
              fixed(stall, 3) + " N·m) on the gears at rest, " + fixed(most / stall, 1) +
              " times the stall torque: the servo could not move itself (BAM's fits take at "
              "most 0.6 times); check the file's load_friction_* values");
}

nlohmann::json gearbox_friction_json(const Actuator& a) {
  const GearboxFriction& f = a.friction.value();
  const char digit = static_cast<char>('0' + f.model);
  nlohmann::json out = {{"model", std::string("m") + digit}};
  for (const Parameter& p : kParameters)
    if (p.models.find(digit) != std::string_view::npos) out[std::string(p.name)] = f.*p.field;
  if (a.torque_constant) out["kt"] = *a.torque_constant;
  if (a.winding_resistance) out["R"] = *a.winding_resistance;
  if (!f.source.empty()) out["source"] = f.source;
  if (a.controller && a.controller->fit.error_gain_ratio != 1.0)
    out["error_gain_ratio"] = a.controller->fit.error_gain_ratio;
  if (a.controller && a.controller->fit.max_velocity)
    out["max_velocity"] = *a.controller->fit.max_velocity;
  return out;
}

}  // namespace armcap::detail
