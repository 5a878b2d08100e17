// The payload methods: JSON results and their printed form.

#include "payload_methods.hpp"

#include <cmath>
#include <iostream>
#include <optional>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

std::string kg(double m) {
  return std::isfinite(m) ? fixed(m, 4) + " kg" : "unbounded";
}

nlohmann::json pose_json(const JointVector& q) {
  return vector_json(Eigen::VectorXd(q));
}

std::string pose_text(const Robot& robot, const JointVector& q) {
  std::string s = "[";
  for (int j = 0; j < robot.dof(); ++j) s += (j ? ", " : "") + joint_value_text(robot, j, q(j));
  return s + "]";
}

// The keys every method reports about where its limit binds.
void add_limiting_point(nlohmann::json& out, const PayloadProblem& p, int joint, std::size_t sample,
                        bool rms) {
  if (joint < 0) {
    out["limiting_joint"] = nullptr;
    out["limiting_time_s"] = nullptr;
    out["limiting_pose"] = nullptr;
    return;
  }
  const Eigen::Index k = static_cast<Eigen::Index>(sample);
  out["limiting_joint"] = joint + 1;
  out["limiting_joint_name"] = p.robot.joint(joint).name;
  out["limit_kind"] = rms ? "rms" : "peak";
  out["limiting_time_s"] = rms ? nlohmann::json(nullptr) : nlohmann::json(p.samples.t(k));
  out["limiting_pose"] = rms ? nlohmann::json(nullptr) : vector_json(p.samples.q.col(k));
}

std::string limiting_text(const PayloadProblem& p, int joint, std::size_t sample, bool rms) {
  if (joint < 0) return "no checked joint feels the payload";
  const std::string who = p.limits.joint_label(joint);
  if (rms) return who + ", by its RMS torque over the motion";
  const Eigen::Index k = static_cast<Eigen::Index>(sample);
  return who + " at t = " + fixed(p.samples.t(k), 4) + " s, pose " +
         pose_text(p.robot, p.samples.q.col(k));
}

nlohmann::json optimizer_json(const OptimizerReport& r) {
  return {{"algorithm", r.algorithm},
          {"evaluations", r.evaluations},
          {"tolerance", r.tolerance},
          {"stop_reason", r.stop_reason}};
}

std::string optimizer_text(const OptimizerReport& r) {
  return r.algorithm + ", " + std::to_string(r.evaluations) + " evaluations, " + r.tolerance +
         ", stopped: " + r.stop_reason;
}

}  // namespace

nlohmann::json optional_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// Per-joint utilisation along the motion at payload m: the curves and their peaks.
void add_utilization(nlohmann::json& out, const PayloadProblem& p, double payload_kg, bool print) {
  const double m = std::isfinite(payload_kg) ? payload_kg : 0.0;  // unbounded: shown unloaded
  const PayloadTorques& torques = p.torques;
  const Eigen::MatrixXd u = torque_utilization(torques, p.samples, p.limits, m);
  nlohmann::json joints = nlohmann::json::array();
  Table table({"joint", "limit from", "checked", "peak |τ|", "peak utilisation", "at t"});
  for (int j = 0; j < p.robot.dof(); ++j) {
    Eigen::Index k = 0;
    const double peak = u.row(j).maxCoeff(&k);
    const double tau = std::abs(torques.tau0(j, k) + m * torques.tau1(j, k));
    joints.push_back({{"joint", j + 1},
                      {"name", p.robot.joint(j).name},
                      {"limit_source", p.limits.source(j)},
                      {"checked", p.limits.checked(j)},
                      {"peak_torque_Nm", tau},
                      {"peak_utilization", optional_number(peak)},
                      {"peak_time_s", p.samples.t(k)},
                      {"utilization", vector_json(u.row(j).transpose())}});
    table.add_row({std::to_string(j + 1) + " " + p.robot.joint(j).name, p.limits.source(j),
                   p.limits.checked(j) ? "yes" : "no", fixed(tau, 4) + " N·m",
                   std::isfinite(peak) ? fixed(peak * 100.0, 1) + " %" : "beyond no-load speed",
                   fixed(p.samples.t(k), 4) + " s"});
  }
  out["t"] = vector_json(p.samples.t);
  out["joints"] = joints;
  if (print) {
    std::cout << "\nwith " << kg(m) << " along the motion:\n";
    table.print(std::cout);
  }
}

void run_paper(nlohmann::json& out, const PayloadProblem& p, PaperReading reading, bool print) {
  const SteppingResult r =
      paper_payload_search(p.robot, p.samples, p.task.payload.body, p.limits, p.task.search);
  const double m4 = p.robot.joint(p.robot.dof() - 1).link.mass;
  const std::string reading_name = reading == PaperReading::AsPrinted ? "as-printed" : "cumulative";
  out["m_lim_kg"] = r.m_lim_kg;
  out["payload_kg"] = r.payload_kg;
  out["link_mass_kg"] = m4;
  out["reading"] = reading_name;
  out["reproduces"] =
      "seed 001 (Cardoso et al.), Listing 1 and Table 8: the payload lumped into the last link";
  out["increment_kg"] = p.task.search.increment;
  out["steps"] = r.steps;
  out["reached_max"] = r.reached_max;
  add_limiting_point(out, p, r.failure.joint, r.failure.sample, false);
  if (!print) return;
  std::cout << "Listing 1 of seed 001 as the paper runs it (reading: " << reading_name
            << "): the payload lumped into the last link\n\n"
            << "  m_lim, the paper's definition (last link + payload): " << kg(r.m_lim_kg) << "\n"
            << "  payload it implies: " << kg(r.payload_kg) << " (the link alone: " << kg(m4)
            << ")\n";
  if (r.reached_max)
    std::cout << "  no torque reached its limit up to the search maximum\n";
  else
    std::cout << "  the next step failed: "
              << limiting_text(p, r.failure.joint, r.failure.sample, false) << ", "
              << fixed(r.failure.ratio * 100.0, 2) << " % of its limit\n";
  std::cout << "\nThis reproduces the paper's method, not the physics: --method exact carries the "
               "payload at its own centre of mass.\n";
}

void run_increment(nlohmann::json& out, const PayloadProblem& p, bool print) {
  const SteppingResult r =
      increment_payload_search(p.model, p.samples, p.unit, p.limits, p.task.search);
  out["payload_kg"] = r.payload_kg;
  out["increment_kg"] = p.task.search.increment;
  out["steps"] = r.steps;
  out["reached_max"] = r.reached_max;
  add_limiting_point(out, p, r.failure.joint, r.failure.sample, false);
  if (!print) return;
  std::cout << "mass stepping, the payload a separate body at its own centre of mass\n\n"
            << "  payload: " << kg(r.payload_kg) << " (the last of "
            << r.steps - (r.reached_max ? 0 : 1) << " steps of " << kg(p.task.search.increment)
            << " that held)\n";
  if (r.reached_max)
    std::cout << "  no torque reached its limit up to the search maximum\n";
  else
    std::cout << "  the next step failed: "
              << limiting_text(p, r.failure.joint, r.failure.sample, false) << "\n";
}

PayloadLimit run_exact(nlohmann::json& out, const PayloadProblem& p, bool print) {
  const PayloadLimit limit = exact_payload_limit(p.torques, p.samples, p.limits);
  out["payload_kg"] = optional_number(limit.payload_kg);
  add_limiting_point(out, p, limit.joint, limit.sample, limit.rms);
  if (print)
    std::cout << "exact: τ = τ₀ + m·τ₁ along the motion, the largest m within every limit\n\n"
              << "  payload: " << kg(limit.payload_kg) << "\n"
              << "  limited by " << limiting_text(p, limit.joint, limit.sample, limit.rms) << "\n";
  return limit;
}

void run_optimize(nlohmann::json& out, const PayloadProblem& p, const OptimizeOptions& o,
                  bool print) {
  const Eigen::VectorXd scales = parse_number_list(o.scales, "--scales");
  for (const double k : scales)
    if (!(k >= 1e-3 && k <= 1e3))
      throw InputError("", "--scales", "time scales must lie between 10^-3 and 10^3");

  const PayloadLimit e = exact_payload_limit(p.torques, p.samples, p.limits);
  const OptimizedPayload opt =
      optimize_payload(p.model, p.samples, p.unit, p.limits, p.task.search.max);
  out["payload_kg"] = opt.payload_kg;
  out["exact_payload_kg"] = optional_number(e.payload_kg);
  out["at_search_max"] = opt.at_bound;
  out["optimizer"] = optimizer_json(opt.optimizer);
  add_limiting_point(out, p, opt.at_bound ? -1 : opt.at.joint, opt.at.sample, false);

  const PoseRegion region =
      o.region == "limits" ? joint_limit_region(p.robot) : task_region(p.samples);
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace("rated payload");
  const RatedPayload rated =
      rated_payload(p.model, p.unit, p.limits, region, bar ? bar->callback() : nullptr);
  if (o.progress) bar.emplace("duration sweep");
  out["rated"] = {{"region", o.region},
                  {"region_lower", pose_json(region.lower)},
                  {"region_upper", pose_json(region.upper)},
                  {"payload_kg", optional_number(rated.payload_kg)},
                  {"pose", pose_json(rated.pose)},
                  {"limiting_joint", rated.joint >= 0 ? nlohmann::json(rated.joint + 1) : nullptr},
                  {"global", optimizer_json(rated.global)},
                  {"local", optimizer_json(rated.local)},
                  {"grid",
                   {{"points", rated.grid_points},
                    {"per_joint", rated.grid_per_joint},
                    {"payload_kg", optional_number(rated.grid_payload_kg)},
                    {"pose", pose_json(rated.grid_pose)}}}};

  const std::vector<DurationPoint> sweep =
      payload_vs_time_scale(p.model, p.task.trajectory, p.unit, p.limits,
                            std::vector<double>(scales.data(), scales.data() + scales.size()),
                            bar ? bar->callback() : nullptr);
  bar.reset();
  nlohmann::json sweep_json = nlohmann::json::array();
  for (const DurationPoint& d : sweep)
    sweep_json.push_back({{"time_scale", d.time_scale},
                          {"duration_s", d.duration},
                          {"payload_kg", optional_number(d.payload_kg)}});
  out["duration"] = {{"sweep", sweep_json}, {"shortest", nullptr}};
  const double target =
      o.for_payload.empty()
          ? p.task.payload.body.mass
          : parse_quantity_argument(o.for_payload, Dimension::Mass, "--for-payload");
  if (!(target >= 0.0)) throw InputError("", "--for-payload", "must be a non-negative mass");
  std::optional<ShortestDuration> shortest;
  if (target > 0.0) {
    shortest = shortest_duration(p.model, p.task.trajectory, p.unit, p.limits, target);
    out["duration"]["shortest"] = {
        {"payload_kg", target},
        {"time_scale", shortest->time_scale},
        {"duration_s", shortest->duration},
        {"algorithm", "bisection on the time scale"},
        {"evaluations", shortest->evaluations},
        {"stop_reason", "bracket narrower than the tolerance"},
        {"tolerance", "relative " + fixed(shortest->tolerance * 1e9, 0) + "e-9 on the time scale"}};
  }
  if (!print) return;
  std::cout << "optimize (NLopt)\n\n"
            << "1. this motion: payload " << kg(opt.payload_kg)
            << (opt.at_bound ? " (the search maximum; nothing binds below it)" : "") << "\n"
            << "   " << optimizer_text(opt.optimizer) << "\n"
            << "   exact method: " << kg(e.payload_kg) << ", difference "
            << scientific(std::abs(opt.payload_kg - e.payload_kg), 2) << " kg\n"
            << "   limited by " << limiting_text(p, opt.at.joint, opt.at.sample, false) << "\n\n"
            << "2. rated payload, held still anywhere in the " << o.region
            << " box: " << kg(rated.payload_kg) << "\n"
            << "   worst pose " << pose_text(p.robot, rated.pose) << ", limited by "
            << (rated.joint >= 0 ? p.limits.joint_label(rated.joint) : "no joint") << "\n"
            << "   global: " << optimizer_text(rated.global) << "\n"
            << "   local: " << optimizer_text(rated.local) << "\n"
            << "   grid check: " << rated.grid_points << " poses (" << rated.grid_per_joint
            << " per free joint), minimum " << kg(rated.grid_payload_kg) << "\n\n"
            << "3. payload against the move's duration (exact method):\n";
  Table table({"time scale", "duration", "payload"});
  for (const DurationPoint& d : sweep)
    table.add_row({fixed(d.time_scale, 3), fixed(d.duration, 4) + " s",
                   std::isnan(d.payload_kg) ? "cannot hold zero" : kg(d.payload_kg)});
  table.print(std::cout);
  if (shortest)
    std::cout << "   shortest duration for " << kg(target) << ": " << fixed(shortest->duration, 4)
              << " s (time scale " << fixed(shortest->time_scale, 4) << ", "
              << shortest->evaluations << " evaluations by bisection)\n";
}

}  // namespace armcap::cli
