#pragma once
// The payload methods as the payload and report commands run them: each fills the JSON result
// and, when asked, prints the same result for people.

#include <nlohmann/json.hpp>
#include <string>

#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/capacity/payload_stepping.hpp"

namespace armcap::cli {

// Everything the methods share: the robot, the task's samples, the limits, the payload's shape
// and the torques τ₀ + m·τ₁ along the samples (computed once, by payload_torques).
struct PayloadProblem {
  const Robot& robot;
  const Task& task;
  const TrajectorySamples& samples;
  const TorqueLimits& limits;
  const DynamicsModel& model;
  const Payload& unit;
  const PayloadTorques& torques;
};

struct OptimizeOptions {
  std::string region = "task";  // "task" or "limits"
  std::string scales = "0.25,0.5,0.75,1,1.5,2,3,4";
  std::string for_payload;  // empty: the task's payload mass
  double time_scale = 1.0;  // --time-scale of the samples; the sweep's scales are the task's own
  bool progress = true;     // progress bars on a terminal's stderr for the long searches
};

void run_paper(nlohmann::json& out, const PayloadProblem& p, PaperReading reading, bool print);
void run_increment(nlohmann::json& out, const PayloadProblem& p, bool print);
PayloadLimit run_exact(nlohmann::json& out, const PayloadProblem& p, bool print);
void run_optimize(nlohmann::json& out, const PayloadProblem& p, const OptimizeOptions& o,
                  bool print);
/// Each joint's utilisation along the motion at payload m (`joints`, `t`), printed as a table.
void add_utilization(nlohmann::json& out, const PayloadProblem& p, double payload_kg, bool print);

/// A number, or null when it is not finite (unbounded, undefined).
nlohmann::json optional_number(double v);

}  // namespace armcap::cli
