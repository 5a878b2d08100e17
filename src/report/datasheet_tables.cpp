#include "armcap/report/datasheet_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "armcap/capacity/dynamic_payload.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/model/joint_text.hpp"
#include "report/markdown_table.hpp"

namespace armcap {

namespace {

constexpr double kDeg = 180.0 / kPi;

std::string figure_text(const SheetFigure& f, double scale, int digits, const std::string& unit) {
  if (!f.value) return "none: " + f.reason;
  if (!std::isfinite(*f.value)) return "unbounded";
  return fixed(*f.value * scale, digits) + " " + unit;
}

bool revolute(const Robot& robot, int j) {
  return robot.joint(j).type == JointType::Revolute;
}

// A joint's rate (power 1) or acceleration (power 2): °/s, °/s² for a revolute joint.
std::string joint_rate_text(const Robot& robot, int j, const SheetFigure& f, int power) {
  const bool r = revolute(robot, j);
  const std::string unit = std::string(r ? "°/s" : "m/s") + (power == 2 ? "²" : "");
  return figure_text(f, r ? kDeg : 1.0, power == 2 ? 0 : 1, unit);
}

// A payload figure: "0.273 kg", "unbounded", or "none".
std::string kg_figure(const std::optional<double>& v) {
  return !v ? std::string("none") : std::isfinite(*v) ? fixed(*v, 3) + " kg" : "unbounded";
}

std::string kg_text(const std::optional<double>& v, const std::string& reason) {
  return v ? kg_figure(v) : "none: " + reason;
}

// Where no one gives a joint's rotor inertia: the sentence every acceleration figure carries.
std::string without_armature_text(const Datasheet& s) {
  if (s.joints_without_armature.empty()) return "";
  std::string joints;
  for (const int j : s.joints_without_armature)
    joints += (joints.empty() ? "" : ", ") + std::to_string(j + 1);
  return "joint" + std::string(s.joints_without_armature.size() > 1 ? "s " : " ") + joints +
         " give no armature or rotor inertia (a geared rotor is often a small arm's largest "
         "inertia), so the figures leave the rotor out and are optimistic";
}

// The sentence of the held_within payload, with its tolerance.
std::string held_within_definition(const SheetPayload& p) {
  return "held still anywhere in reach with the tool within " +
         fixed(p.held_within_tolerance_m * 1000.0, 1) +
         " mm of where it is sent, lifted into its pose under the servos' position controllers "
         "(the worst of the definitions' worst poses and " +
         std::to_string(kSagSurveyPoses) + " grid poses)";
}

// The four payload definitions' figures in one line, for the gap between them.
std::string payload_gap(const SheetPayload& p) {
  const std::optional<double> rated = rated_figure(p.rated_peak);
  if (!rated && !rated_figure(p.rated_continuous) && !p.dynamic.value && !p.maximum.value)
    return "no definition has a figure: " +
           (p.rated_peak ? p.rated_peak->unbounded_reason : p.rated_peak_reason);
  return "held still at the worst pose " + kg_figure(rated) + " against the stall torques, " +
         kg_figure(rated_figure(p.rated_continuous)) +
         " held for good (continuous ratings or heat), " + kg_figure(p.dynamic.value) +
         " along the test motion at half speed, " + kg_figure(p.maximum.value) +
         " at the best pose half the reach out";
}

// Whether the force pose is near a singularity for direction k (kNearSingularShare).
bool near_singular(const Datasheet& s, std::size_t k) {
  return s.force_felt_share[k] < kNearSingularShare;
}

std::string force_text(const DirectionalForce& f, const Robot& robot) {
  if (!std::isfinite(f.newtons)) return "unbounded (the structure carries it)";
  return fixed(f.newtons, 2) + " N (" + joint_label(robot, f.joint) + ")";
}

SheetTable dh_table(const DhForm& form, const char* title, const Robot& robot) {
  SheetTable t{title, {"joint", "a", "α", "d", "θ", "offset"}, {}, {}};
  if (!form.table) {
    t.notes.push_back("none: " + form.reason);
    return t;
  }
  for (std::size_t i = 0; i < form.table->joints.size(); ++i) {
    const DhParameters& p = form.table->joints[i];
    const int j = static_cast<int>(i);
    const bool r = revolute(robot, j);
    t.rows.push_back({std::to_string(i + 1) + " " + robot.joint(j).name,
                      fixed(p.a * 1000.0, 3) + " mm", fixed(p.alpha * kDeg, 3) + "°",
                      fixed(p.d * 1000.0, 3) + " mm", r ? "q" : fixed(p.theta * kDeg, 3) + "°",
                      r ? fixed(p.offset * kDeg, 3) + "°" : fixed(p.offset * 1000.0, 3) + " mm"});
  }
  const auto pose = [](const Eigen::Isometry3d& m) {
    const PoseDescription p = transform_pose(m);
    return "xyz (" + fixed(p.xyz.x() * 1000, 3) + ", " + fixed(p.xyz.y() * 1000, 3) + ", " +
           fixed(p.xyz.z() * 1000, 3) + ") mm, rpy (" + fixed(p.rpy.x() * kDeg, 3) + "°, " +
           fixed(p.rpy.y() * kDeg, 3) + "°, " + fixed(p.rpy.z() * kDeg, 3) + "°)";
  };
  t.notes.push_back("base: " + pose(form.table->base) + "; tool: " + pose(form.table->tool));
  t.notes.push_back("reproduces the forward kinematics at " + std::to_string(form.check_poses) +
                    " random poses to " + scientific(form.fk_error_m, 1) + " m");
  return t;
}

nlohmann::json figure_json(const SheetFigure& f) {
  return f.value ? optional_number(*f.value) : nlohmann::json();
}

nlohmann::json dh_json(const DhForm& form) {
  if (!form.table) return nullptr;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t i = 0; i < form.table->joints.size(); ++i) {
    const DhParameters& p = form.table->joints[i];
    nlohmann::json j = {{"a", p.a}, {"alpha", p.alpha}, {"d", p.d}, {"offset", p.offset}};
    if (form.table->types[i] == JointType::Prismatic) {
      j["type"] = "prismatic";
      j["theta"] = p.theta;
    }
    joints.push_back(j);
  }
  return {{"joints", joints},
          {"base", matrix_json(form.table->base.matrix())},
          {"tool", matrix_json(form.table->tool.matrix())}};
}

nlohmann::json forces_json(const std::array<DirectionalForce, 6>& f) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < 6; ++k) out[kAxisDirections[k]] = optional_number(f[k].newtons);
  return out;
}

}  // namespace

std::vector<SheetTable> datasheet_tables(const Datasheet& s, const Robot& robot) {
  std::vector<SheetTable> out;
  SheetTable arm{"the arm", {"figure", "value", "definition"}, {}, {}};
  arm.rows.push_back({"degrees of freedom", std::to_string(s.dof), "joints on the chain"});
  arm.rows.push_back(
      {"mass", fixed(s.mass_kg, 3) + " kg",
       (s.servos_in_links ? "the moving links, servos included as the file gives them"
                          : "links " + fixed(s.link_mass_kg, 3) + " kg + servos " +
                                fixed(s.servo_mass_kg, 3) + " kg") +
           std::string(" (the base not counted)")});
  const std::string over = std::to_string(s.workspace.poses) + " random poses";
  arm.rows.push_back({"reach", fixed(s.reach_from_axis_m * 1000.0, 1) + " mm",
                      "the tool point's largest distance from joint 1's axis, over " + over});
  arm.rows.push_back({"reach from the base", fixed(s.reach_from_base_m * 1000.0, 1) + " mm",
                      "its largest distance from the base frame's origin"});
  arm.rows.push_back(
      {"workspace volume", fixed(s.volume_m3 * 1e3, 2) + " L",
       "the " + fixed(s.volume_cell_m * 1000.0, 1) + " mm cells the tool point visits"});
  arm.notes = s.notes;
  out.push_back(arm);
  out.push_back(dh_table(s.dh_standard, "standard DH (Spong: A = Rz(θ)·Tz(d)·Tx(a)·Rx(α))", robot));
  out.push_back(dh_table(s.dh_modified, "modified DH (Craig: A = Rx(α)·Tx(a)·Rz(θ)·Tz(d))", robot));

  SheetTable joints{
      "joints", {"joint", "range", "max speed", "max acceleration", "speed from"}, {}, {}};
  for (int j = 0; j < s.dof; ++j) {
    const SheetJoint& sj = s.joints[static_cast<std::size_t>(j)];
    const std::string range = sj.continuous ? "continuous"
                                            : joint_value_text(robot, j, sj.lower) + " to " +
                                                  joint_value_text(robot, j, sj.upper);
    joints.rows.push_back({std::to_string(j + 1) + " " + sj.name, range,
                           joint_rate_text(robot, j, sj.max_speed, 1),
                           joint_rate_text(robot, j, sj.max_acceleration, 2), sj.speed_source});
  }
  joints.notes.push_back(
      "max acceleration: from rest, the joint alone with the others held, in "
      "its weaker direction, at its worst pose of the survey (the servos' "
      "torque at rest, the arm's own weight carried)");
  const std::string rotorless = without_armature_text(s);
  if (!rotorless.empty()) joints.notes.push_back("max acceleration: " + rotorless);
  out.push_back(joints);

  SheetTable tool{"tool point", {"figure", "value", "definition"}, {}, {}};
  tool.rows.push_back({"max speed", figure_text(s.tool_max_speed, 1.0, 3, "m/s"),
                       "the largest over the survey, every joint at its max speed at once, each "
                       "in its best direction (its velocity zonotope's farthest vertex: a bound, "
                       "not the speed of a motion)"});
  // The worst pose away from singularities, where the least over directions would be 0.
  const std::string worst =
      s.guaranteed_near_singular
          ? "at its worst pose (no pose of the survey keeps every direction: a singular one)"
          : "at its worst well-conditioned pose";
  tool.rows.push_back({"guaranteed speed", figure_text(s.tool_guaranteed_speed, 1.0, 3, "m/s"),
                       "the speed it reaches in every direction, " + worst});
  const std::string optimistic = rotorless.empty() ? "" : " (optimistic: no rotor inertia)";
  tool.rows.push_back({"max acceleration", figure_text(s.tool_max_acceleration, 1.0, 2, "m/s²"),
                       "from rest, the largest over the survey" + optimistic});
  tool.rows.push_back({"guaranteed acceleration",
                       figure_text(s.tool_guaranteed_acceleration, 1.0, 2, "m/s²"),
                       "from rest in every direction, " + worst + optimistic});
  if (!rotorless.empty()) tool.notes.push_back("accelerations: " + rotorless);
  tool.notes.push_back("survey: " + std::to_string(s.survey_poses) + " poses" +
                       (s.survey_per_joint > 0
                            ? " (" + std::to_string(s.survey_per_joint) + " per joint) on a grid"
                            : " drawn at random") +
                       " in the joint limits");
  if (s.ill_conditioned_poses > 0)
    tool.notes.push_back(
        "well-conditioned: the position Jacobian's σ_min/σ_max at least " +
        fixed(100.0 * kWellConditioned, 0) + " %; " + std::to_string(s.ill_conditioned_poses) +
        " of the " + std::to_string(s.survey_poses) +
        " poses are nearer a singularity, where the structure, not the servos, decides the least "
        "speed and acceleration (0), and are left out of the guaranteed figures");
  out.push_back(tool);

  const SheetPayload& p = s.payload;
  SheetTable pay{"payload", {"definition", "payload", "pose", "meaning"}, {}, {}};
  // One row a definition; where it has no figure, the row says "none" and a note says why, one
  // note for the definitions that share a reason (an arm without torque limits has one).
  std::vector<std::pair<std::string, std::string>> missing;  // reason, the definitions' names
  const auto add = [&](const std::string& name, const std::optional<double>& kg,
                       const std::string& why, const JointVector& pose, int joint,
                       const std::string& meaning) {
    const bool given = kg && std::isfinite(*kg);
    pay.rows.push_back({name, kg_figure(kg),
                        given && joint >= 0
                            ? pose_text(robot, pose) + ", " + joint_label(robot, joint)
                        : given && pose.size() == robot.dof() ? pose_text(robot, pose)
                                                              : std::string(),
                        meaning});
    if (given) return;
    const auto same =
        std::find_if(missing.begin(), missing.end(), [&](const auto& m) { return m.first == why; });
    if (same == missing.end())
      missing.emplace_back(why, name);
    else
      same->second += ", " + name;
  };
  const auto rated = [&](const char* name, const std::optional<RatedPayload>& r,
                         const std::string& reason, const char* meaning) {
    if (!r) return add(name, std::nullopt, reason, {}, -1, meaning);
    if (r->joint < 0)
      return add(name, std::numeric_limits<double>::infinity(), r->unbounded_reason, {}, -1,
                 meaning);
    add(name, r->payload_kg, "", r->pose, r->joint, meaning);
  };
  rated("rated (peak)", p.rated_peak, p.rated_peak_reason,
        "held still anywhere in the joint limits, against the stall torques");
  rated("rated (continuous)", p.rated_continuous, p.rated_continuous_reason,
        "held still anywhere for good, against the continuous ratings (or the heat, where "
        "a servo gives thermal data)");
  add("maximum", p.maximum.value, p.maximum.reason, p.maximum.pose, p.maximum.joint,
      "held still at the best pose at least half the reach out");
  add("dynamic", p.dynamic.value, p.dynamic.reason, p.dynamic.pose, p.dynamic.joint,
      kDynamicPayloadDefinition);
  // The makers' own definitions; `anywhere` is the rated (peak) row above.
  for (const PayloadDefinition& d : p.definitions)
    if (d.name != "anywhere")
      add(d.name, d.figure.value, d.figure.reason, d.figure.pose, d.figure.joint, d.definition);
  add("held_within", p.held_within.value, p.held_within.reason, p.held_within.pose, -1,
      held_within_definition(p));
  for (const auto& [why, names] : missing) pay.notes.push_back(names + ": " + why);
  const std::string quoted = kg_text(p.quoted.value, p.quoted.reason);
  pay.notes.push_back(!p.quoted.value ? "quoted: none: " + p.quoted.reason
                      : p.quoted_definition == "rated (peak)"
                          ? "quoted: " + quoted +
                                ", the rated (peak) payload: what makers print as \"payload\", "
                                "held anywhere in reach"
                          : "quoted: " + quoted + ", the " + p.quoted_definition +
                                " payload (--payload-definition)");
  pay.notes.push_back("the gap: " + payload_gap(p));
  if (p.sag.value)
    pay.notes.push_back("sag: the tool rests " + fixed(*p.sag.value * 1000.0, 1) +
                        " mm from where it is sent at the rated payload's worst pose, unloaded, "
                        "lifted into it under the servos' controllers");
  else
    pay.notes.push_back("sag: none: " + p.sag.reason);
  pay.notes.push_back("safety factors included: " + fixed(p.peak_factor, 2) + " on peak, " +
                      fixed(p.continuous_factor, 2) + " on continuous limits");
  out.push_back(pay);

  SheetTable force{
      "force at the tool", {"direction", "at the pose", "guaranteed (survey)"}, {}, {}};
  if (s.force_reason.empty())
    for (std::size_t k = 0; k < 6; ++k)
      force.rows.push_back(
          {kAxisDirections[k],
           force_text(s.force_max[k], robot) +
               (near_singular(s, k) && std::isfinite(s.force_max[k].newtons) ? " near-singular"
                                                                             : ""),
           force_text(s.force_guaranteed[k], robot)});
  else
    force.notes.push_back("none: " + s.force_reason);
  for (std::size_t k = 0; k < 6 && s.force_reason.empty(); ++k)
    if (near_singular(s, k) && std::isfinite(s.force_max[k].newtons)) {
      force.notes.push_back(
          "near-singular: along such a direction the joints feel less than " +
          fixed(100.0 * kNearSingularShare, 0) +
          " % of what they feel along the pose's best one (|J_vᵀ·d| / σ_max(J_v)): the "
          "structure carries most of the force, no figure to quote (the guaranteed column, the "
          "least over the survey, is)");
      break;
    }
  force.notes.push_back("pose " + pose_text(robot, s.force_pose) +
                        "; the force the tool exerts on what it pushes, base frame, held still "
                        "with the arm's own weight carried: τ = g(q) + Jᵀ·f within the stall "
                        "torques (or effort limits)");
  out.push_back(force);

  SheetTable acc{"accuracy", {"figure", "value", "definition"}, {}, {}};
  acc.rows.push_back({"worst case", figure_text(s.accuracy_max_m, 1000.0, 3, "mm"),
                      "the tool point's largest error over the survey"});
  acc.rows.push_back({"RMS", figure_text(s.accuracy_rms_m, 1000.0, 3, "mm"),
                      "root mean square over the survey and the error box's corners"});
  acc.rows.push_back({"repeatability", figure_text(s.repeatability_m, 1000.0, 3, "mm"),
                      "the largest spread on returning to a pose the same way under the same "
                      "load: each servo within half its resolution of its goal (backlash and sag "
                      "repeat then; a firmware's deadband, heat drift and the links' flex are not "
                      "counted)"});
  if (!s.accuracy_basis.empty()) acc.notes.push_back("joint errors: " + s.accuracy_basis);
  out.push_back(acc);

  SheetTable power{"power", {"figure", "current", "definition"}, {}, {}};
  if (s.power) {
    const SheetPower& w = *s.power;
    const std::string at_v = w.voltage ? " at " + fixed(*w.voltage, 1) + " V" : "";
    power.rows.push_back({"idle", w.idle_given ? fixed(w.idle_A, 3) + " A" : "—",
                          "every servo standing by" + at_v +
                              (w.idle_given ? "" : " (no servo's datasheet gives it)")});
    power.rows.push_back(
        {"holding", fixed(w.hold_A, 3) + " A", "holding the force pose, unloaded"});
    power.rows.push_back({"typical", w.typical_A ? fixed(*w.typical_A, 3) + " A" : "—",
                          "mean along the task (--task)"});
    power.rows.push_back(
        {"peak", w.peak_A ? fixed(*w.peak_A, 3) + " A" : "—", "peak along the task (--task)"});
    power.rows.push_back({"all stalled", fixed(w.all_stalled_A, 3) + " A",
                          w.all_stalled_supply_A
                              ? "every servo at its stall current, through the wiring (" +
                                    fixed(*w.all_stalled_supply_A, 3) +
                                    " A at the supply's full voltage)"
                              : std::string("every servo at its stall current")});
    power.notes = w.warnings;
  } else {
    power.notes.push_back("none: " + s.power_reason);
  }
  out.push_back(power);

  if (!s.claims.empty()) {
    SheetTable claims{"the maker's claims",
                      {"claim", "maker", "armcap", "armcap / maker", "likely definition", "source"},
                      {},
                      {}};
    // Each source once, numbered: a maker's page usually states several claims.
    std::vector<std::string> sources;
    const auto source_number = [&](const std::string& source) {
      const auto at = std::find(sources.begin(), sources.end(), source);
      if (at != sources.end()) return static_cast<std::size_t>(at - sources.begin()) + 1;
      sources.push_back(source);
      return sources.size();
    };
    for (const ClaimCheck& c : s.claims) {
      const double scale = c.claim.what == ClaimKind::Repeatability ? 1000.0 : 1.0;
      const std::string unit = [&] {
        switch (c.claim.what) {
          case ClaimKind::Payload:
          case ClaimKind::Mass:
            return std::string("kg");
          case ClaimKind::Reach:
            return std::string("m");
          case ClaimKind::Repeatability:
            return std::string("mm");
          case ClaimKind::MaxSpeed:
            return std::string(c.claim.angular ? "rad/s" : "m/s");
        }
        return std::string();
      }();
      const auto value = [&](const std::optional<double>& v) {
        return v && std::isfinite(*v) ? fixed(*v * scale, 3) + " " + unit : std::string("—");
      };
      claims.rows.push_back({kClaimKeys[static_cast<std::size_t>(c.claim.what)], c.claim.given,
                             value(c.armcap) + " (" + c.definition + ")",
                             c.armcap ? fixed(*c.armcap / c.claim.value, 2) : "—",
                             c.likely.empty() ? "—" : c.likely + ", " + value(c.likely_value),
                             "[" + std::to_string(source_number(c.claim.source)) + "]"});
    }
    for (std::size_t i = 0; i < sources.size(); ++i)
      claims.notes.push_back("[" + std::to_string(i + 1) + "] " + sources[i]);
    out.push_back(claims);
  }
  return out;
}

namespace {

// The makers' payload definitions: each its name, kg (or null with kg_reason), pose and
// sentence, and its share of the reach where it has one.
nlohmann::json definitions_json(const SheetPayload& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const PayloadDefinition& d : p.definitions) {
    nlohmann::json j = {{"name", d.name},
                        {"kg", figure_json(d.figure)},
                        {"pose", d.figure.value ? vector_json(d.figure.pose) : nlohmann::json()},
                        {"definition", d.definition}};
    if (d.fraction) j["fraction"] = *d.fraction;
    if (!d.figure.value) j["kg_reason"] = d.figure.reason;
    out.push_back(j);
  }
  return out;
}

// Per direction, whether the force pose is near a singularity for it (its max_N no figure).
nlohmann::json near_singular_json(const Datasheet& s) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < 6; ++k) out[kAxisDirections[k]] = near_singular(s, k);
  return out;
}

}  // namespace

nlohmann::json datasheet_json(const Datasheet& s) {
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < s.dof; ++j) {
    const SheetJoint& sj = s.joints[static_cast<std::size_t>(j)];
    joints.push_back(
        {{"name", sj.name},
         {"range", sj.continuous ? nlohmann::json() : nlohmann::json{sj.lower, sj.upper}},
         {"max_speed", figure_json(sj.max_speed)},
         {"max_speed_source", sj.speed_source},
         {"max_acceleration", figure_json(sj.max_acceleration)}});
  }
  const SheetPayload& p = s.payload;
  const auto rated_kg = [](const std::optional<RatedPayload>& r) {
    const std::optional<double> kg = rated_figure(r);
    return kg ? nlohmann::json(*kg) : nlohmann::json();
  };
  nlohmann::json out = {
      {"robot", s.robot},
      {"dof", s.dof},
      {"mass_kg", s.mass_kg},
      {"mass", {{"links_kg", s.link_mass_kg}, {"servos_kg", s.servo_mass_kg}}},
      {"reach_m", s.reach_from_axis_m},
      {"reach_from_base_m", s.reach_from_base_m},
      {"workspace",
       {{"volume_m3", s.volume_m3}, {"cell_m", s.volume_cell_m}, {"poses", s.workspace.poses}}},
      {"dh", {{"standard", dh_json(s.dh_standard)}, {"modified", dh_json(s.dh_modified)}}},
      {"joints", joints},
      {"tool",
       {{"max_speed", figure_json(s.tool_max_speed)},
        {"guaranteed_speed", figure_json(s.tool_guaranteed_speed)},
        {"max_acceleration", figure_json(s.tool_max_acceleration)},
        {"guaranteed_acceleration", figure_json(s.tool_guaranteed_acceleration)},
        {"acceleration_note", without_armature_text(s).empty()
                                  ? nlohmann::json(nullptr)
                                  : nlohmann::json(without_armature_text(s))}}},
      {"payload",
       {{"rated",
         {{"peak_kg", rated_kg(p.rated_peak)},
          {"continuous_kg", rated_kg(p.rated_continuous)},
          {"worst_pose", p.rated_peak ? vector_json(p.rated_peak->pose) : nlohmann::json()}}},
        {"maximum_kg", figure_json(p.maximum)},
        {"dynamic_kg", figure_json(p.dynamic)},
        {"dynamic_definition", kDynamicPayloadDefinition},
        {"definitions", definitions_json(p)},
        {"held_within",
         {{"kg", figure_json(p.held_within)},
          {"tolerance_m",
           p.held_within.value ? nlohmann::json(p.held_within_tolerance_m) : nlohmann::json()},
          {"pose", p.held_within.value ? vector_json(p.held_within.pose) : nlohmann::json()},
          {"definition", held_within_definition(p)}}},
        {"sag",
         {{"tool_m", figure_json(p.sag)},
          {"pose", p.sag.value ? vector_json(p.sag.pose) : nlohmann::json()}}},
        {"safety_factor", {{"peak", p.peak_factor}, {"continuous", p.continuous_factor}}},
        {"quoted", {{"kg", figure_json(p.quoted)}, {"definition", p.quoted_definition}}},
        {"gap", payload_gap(p)},
        {"payload_com", vector_json(p.com)}}},
      {"force", s.force_reason.empty()
                    ? nlohmann::json{{"pose", vector_json(s.force_pose)},
                                     {"max_N", forces_json(s.force_max)},
                                     {"near_singular", near_singular_json(s)},
                                     {"guaranteed_N", forces_json(s.force_guaranteed)}}
                    : nlohmann::json{{"pose", vector_json(s.force_pose)},
                                     {"max_N", nullptr},
                                     {"guaranteed_N", nullptr},
                                     {"reason", s.force_reason}}},
      {"accuracy_mm",
       {{"max", s.accuracy_max_m.value ? nlohmann::json(*s.accuracy_max_m.value * 1000.0)
                                       : nlohmann::json()},
        {"rms", s.accuracy_rms_m.value ? nlohmann::json(*s.accuracy_rms_m.value * 1000.0)
                                       : nlohmann::json()},
        {"repeatability", s.repeatability_m.value
                              ? nlohmann::json(*s.repeatability_m.value * 1000.0)
                              : nlohmann::json()}}},
      {"survey",
       {{"poses", s.survey_poses},
        {"per_joint", s.survey_per_joint},
        {"ill_conditioned_poses", s.ill_conditioned_poses},
        {"well_conditioned_share", kWellConditioned}}}};
  if (!s.dh_standard.table || !s.dh_modified.table)
    out["dh_reason"] = s.dh_standard.table ? s.dh_modified.reason : s.dh_standard.reason;
  if (!p.rated_peak) out["payload"]["rated"]["reason"] = p.rated_peak_reason;
  if (!p.held_within.value) out["payload"]["held_within"]["kg_reason"] = p.held_within.reason;
  if (!p.sag.value) out["payload"]["sag"]["tool_m_reason"] = p.sag.reason;
  if (s.power) {
    const SheetPower& w = *s.power;
    out["power"] = {
        {"voltage_V", w.voltage ? nlohmann::json(*w.voltage) : nlohmann::json()},
        {"idle_A", w.idle_given ? nlohmann::json(w.idle_A) : nlohmann::json()},
        {"hold_A", w.hold_A},
        {"typical_A", w.typical_A ? nlohmann::json(*w.typical_A) : nlohmann::json()},
        {"peak_A", w.peak_A ? nlohmann::json(*w.peak_A) : nlohmann::json()},
        {"all_stalled_A", w.all_stalled_A},
        {"all_stalled_at_supply_A", w.all_stalled_supply_A ? nlohmann::json(*w.all_stalled_supply_A)
                                                           : nlohmann::json(nullptr)}};
  } else {
    out["power"] = nullptr;
    out["power_reason"] = s.power_reason;
  }
  out["claims"] = nlohmann::json::array();
  for (const ClaimCheck& c : s.claims)
    out["claims"].push_back(
        {{"what", kClaimKeys[static_cast<std::size_t>(c.claim.what)]},
         {"claim", c.claim.value},
         {"claim_text", c.claim.given},
         {"armcap", c.armcap ? optional_number(*c.armcap) : nlohmann::json()},
         {"definition", c.definition},
         {"ratio", c.armcap ? optional_number(*c.armcap / c.claim.value) : nlohmann::json()},
         {"likely_definition", c.likely},
         {"source", c.claim.source}});
  return out;
}

std::string datasheet_markdown(const Datasheet& s, const Robot& robot, const std::string& svg) {
  std::ostringstream md;
  md << "## Datasheet\n\n";
  for (const SheetTable& t : datasheet_tables(s, robot)) {
    md << "### " << t.title << "\n\n";
    if (!t.rows.empty()) {
      detail::MarkdownTable table(t.header);
      for (const auto& row : t.rows) table.row(row);
      md << table.out.str() << '\n';
    }
    for (const std::string& n : t.notes) md << n << "\n\n";
  }
  if (!svg.empty()) md << "![workspace](" << svg << ")\n\n";
  return md.str();
}

}  // namespace armcap
