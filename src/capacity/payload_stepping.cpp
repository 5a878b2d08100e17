// Mass-stepping payload searches: seed 001's Listing 1 as printed, and the same stepping with
// the payload as its own body.

#include <cmath>
#include <functional>
#include <string>

#include "armcap/capacity/payload_stepping.hpp"
#include "armcap/core/error.hpp"

namespace armcap {

namespace {

// Masses rounded to 10^-9 kg, so that sums of decimal steps read as the decimals they are
// (0.1298 + 9 x 0.05 = 0.5798, not 0.5798000000000001).
double rounded_mass(double kg) {
  return std::round(kg * 1e9) / 1e9;
}

// The k-th mass of a search.
double stepped_mass(double start, int k, double increment) {
  return rounded_mass(start + k * increment);
}

// Number of masses the search may evaluate, refused when it would run for minutes.
int step_count(const SearchSpec& search, const TrajectorySamples& samples) {
  const double steps = std::floor(search.max / search.increment + 1e-9);
  const double joints = static_cast<double>(samples.q.rows());
  const double work = steps * static_cast<double>(samples.t.size()) * joints;
  if (work > kMaxSteppingJointEvaluations)
    throw InputError("", "/search",
                     std::to_string(static_cast<long long>(steps)) + " steps over " +
                         std::to_string(samples.t.size()) + " samples of " +
                         std::to_string(samples.q.rows()) + " joints is more than the limit of " +
                         std::to_string(static_cast<long long>(kMaxSteppingJointEvaluations)) +
                         " (steps × samples × joints); use a larger increment, a smaller "
                         "maximum or fewer samples");
  return static_cast<int>(steps);
}

// The stepping both searches share: the masses k·dm, k = 1, 2, ..., each judged by `at(k)`, until
// one is beyond a limit (by more than kPayloadAtLimit) after one held. Where zero payload is
// beyond a limit that a heavier one brings back (a motion timed to its limits for a payload,
// whose weight helps it), the lighter masses that fail are stepped over: the payloads that hold
// are an interval, as the exact method finds them, and `least` is the first that held. Throws as
// require_unloaded_arm_holds does when no mass up to the search's maximum holds.
struct Stepped {
  int last = 0;   // the last k that held (0: zero payload, and nothing after it)
  int least = 0;  // the first k that held (0: zero payload)
};
Stepped step_masses(int steps, const PeakUtilization& zero,
                    const std::function<PeakUtilization(int)>& at,
                    const std::function<void()>& none_holds, SteppingResult& result) {
  const auto holds = [](const PeakUtilization& u) { return u.ratio <= 1.0 + kPayloadAtLimit; };
  bool held = holds(zero);
  Stepped out;
  for (int k = 1; k <= steps; ++k) {
    const PeakUtilization u = at(k);
    result.steps = k;
    if (holds(u)) {
      if (!held) out.least = k;
      held = true;
      out.last = k;
    } else if (held) {
      result.failure = u;
      break;
    }
  }
  if (!held) none_holds();
  result.reached_max = result.failure.joint < 0;
  return out;
}

}  // namespace

SteppingResult paper_payload_search(const Robot& robot, const TrajectorySamples& samples,
                                    const RigidBody& task_payload, const TorqueLimits& limits,
                                    const SearchSpec& search) {
  const int steps = step_count(search, samples);
  DynamicsData data;
  const DynamicsModel unloaded(robot);
  RobotDescription lumped = robot.description();
  RigidBody& link = lumped.joints.back().link;
  const double m40 = link.mass, dm = search.increment;
  const Eigen::Vector3d l4 = link.com, lc = task_payload.com;
  double m4 = m40;  // the lumped mass of the pass before
  const auto at = [&](int k) {
    const double mass = stepped_mass(m40, k, dm);  // m4 + dm
    link.mass = mass;
    link.com = search.paper_reading == PaperReading::AsPrinted
                   ? Eigen::Vector3d((m4 * l4 + dm * lc) / mass)
                   : Eigen::Vector3d((m40 * l4 + (mass - m40) * lc) / mass);
    m4 = mass;
    return peak_utilization(DynamicsModel(Robot(lumped)), data, samples, nullptr, limits);
  };
  SteppingResult result;
  const Stepped s = step_masses(
      steps, peak_utilization(unloaded, data, samples, nullptr, limits), at,
      [&] { require_unloaded_arm_holds(unloaded, data, samples, limits); }, result);
  result.m_lim_kg = stepped_mass(m40, s.last, dm);
  result.payload_kg = rounded_mass(result.m_lim_kg - m40);
  result.least_kg = rounded_mass(stepped_mass(m40, s.least, dm) - m40);
  return result;
}

SteppingResult increment_payload_search(const DynamicsModel& model,
                                        const TrajectorySamples& samples, const Payload& unit,
                                        const TorqueLimits& limits, const SearchSpec& search) {
  const int steps = step_count(search, samples);
  DynamicsData data;
  const auto at = [&](int k) {
    const Payload payload = scaled_payload(unit, stepped_mass(0.0, k, search.increment));
    return peak_utilization(model, data, samples, &payload, limits);
  };
  SteppingResult result;
  const Stepped s = step_masses(
      steps, peak_utilization(model, data, samples, nullptr, limits), at,
      [&] { require_unloaded_arm_holds(model, data, samples, limits); }, result);
  result.payload_kg = stepped_mass(0.0, s.last, search.increment);
  result.least_kg = stepped_mass(0.0, s.least, search.increment);
  result.m_lim_kg = result.payload_kg;
  return result;
}

}  // namespace armcap
