// Loading task files: trajectory, payload, limits.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>

#include "armcap/core/number_text.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/model/joint_limits.hpp"
#include "io/input_file.hpp"
#include "io/load_helpers.hpp"

namespace armcap {

namespace {

using detail::JsonNode;

// What the task is checked against: the robot when known, else only self-consistency.
struct JointContext {
  const Robot* robot;
  std::size_t joints;  // joint count the lists must have (0: not known yet)

  Dimension position(std::size_t i) const {
    return robot && robot->joint(static_cast<int>(i)).type == JointType::Prismatic
               ? Dimension::Length
               : Dimension::Angle;
  }
  std::string joint_count_text() const {
    return robot ? "robot \"" + robot->name() + "\" has " + std::to_string(joints) + " joints"
                 : "the first waypoint has " + std::to_string(joints) + " values";
  }
};

// One value per joint; the dimension follows the joint type (revolute / prismatic).
double joint_quantity(const JsonNode& node, const JointContext& ctx, std::size_t i,
                      Dimension revolute, Dimension prismatic) {
  if (ctx.robot) return node.quantity(ctx.position(i) == Dimension::Angle ? revolute : prismatic);
  return node.quantity({revolute, prismatic});
}

std::vector<double> per_joint_list(const JsonNode& node, JointContext& ctx, Dimension revolute,
                                   Dimension prismatic, bool allow_single) {
  if (allow_single && !node.json().is_array()) {
    const double v = joint_quantity(node, ctx, 0, revolute, prismatic);
    if (!(v > 0.0)) node.fail("must be positive, got " + node.shown());
    return {v};
  }
  const std::size_t n = node.expect_array(1, kMaxJoints);
  if (ctx.joints == 0) ctx.joints = n;
  if (n != ctx.joints && !(allow_single && n == 1))
    node.fail("has " + std::to_string(n) + " values, but " + ctx.joint_count_text());
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = joint_quantity(node.at(i), ctx, i, revolute, prismatic);
    if (!(v > 0.0)) node.at(i).fail("must be positive, got " + node.at(i).shown());
    out.push_back(v);
  }
  return out;
}

double safety_factor(const JsonNode& node) {
  const double f = node.number();
  if (!(f >= 1.0 && f <= 100.0))
    node.fail("must be between 1 and 100 (the limits are divided by it), got " + node.shown());
  return f;
}

// The motion's duration and sample count are within their limits, checked here so that what
// loads can be sampled; the JSON Pointer is the value that sets them.
void check_sampling_plan(const JsonNode& node, const TrajectorySpec& t, const JointContext& ctx) {
  const SamplingPlan plan = sampling_plan(t);
  const std::string timing = t.durations.empty() ? "max_velocity" : "durations";
  if (plan.duration > kMaxDuration)
    node.at(timing).fail(
        std::string(t.durations.empty() ? "max_velocity and max_acceleration give"
                                        : "the durations give") +
        " a motion of " +
        (plan.duration < 1e9 ? fixed(plan.duration, 1) : scientific(plan.duration, 2)) +
        " s, longer than the limit of " + fixed(kMaxDuration, 0) + " s");
  // A Cartesian path is sampled for each of the robot's joints; without the robot, as one.
  const std::size_t joints = ctx.joints ? ctx.joints : 1;
  if (plan.samples > max_samples(joints)) {
    const std::string key = t.dt                              ? "dt"
                            : node.has("samples_per_segment") ? "samples_per_segment"
                                                              : timing;
    node.at(key).fail("give " + std::to_string(plan.samples) + " samples over " +
                      fixed(plan.duration, 3) + " s, more than the limit of " +
                      std::to_string(max_samples(joints)) + " for " + std::to_string(joints) +
                      (joints == 1 ? " joint" : " joints") + " (" +
                      std::to_string(kMaxJointSamples) + " joint samples)");
  }
}

// "hold_time": one length for every hold, or one per hold in order (a hold: a segment between
// two equal waypoints).
std::vector<double> hold_times(const JsonNode& node, const std::vector<std::vector<double>>& wps) {
  std::size_t holds = 0;
  for (std::size_t s = 0; s + 1 < wps.size(); ++s) holds += wps[s] == wps[s + 1] ? 1 : 0;
  if (holds == 0)
    node.fail(
        "the trajectory has no hold to time (a hold is a waypoint repeated: two equal "
        "waypoints in a row)");
  if (!node.json().is_array()) return {detail::positive(node, Dimension::Time)};
  node.expect_array(holds, holds);
  std::vector<double> out;
  for (std::size_t k = 0; k < holds; ++k)
    out.push_back(detail::positive(node.at(k), Dimension::Time));
  return out;
}

TrajectorySpec trajectory(const JsonNode& node, JointContext& ctx) {
  node.expect_object({"space", "profile", "waypoints", "durations", "max_velocity",
                      "max_acceleration", "samples_per_segment", "dt", "initial_joints",
                      "wrist_pitch", "blend_time", "hold_time", "velocities", "accelerations"});
  TrajectorySpec t;
  if (const auto s = node.find("space"))
    t.space = detail::choice(*s, {"joint", "cartesian"}) == "joint" ? TrajectorySpace::Joint
                                                                    : TrajectorySpace::Cartesian;
  if (const auto p = node.find("profile")) {
    const std::string profile =
        detail::choice(*p, {"cubic", "quintic", "trapezoidal", "spline", "mstraj"});
    t.profile = profile == "cubic"         ? TrajectoryProfile::Cubic
                : profile == "quintic"     ? TrajectoryProfile::Quintic
                : profile == "trapezoidal" ? TrajectoryProfile::Trapezoidal
                : profile == "spline"      ? TrajectoryProfile::Spline
                                           : TrajectoryProfile::Blended;
  }
  const JsonNode waypoints = node.at("waypoints");
  const std::size_t count = waypoints.expect_array(2, 100000);
  for (std::size_t w = 0; w < count; ++w) {
    const JsonNode wp = waypoints.at(w);
    const std::size_t n = wp.expect_array(1, kMaxJoints);
    std::vector<double> values;
    if (t.space == TrajectorySpace::Cartesian) {
      if (n != 3)
        wp.fail("a Cartesian waypoint is a tool position [x, y, z], got " + std::to_string(n) +
                " values");
      for (std::size_t k = 0; k < 3; ++k) values.push_back(detail::length(wp.at(k)));
    } else {
      if (ctx.joints == 0) ctx.joints = n;
      if (n != ctx.joints)
        wp.fail("has " + std::to_string(n) + " values, but " + ctx.joint_count_text());
      for (std::size_t i = 0; i < n; ++i)
        values.push_back(joint_quantity(wp.at(i), ctx, i, Dimension::Angle, Dimension::Length));
    }
    t.waypoints.push_back(std::move(values));
  }
  const std::size_t segments = count - 1;
  if (t.space == TrajectorySpace::Cartesian) {
    // The time law runs along the path, so it is timed by durations and is rest to rest at every
    // waypoint: a spline through corners would need infinite acceleration.
    if (t.profile == TrajectoryProfile::Spline || t.profile == TrajectoryProfile::Blended)
      node.at("profile").fail("a Cartesian path takes \"cubic\", \"quintic\" or \"trapezoidal\"");
    for (const char* key : {"max_velocity", "max_acceleration"})
      if (const auto v = node.find(key)) v->fail("a Cartesian path is timed by \"durations\"");
    if (const auto init = node.find("initial_joints")) {
      const std::size_t n = init->expect_array(1, kMaxJoints);
      if (ctx.robot && n != ctx.joints)
        init->fail("has " + std::to_string(n) + " values, but " + ctx.joint_count_text());
      std::vector<double> q;
      for (std::size_t i = 0; i < n; ++i)
        q.push_back(joint_quantity(init->at(i), ctx, i, Dimension::Angle, Dimension::Length));
      t.initial_joints = q;
    }
    if (const auto pitch = node.find("wrist_pitch"))
      t.wrist_pitch = pitch->quantity(Dimension::Angle);
  } else {
    for (const char* key : {"initial_joints", "wrist_pitch"})
      if (const auto v = node.find(key)) v->fail("applies to \"space\": \"cartesian\" only");
  }
  const auto durations = node.find("durations");
  const auto vmax = node.find("max_velocity");
  const auto amax = node.find("max_acceleration");
  if (vmax || amax) {
    const JsonNode& given = vmax ? *vmax : *amax;
    if (t.profile != TrajectoryProfile::Trapezoidal)
      given.fail("velocity and acceleration limits time a \"trapezoidal\" profile only");
    if (durations)
      durations->fail("give either durations or max_velocity and max_acceleration, not both");
    if (!vmax || !amax) node.at(vmax ? "max_acceleration" : "max_velocity");
    t.max_velocity =
        per_joint_list(*vmax, ctx, Dimension::AngularVelocity, Dimension::LinearVelocity, true);
    t.max_acceleration = per_joint_list(*amax, ctx, Dimension::AngularAcceleration,
                                        Dimension::LinearAcceleration, true);
    if (const auto h = node.find("hold_time")) t.hold_time = hold_times(*h, t.waypoints);
  } else {
    if (const auto h = node.find("hold_time"))
      h->fail(
          "applies to a trapezoid timed by max_velocity and max_acceleration; with "
          "\"durations\" a hold lasts its own segment's duration");
    const JsonNode d = node.at("durations");
    d.expect_array(segments, segments);
    for (std::size_t s = 0; s < segments; ++s)
      t.durations.push_back(detail::positive(d.at(s), Dimension::Time));
  }
  for (const char* key : {"velocities", "accelerations"}) {
    const auto given = node.find(key);
    if (!given) continue;
    const bool velocity = std::string(key) == "velocities";
    if (t.space != TrajectorySpace::Joint || !(t.profile == TrajectoryProfile::Quintic ||
                                               (velocity && t.profile == TrajectoryProfile::Cubic)))
      given->fail(velocity ? "applies to joint-space \"cubic\" and \"quintic\" profiles only"
                           : "applies to joint-space \"quintic\" profiles only");
    given->expect_array(count, count);
    auto& lists = velocity ? t.velocities : t.accelerations;
    for (std::size_t w = 0; w < count; ++w) {
      const JsonNode list = given->at(w);
      const std::size_t n = list.expect_array(ctx.joints, ctx.joints);
      std::vector<double> values;
      for (std::size_t i = 0; i < n; ++i)
        values.push_back(velocity
                             ? joint_quantity(list.at(i), ctx, i, Dimension::AngularVelocity,
                                              Dimension::LinearVelocity)
                             : joint_quantity(list.at(i), ctx, i, Dimension::AngularAcceleration,
                                              Dimension::LinearAcceleration));
      lists.push_back(std::move(values));
    }
  }
  if (t.profile == TrajectoryProfile::Blended) {
    const JsonNode b = node.at("blend_time");
    t.blend_time = detail::positive(b, Dimension::Time);
    if (*t.blend_time > *std::min_element(t.durations.begin(), t.durations.end()))
      b.fail("must not exceed the shortest segment's duration, or the blends would overlap");
  } else if (const auto b = node.find("blend_time")) {
    b->fail("applies to the \"mstraj\" profile only");
  }
  const auto samples = node.find("samples_per_segment");
  const auto dt = node.find("dt");
  if (samples && dt) dt->fail("give either samples_per_segment or dt, not both");
  if (samples)
    t.samples_per_segment = static_cast<int>(samples->integer(2, kMaxJointSamples));
  else if (dt)
    t.dt = detail::positive(*dt, Dimension::Time);
  else
    t.samples_per_segment = 100;
  check_sampling_plan(node, t, ctx);
  return t;
}

// Each joint-space waypoint value outside the robot's position limits: its JSON Pointer and why.
struct OutsideWaypoint {
  std::string pointer, why;
};
std::vector<OutsideWaypoint> waypoints_outside_limits(const JsonNode& trajectory,
                                                      const TrajectorySpec& spec,
                                                      const Robot& robot) {
  std::vector<OutsideWaypoint> out;
  if (spec.space != TrajectorySpace::Joint) return out;
  for (std::size_t w = 0; w < spec.waypoints.size(); ++w) {
    const std::vector<double>& values = spec.waypoints[w];
    const JointVector q =
        Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    for (const OutsideLimits& o : joints_outside_limits(robot, q)) {
      const JsonNode node = trajectory.at("waypoints").at(w).at(static_cast<std::size_t>(o.joint));
      std::string text = outside_limits_text(robot, o);
      if (o.degrees_likely && node.json().is_number())
        text += "; a plain number is radians: were degrees meant (\"" + node.shown() + " deg\")?";
      out.push_back({node.path(), text});
    }
  }
  return out;
}

}  // namespace

Task load_task(const std::string& path, const Robot* robot, Warnings* warnings) {
  const nlohmann::json doc = detail::read_json_file(path);
  const JsonNode root(doc, path);
  detail::expect_schema(root, kTaskSchema);
  root.expect_object({"schema", "name", "source", "robot", "trajectory", "payload", "torque_limits",
                      "check_joints", "safety_factor", "peak_factor", "continuous_factor",
                      "check_rms", "search", "cycle", "supply", "ambient_temperature",
                      "allow_outside_limits"});
  Task task;
  task.file = path;
  task.name = root.at("name").name();
  if (const auto s = root.find("source")) task.source = s->string();
  std::unique_ptr<Robot> named_robot;
  if (const auto r = root.find("robot")) {
    task.robot_file = detail::sibling_path(path, r->string());
    if (!robot) {
      if (!detail::path_exists(*task.robot_file)) r->fail("no robot file " + *task.robot_file);
      named_robot = std::make_unique<Robot>(load_robot(*task.robot_file));
      robot = named_robot.get();
    }
  }
  JointContext ctx{robot, robot ? static_cast<std::size_t>(robot->dof()) : 0};
  task.trajectory = trajectory(root.at("trajectory"), ctx);
  if (const auto a = root.find("allow_outside_limits"))
    task.trajectory.allow_outside_limits = a->boolean();
  if (robot) {
    const std::vector<OutsideWaypoint> outside =
        waypoints_outside_limits(root.at("trajectory"), task.trajectory, *robot);
    // A waypoint outside the limits is refused where it is written (the sampled motion is
    // checked too, for what an interpolation overshoots), unless the task allows it.
    if (!outside.empty() && !task.trajectory.allow_outside_limits)
      throw InputError(path, outside.front().pointer,
                       outside.front().why +
                           (outside.size() > 1 ? "; and " + std::to_string(outside.size() - 1) +
                                                     " more waypoint value(s) outside"
                                               : std::string()) +
                           " (\"allow_outside_limits\": true analyses such a motion anyway)");
    if (warnings)
      for (const OutsideWaypoint& o : outside)
        warnings->push_back(path + ": " + o.pointer + ": " + o.why);
  }
  if (const auto c = root.find("cycle")) {
    c->expect_object({"rest"});
    task.trajectory.rest = detail::non_negative(c->at("rest"), Dimension::Time);
  }
  if (const auto s = root.find("supply")) task.supply = detail::supply(*s);
  if (const auto a = root.find("ambient_temperature"))
    task.ambient_temperature = detail::ambient_temperature(*a);
  if (const auto p = root.find("payload")) task.payload.body = detail::rigid_body(*p, nullptr);
  if (const auto limits = root.find("torque_limits"))
    task.torque_limits = per_joint_list(*limits, ctx, Dimension::Torque, Dimension::Force, false);
  if (const auto check = root.find("check_joints")) {
    const std::size_t n = check->expect_array(1, kMaxJoints);
    const long long joints = ctx.joints ? static_cast<long long>(ctx.joints) : kMaxJoints;
    std::set<long long> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const long long j = check->at(i).integer(1, joints);
      if (!seen.insert(j).second)
        check->at(i).fail("joint " + std::to_string(j) + " is listed twice");
      task.check_joints.push_back(static_cast<int>(j));
    }
  }
  if (const auto f = root.find("safety_factor")) task.safety_factor = safety_factor(*f);
  task.peak_factor = task.continuous_factor = task.safety_factor;
  if (const auto f = root.find("peak_factor")) task.peak_factor = safety_factor(*f);
  if (const auto f = root.find("continuous_factor")) task.continuous_factor = safety_factor(*f);
  if (const auto r = root.find("check_rms")) task.check_rms = r->boolean();
  if (const auto s = root.find("search")) {
    s->expect_object({"increment", "max", "paper_reading"});
    if (const auto r = s->find("paper_reading"))
      task.search.paper_reading = detail::choice(*r, {"as-printed", "cumulative"}) == "as-printed"
                                      ? PaperReading::AsPrinted
                                      : PaperReading::Cumulative;
    if (const auto inc = s->find("increment"))
      task.search.increment = detail::positive(*inc, Dimension::Mass);
    if (const auto max = s->find("max")) task.search.max = detail::mass(*max);
    if (task.search.max < task.search.increment)
      s->fail("the search maximum must be at least one increment");
    if (task.search.max / task.search.increment > kMaxSearchSteps)
      s->fail("more than " + std::to_string(static_cast<long long>(kMaxSearchSteps)) +
              " search steps; use a larger increment");
  }
  // What the stepping methods will refuse, said now (the other methods take the task).
  const double work = std::floor(task.search.max / task.search.increment + 1e-9) *
                      static_cast<double>(sampling_plan(task.trajectory).samples) *
                      static_cast<double>(ctx.joints ? ctx.joints : 1);
  if (warnings && work > kMaxSteppingJointEvaluations)
    warnings->push_back(path + ": /search: --method increment and paper will refuse this task: " +
                        "its steps × samples × joints, " + scientific(work, 2) +
                        ", are more than the limit of " +
                        scientific(kMaxSteppingJointEvaluations, 0) +
                        "; use a larger increment, a smaller maximum or fewer samples");
  return task;
}

}  // namespace armcap
