// Evaluating the designs of a sweep.

#include "armcap/sizing/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "armcap/capacity/payload_problem.hpp"
#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "armcap/dynamics/model.hpp"
#include "armcap/model/link_scaling.hpp"
#include "armcap/model/supply_voltage.hpp"
#include "armcap/model/torque_limits.hpp"

namespace armcap {

namespace {

bool moves_its_rotor(const Actuator& a) {
  return a.output_inertia() > 0.0;
}

bool same_voltage(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(a, b);
}

}  // namespace

SweepEvaluator::SweepEvaluator(const SweepSpec& spec, const Robot& robot, const Task& task,
                               const ActuatorCatalog& catalog)
    : spec_(spec), task_(task), unit_(unit_payload(task.payload.body)) {
  if (static_cast<int>(spec.actuators.size()) != robot.dof())
    throw InputError(spec.file, "/axes/actuators",
                     "has " + std::to_string(spec.actuators.size()) +
                         " candidate lists, but robot \"" + robot.name() + "\" has " +
                         std::to_string(robot.dof()) + " joints");
  shares_ = robot.description().link_masses_include_actuators;
  // One arm runs from one supply: with one, every candidate is taken at its voltage (refused
  // where the catalog does not reach it, as power refuses it); without, each candidate keeps its
  // own voltage, which a design of several voltages cannot have, so the sweep says so.
  const std::optional<Supply>& supply = task_supply(robot, task);
  std::vector<double> voltages;
  for (int j = 0; j < robot.dof(); ++j) {
    const auto& own = robot.joint(j).actuator;
    if (own && moves_its_rotor(*own)) shares_ = false;
    std::vector<Actuator> list;
    std::vector<double> described;
    for (std::size_t k = 0; k < spec.actuators[static_cast<std::size_t>(j)].size(); ++k) {
      const std::string& name = spec.actuators[static_cast<std::size_t>(j)][k];
      const Actuator* a = catalog.find(name);
      if (!a)
        throw InputError(spec.file,
                         "/axes/actuators/" + std::to_string(j) + "/" + std::to_string(k),
                         "no actuator " + quoted_value(name) + " in " + catalog.file);
      const std::string pointer = "/axes/actuators/" + std::to_string(j) + "/" + std::to_string(k);
      Actuator candidate = *a;
      if (supply) {
        try {
          candidate = actuator_at_voltage(*a, supply->voltage, catalog, pointer);
        } catch (const InputError& e) {
          throw InputError(
              spec.file, pointer,
              e.message() + " (the supply of " + (task.supply ? task.file : "the robot") + ")");
        }
      } else {
        described.push_back(a->voltage);
        if (std::none_of(voltages.begin(), voltages.end(),
                         [&](double v) { return same_voltage(v, a->voltage); }))
          voltages.push_back(a->voltage);
      }
      if (moves_its_rotor(candidate)) shares_ = false;
      list.push_back(candidate);
    }
    combinations_ *= list.size();
    candidates_.push_back(list);
    described_.push_back(described);
  }
  if (voltages.size() > 1) {
    std::sort(voltages.begin(), voltages.end());
    std::string list;
    for (const double v : voltages) list += (list.empty() ? "" : ", ") + fixed(v, 2) + " V";
    if (spec.allow_mixed_voltages) {
      warnings_.push_back(spec.file + ": /allow_mixed_voltages: the candidates are described at " +
                          list +
                          ", each taken at its own voltage: a design that mixes them has "
                          "a bus of several voltages, which no arm has");
    } else {
      // A design of one voltage needs one voltage every joint has a candidate at.
      const bool one = std::any_of(voltages.begin(), voltages.end(), [&](double v) {
        return std::all_of(described_.begin(), described_.end(), [&](const auto& joint) {
          return std::any_of(joint.begin(), joint.end(),
                             [&](double w) { return same_voltage(v, w); });
        });
      });
      if (!one)
        throw InputError(spec.file, "/axes/actuators",
                         "every design mixes servos described at different voltages (" + list +
                             "), and one bus feeds an arm's servos: give every joint candidates "
                             "of one voltage, a \"supply\" in the task (which takes each "
                             "candidate at its voltage), or \"allow_mixed_voltages\": true");
    }
  }
  if (spec_.payloads.empty()) spec_.payloads = {task.payload.body.mass};
  std::size_t variants = 1;
  for (std::size_t a = 0; a < spec.links.size(); ++a) {
    int joint = -1;
    for (int j = 0; j < robot.dof(); ++j)
      if (robot.joint(j).name == spec.links[a].joint) joint = j;
    if (joint < 0)
      throw InputError(
          spec.file, "/axes/links/" + spec.links[a].joint,
          "robot \"" + robot.name() + "\" has no joint " + quoted_value(spec.links[a].joint));
    link_joints_.push_back(joint);
    variants *= spec.links[a].factors.size();
  }
  if (variants * spec_.time_scales.size() > 10'000)
    throw InputError(spec.file, "/axes/links",
                     "with the time scales makes " +
                         std::to_string(variants * spec_.time_scales.size()) +
                         " motions to sample, beyond the 10,000 a sweep keeps");
  count_ = variants * combinations_ * spec_.time_scales.size() * spec_.payloads.size();
  for (std::size_t v = 0; v < variants; ++v) {
    // Link axis 1 the slowest to change.
    std::vector<double> factors(spec.links.size());
    std::size_t rest = v;
    Robot scaled = robot;
    for (std::size_t a = spec.links.size(); a-- > 0;) {
      factors[a] = spec.links[a].factors[rest % spec.links[a].factors.size()];
      rest /= spec.links[a].factors.size();
    }
    for (std::size_t a = 0; a < spec.links.size(); ++a)
      scaled =
          in_file(spec.file, [&] { return with_link_scaled(scaled, link_joints_[a], factors[a]); });
    const DynamicsModel model(scaled);
    DynamicsData data;
    Variant variant{scaled, factors, {}};
    for (const double scale : spec_.time_scales) {
      Timing t{
          scale,
          in_file(task.file, [&] { return sample_trajectory(task.trajectory, &scaled, scale); }),
          {}};
      if (shares_) payload_torques(model, data, t.samples, unit_, t.torques);
      variant.timings.push_back(std::move(t));
    }
    variants_.push_back(std::move(variant));
  }
}

SweepEvaluator::Choice SweepEvaluator::choice_of(std::size_t index) const {
  // The order: time scale, then payload, then the actuators with joint 1 the slowest to change.
  Choice c;
  std::size_t rest = index;
  c.candidate.resize(candidates_.size());
  for (std::size_t j = candidates_.size(); j-- > 0;) {
    c.candidate[j] = rest % candidates_[j].size();
    rest /= candidates_[j].size();
  }
  c.payload = rest % spec_.payloads.size();
  rest /= spec_.payloads.size();
  c.variant = rest / spec_.time_scales.size();
  c.timing = rest % spec_.time_scales.size();
  return c;
}

DesignResult SweepEvaluator::describe(std::size_t index) const {
  return described(index, choice_of(index));
}

DesignResult SweepEvaluator::described(std::size_t index, const Choice& c) const {
  DesignResult out;
  out.index = index;
  const Variant& variant = variants_[c.variant];
  const Timing& timing = variant.timings[c.timing];
  out.link_factors = variant.factors;
  out.time_scale = timing.scale;
  out.duration = timing.samples.duration;
  out.design_payload_kg = spec_.payloads[c.payload];
  for (std::size_t j = 0; j < candidates_.size(); ++j)
    out.actuators.push_back(spec_.actuators[j][c.candidate[j]]);  // as named, whatever the supply
  return out;
}

DesignResult SweepEvaluator::evaluate(std::size_t index) const {
  const Choice c = choice_of(index);
  DesignResult out = described(index, c);
  const Variant& variant = variants_[c.variant];
  const Timing& timing = variant.timings[c.timing];
  const std::vector<std::size_t>& choice = c.candidate;
  RobotDescription d = variant.robot.description();
  double mass = 0.0, cost = 0.0;
  bool all_masses = true, all_costs = true;
  for (std::size_t j = 0; j < candidates_.size(); ++j) {
    const Actuator& a = candidates_[j][choice[j]];
    d.joints[j].actuator = a;
    d.joints[j].actuator_inline = false;
    if (a.mass)
      mass += *a.mass;
    else
      all_masses = false;
    if (a.cost)
      cost += *a.cost;
    else
      all_costs = false;
  }
  if (all_masses) out.actuator_mass_kg = mass;
  if (all_costs) out.cost = cost;
  const Robot design(d);
  const TorqueLimits limits(design, task_);
  // Where its actuators change its dynamics (their masses on the links, or their rotors), the
  // design is its own payload problem on the shared motion.
  std::optional<PayloadProblem> own;
  if (!shares_) own.emplace(design, task_, timing.samples);
  const PayloadTorques* torques = own ? &own->torques : &timing.torques;
  const double m = out.design_payload_kg;
  // Feasible as payload and size judge the task: its payload within the peak limit, and within
  // the continuous one where the task checks RMS torques (check_rms). An unbounded limit (no
  // checked joint feels the payload, or none has a rating) holds any payload.
  const bool checks_rms = limits.checks_rms();
  bool peak_ok = false, continuous_ok = !checks_rms;
  try {
    const PayloadLimit peak = exact_peak_limit(*torques, timing.samples, limits);
    peak_ok = peak.payload_kg >= m;
    if (std::isfinite(peak.payload_kg))
      out.payload_kg = peak.payload_kg;
    else
      out.reason = peak.reason;
  } catch (const NoAnswerError& e) {
    out.reason = e.what();
  }
  try {
    const PayloadLimit continuous = exact_continuous_limit(*torques, timing.samples, limits);
    if (checks_rms) continuous_ok = continuous.payload_kg >= m;
    if (std::isfinite(continuous.payload_kg))
      out.continuous_payload_kg = continuous.payload_kg;
    else if (out.reason.empty())
      out.reason = continuous.reason;
  } catch (const NoAnswerError& e) {
    if (out.reason.empty()) out.reason = e.what();
  }
  out.feasible = peak_ok && continuous_ok;
  // Every infeasible design says why.
  if (!out.feasible && out.payload_kg && !peak_ok)
    out.reason = "the payload of " + fixed(m, 4) + " kg is beyond the peak limit of " +
                 fixed(*out.payload_kg, 4) + " kg";
  else if (!out.feasible && out.continuous_payload_kg && !continuous_ok)
    out.reason = "the payload of " + fixed(m, 4) + " kg is beyond the continuous limit of " +
                 fixed(*out.continuous_payload_kg, 4) + " kg (the task checks RMS torques)";
  const Eigen::MatrixXd u = torque_utilization(*torques, timing.samples, limits, m);
  for (Eigen::Index j = 0; j < u.rows(); ++j) out.utilization.push_back(u.row(j).maxCoeff());
  // Servos of several voltages on one arm (each at its own, there being no supply): a bus no
  // arm has, whatever the limits say.
  const auto mixes = [&] {
    for (std::size_t j = 1; j < choice.size(); ++j)
      if (!same_voltage(described_[j][choice[j]], described_[0][choice[0]])) return true;
    return false;
  };
  if (!spec_.allow_mixed_voltages && !described_.empty() && !described_.front().empty() &&
      mixes()) {
    std::vector<double> on_bus;
    for (std::size_t j = 0; j < choice.size(); ++j) {
      const double v = described_[j][choice[j]];
      if (std::none_of(on_bus.begin(), on_bus.end(), [&](double w) { return same_voltage(v, w); }))
        on_bus.push_back(v);
    }
    {
      std::sort(on_bus.begin(), on_bus.end());
      std::string list;
      for (const double v : on_bus) list += (list.empty() ? "" : ", ") + fixed(v, 2) + " V";
      out.feasible = false;
      out.reason = "its servos are described at " + list +
                   ": one bus feeds an arm's servos (the spec's \"allow_mixed_voltages\" sweeps "
                   "such designs)";
    }
  }
  return out;
}

std::vector<std::size_t> SweepEvaluator::axis_sizes() const {
  std::vector<std::size_t> sizes;
  for (const LinkAxis& l : spec_.links) sizes.push_back(l.factors.size());
  sizes.push_back(spec_.time_scales.size());
  sizes.push_back(spec_.payloads.size());
  for (const auto& c : candidates_) sizes.push_back(c.size());
  return sizes;
}

std::size_t SweepEvaluator::index_of(const std::vector<std::size_t>& positions) const {
  std::size_t index = 0;
  const std::vector<std::size_t> sizes = axis_sizes();
  for (std::size_t a = 0; a < sizes.size(); ++a) index = index * sizes[a] + positions[a];
  return index;
}

std::vector<std::size_t> latin_hypercube_designs(const SweepEvaluator& sweep, std::size_t budget,
                                                 unsigned seed) {
  // A budget of the design count or more samples every design (and takes no memory by it).
  std::vector<std::size_t> out;
  if (budget >= sweep.count()) {
    for (std::size_t i = 0; i < sweep.count(); ++i) out.push_back(i);
    return out;
  }
  const std::vector<std::size_t> sizes = sweep.axis_sizes();
  std::mt19937_64 rng(seed);
  // One permutation of the strata per axis (Fisher-Yates with the generator's raw output, so the
  // list is the same on every standard library).
  std::vector<std::vector<std::size_t>> strata(sizes.size());
  for (auto& p : strata) {
    p.resize(budget);
    for (std::size_t i = 0; i < budget; ++i) p[i] = i;
    for (std::size_t i = budget; i-- > 1;) std::swap(p[i], p[rng() % (i + 1)]);
  }
  std::vector<std::size_t> positions(sizes.size());
  for (std::size_t i = 0; i < budget; ++i) {
    for (std::size_t a = 0; a < sizes.size(); ++a)
      positions[a] = (2 * strata[a][i] + 1) * sizes[a] / (2 * budget);  // the stratum's middle
    out.push_back(sweep.index_of(positions));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::size_t> pareto_front(const std::vector<std::vector<double>>& points) {
  const auto valid = [](const std::vector<double>& p) {
    for (const double v : p)
      if (std::isnan(v)) return false;
    return true;
  };
  // a dominates b: at least as good in every objective, better in one.
  const auto dominates = [](const std::vector<double>& a, const std::vector<double>& b) {
    bool better = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < b[i]) return false;
      better = better || a[i] > b[i];
    }
    return better;
  };
  // Sorted by the first objective, best first, a point can only be dominated by one before it
  // or tied with it; the front so far is all it has to be compared with.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (valid(points[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return points[a] > points[b];  // lexicographic, best first
  });
  std::vector<std::size_t> front;
  for (const std::size_t i : order) {
    bool dominated = false;
    for (const std::size_t f : front)
      if (dominates(points[f], points[i])) {
        dominated = true;
        break;
      }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end());
  return front;
}

}  // namespace armcap
