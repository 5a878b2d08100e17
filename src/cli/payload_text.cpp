// The payload methods' results for people.

#include "payload_text.hpp"

#include <algorithm>
#include <cmath>

#include "args.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

std::string kg(double m) {
  return std::isfinite(m) ? fixed(m, 4) + " kg" : "unbounded";
}

// Where a limit binds; a continuous one by the joint's heat where its servo has a heat network
// (every method judges it so), else by its RMS torque.
std::string limiting_text(const PayloadProblem& p, int joint, std::size_t sample, bool rms) {
  if (joint < 0) return kUnfeltReason;
  const std::string who = p.limits.joint_label(joint);
  if (rms)
    return who + ", by its " + (p.limits.heat(joint) ? "heat" : "RMS torque") + " over the cycle";
  const Eigen::Index k = static_cast<Eigen::Index>(sample);
  return who + " at t = " + fixed(p.samples.t(k), 4) + " s, pose " +
         pose_text(p.robot, p.samples.q.col(k));
}

// One limit: its payload and where it binds, or why there is no finite one.
std::string limit_text(const PayloadProblem& p, const PayloadLimit& l) {
  if (std::isnan(l.payload_kg)) return "none: " + l.reason;
  if (!l.bounded()) return "unbounded: " + l.reason;
  return kg(l.payload_kg) + ", " + limiting_text(p, l.joint, l.sample, l.rms);
}

// The exact peak and continuous limits, and which one the task's checks make the answer.
void print_limits(std::ostream& out, const PayloadProblem& p, const PayloadLimits& l) {
  out << "\n  peak limit (the torque-speed envelope at every instant): " << limit_text(p, l.peak);
  if (peak_at_current_limit(p, l.peak))
    out << "; there its servo's current limit (" << fixed(*p.limits.current_limit(l.peak.joint), 3)
        << " A) is below its envelope and governs";
  if (l.peak.least.joint >= 0)
    out << "\n    and at least " << kg(l.peak.least.kg) << ": lighter, "
        << p.limits.joint_label(l.peak.least.joint)
        << " is beyond its limit at t = " << fixed(l.peak.least.time, 4)
        << " s (the payload's weight helps the motion there)";
  if (l.overload_checked)
    out << "\n  overload limit (a servo above its overload threshold for its protection time): "
        << limit_text(p, l.overload);
  out << "\n  continuous limit (" << continuous_basis_text(l.continuous.thermal)
      << "): " << limit_text(p, l.continuous) << "\n  governing: the " << l.governing_name()
      << " limit"
      << (l.continuous_checked
              ? " (the task checks both)"
              : " (the task checks peak torques only; \"check_rms\": true holds the continuous "
                "rating too)")
      << "\n";
}

std::string optimizer_text(const OptimizerReport& r) {
  return r.algorithm + ", " + std::to_string(r.evaluations) + " evaluations, " + r.tolerance +
         ", stopped: " + r.stop_reason;
}

}  // namespace

void print_utilization(std::ostream& out, const PayloadProblem& p,
                       const std::vector<JointUtilization>& u, double payload_kg) {
  // The peak torque and the torque where the utilization peaks differ: the limit falls with the
  // speed (the torque-speed envelope), so the limiting instant is often not the torque's peak.
  Table table({"joint", "limit from", "checked", "peak |τ|", "at t", "peak utilization",
               "|τ| there", "at t", "RMS τ", "RMS / rating"});
  const auto at = [&](std::size_t k) {
    return fixed(p.samples.t(static_cast<Eigen::Index>(k)), 4) + " s";
  };
  for (const JointUtilization& j : u)
    table.add_row({std::to_string(j.joint + 1) + " " + p.robot.joint(j.joint).name,
                   p.limits.source(j.joint), p.limits.checked(j.joint) ? "yes" : "no",
                   fixed(j.peak_torque, 4) + " N·m", at(j.peak_torque_sample),
                   std::isfinite(j.peak_utilization) ? utilization_text(j.peak_utilization)
                                                     : "beyond no-load speed !",
                   fixed(j.torque_at_peak_utilization, 4) + " N·m", at(j.peak_sample),
                   fixed(j.rms_torque, 4) + " N·m",
                   utilization_text(j.rms_utilization) + (j.thermal ? " heat" : "")});
  out << "\nwith " << kg(std::isfinite(payload_kg) ? payload_kg : 0.0) << " along the motion:\n";
  table.print(out);
  const bool over = std::any_of(u.begin(), u.end(), [](const JointUtilization& j) {
    return j.peak_utilization > 1.0 || j.rms_utilization > 1.0;
  });
  if (over) out << kOverRatingNote << "\n";
}

// Where the lighter steps were beyond a limit that a heavier payload brings back.
void print_least_stepped(std::ostream& out, const SteppingResult& r) {
  if (r.least_kg > 0.0)
    out << "  held from " << kg(r.least_kg)
        << " up: lighter, a limit is beyond (the payload's weight helps the motion there)\n";
}

void print_payload(std::ostream& out, const PayloadProblem& p, const PaperPayload& r) {
  const std::string reading = r.reading == PaperReading::AsPrinted ? "as-printed" : "cumulative";
  out << "Listing 1 of seed 001 as the paper runs it (reading: " << reading
      << "): the payload lumped into the last link\n\n"
      << "  m_lim, the paper's definition (last link + payload): " << kg(r.search.m_lim_kg) << "\n"
      << "  payload it implies: " << kg(r.search.payload_kg)
      << " (the link alone: " << kg(r.link_mass_kg) << ")\n";
  print_least_stepped(out, r.search);
  if (r.search.reached_max)
    out << "  no torque reached its limit up to the search maximum\n";
  else
    out << "  the next step failed: "
        << limiting_text(p, r.search.failure.joint, r.search.failure.sample, r.search.failure.rms)
        << ", " << fixed(r.search.failure.ratio * 100.0, 2) << " % of its limit\n";
  out << "\nThis reproduces the paper's method, not the physics: --method exact carries the "
         "payload at its own center of mass. The exact limits of the same task:\n";
  print_limits(out, p, r.limits);
}

void print_payload(std::ostream& out, const PayloadProblem& p, const IncrementPayload& r) {
  out << "mass stepping, the payload a separate body at its own center of mass\n\n"
      << "  payload: " << kg(r.search.payload_kg) << " (the last of "
      << r.search.steps - (r.search.reached_max ? 0 : 1) << " steps of "
      << kg(p.task.search.increment) << ")\n";
  print_least_stepped(out, r.search);
  if (r.search.reached_max)
    out << "  no torque reached its limit up to the search maximum\n";
  else
    out << "  the next step failed: "
        << limiting_text(p, r.search.failure.joint, r.search.failure.sample, r.search.failure.rms)
        << "\n";
  print_limits(out, p, r.limits);
}

void print_payload(std::ostream& out, const PayloadProblem& p, const ExactPayload& r) {
  out << "exact: τ = τ₀ + m·τ₁ along the motion, the largest m within every limit\n\n"
      << "  payload: " << kg(r.limit.payload_kg);
  if (r.limit.bounded())
    out << " along this task, by its "
        << (r.limit.overload ? "overload"
            : r.limit.rms    ? "continuous"
                             : "peak")
        << " limit (the rated payloads, held still anywhere in reach: armcap spec)";
  out << "\n";
  if (r.limit.bounded())
    out << "  limited by " << limiting_text(p, r.limit.joint, r.limit.sample, r.limit.rms) << "\n";
  else
    out << "  " << r.limit.reason << "\n";
  print_limits(out, p, r.limits);
}

void print_payload(std::ostream& out, const PayloadProblem& p, const OptimizePayload& r) {
  const OptimizedPayload& m = r.motion;
  out << "optimize (NLopt)\n\n"
      << "1. this motion: payload " << kg(m.payload_kg)
      << (m.at_bound ? " (the search maximum; nothing binds below it)" : "") << "\n"
      << "   " << optimizer_text(m.optimizer) << "\n"
      << "   exact method: " << kg(r.exact_payload_kg);
  if (std::isfinite(r.exact_payload_kg))
    out << ", difference " << scientific(std::abs(m.payload_kg - r.exact_payload_kg), 2) << " kg";
  out << "\n";
  if (!m.at_bound)
    out << "   limited by " << limiting_text(p, m.at.joint, m.at.sample, m.at.rms) << "\n";
  print_limits(out, p, r.limits);
  const auto rated_line = [&](const std::optional<RatedPayload>& held, const std::string& reason) {
    if (!held) return "none: " + reason;
    return kg(held->payload_kg) + (held->joint >= 0
                                       ? ", worst pose " + pose_text(p.robot, held->pose) +
                                             ", limited by " + p.limits.joint_label(held->joint)
                                       : ": " + held->unbounded_reason);
  };
  out << "\n2. rated payload, held still anywhere in the " << pose_region_name(r.region_kind)
      << " box: " << rated_line(r.rated, r.rated_reason) << "\n"
      << "   against the stall torques: " << rated_line(r.rated_peak, r.rated_peak_reason) << "\n"
      << "   against the continuous ratings (holding still is a continuous load): "
      << rated_line(r.rated_continuous, r.rated_continuous_reason)
      << (p.limits.checks_rms() ? "" : " (not checked: the task's check_rms is false)") << "\n";
  if (r.rated)
    out << "   global: " << optimizer_text(r.rated->global) << "\n"
        << "   local: " << optimizer_text(r.rated->local) << "\n"
        << "   grid check: " << r.rated->grid_points << " poses ("
        << (r.rated->grid_per_joint > 0
                ? std::to_string(r.rated->grid_per_joint) + " per free joint"
                : std::string("uniform random in the box"))
        << "), minimum " << kg(r.rated->grid_payload_kg) << "\n";
  out << "\n"
      << "3. payload against the move's duration (exact method):\n";
  Table table({"time scale", "duration", "payload"});
  for (const DurationPoint& d : r.sweep)
    table.add_row({fixed(d.time_scale, 3), fixed(d.duration, 4) + " s",
                   d.reason.empty() ? kg(d.payload_kg) : d.reason});
  table.print(out);
  if (r.shortest)
    out << "   shortest duration for " << kg(r.target_kg) << ": " << fixed(r.shortest->duration, 4)
        << " s (time scale " << fixed(r.shortest->time_scale, 4) << ", " << r.shortest->evaluations
        << " evaluations by bisection)\n";
  else if (!r.shortest_reason.empty())
    out << "   shortest duration for " << kg(r.target_kg) << ": none, " << r.shortest_reason
        << "\n";
}

}  // namespace armcap::cli
