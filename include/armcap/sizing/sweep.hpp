#pragma once
// Design sweeps: every combination of a sweep's axes (candidate actuators per joint, time scales
// of the task, payload masses), each design evaluated with the engine every command uses — the
// exact peak and continuous payload limits, the actuators' mass and cost, each joint's
// utilization — in a fixed order, so shards and threads can split the work and agree.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "armcap/capacity/payload_exact.hpp"
#include "armcap/model/actuator.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/model/sweep.hpp"
#include "armcap/model/task.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// One design's answers. Optional numbers are absent where there is no finite answer (`reason`
/// says why) or, for mass and cost, where a candidate's datasheet gives none.
struct DesignResult {
  std::size_t index = 0;
  std::vector<std::string> actuators;  // per joint
  std::vector<double> link_factors;    // per link axis of the spec
  double time_scale = 1.0;
  double duration = 0.0;                        // s, the task's motion at that time scale
  double design_payload_kg = 0.0;               // the payload this design is to carry
  std::optional<double> payload_kg;             // the exact peak limit for its actuators and timing
  std::optional<double> continuous_payload_kg;  // RMS over the cycle against the ratings
  std::optional<double> actuator_mass_kg, cost;
  bool feasible = false;            // the design payload within both limits
  std::vector<double> utilization;  // per joint at the design payload: peak |τ| / limit
  std::string reason;
};

class SweepEvaluator {
 public:
  /// Checks the axes against the robot (one candidate list per joint, link axes naming its
  /// joints) and the catalog (every name in it), naming the sweep file and JSON Pointer; samples
  /// the task at every time scale of every combination of link factors and, where the designs'
  /// dynamics do not depend on their actuators (link masses include them, no rotor inertia),
  /// the unloaded and unit-payload torques once for each.
  SweepEvaluator(const SweepSpec& spec, const Robot& robot, const Task& task,
                 const ActuatorCatalog& catalog);

  std::size_t count() const { return count_; }
  /// What is legal but doubtful in the sweep (designs that mix voltages, where the spec allows
  /// them), each naming the sweep file and pointer.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Design `index`'s answers; thread-safe.
  DesignResult evaluate(std::size_t index) const;
  /// Design `index` as its axes set it, nothing evaluated: its index, actuators, link factors,
  /// time scale, duration and design payload (what a resumed output's lines are checked by).
  DesignResult describe(std::size_t index) const;
  /// Whether the designs share their torques (the fast path).
  bool shares_torques() const { return shares_; }
  /// The axes' sizes in the designs' order: the link axes, time scales, payloads, then each
  /// joint's candidates.
  std::vector<std::size_t> axis_sizes() const;
  /// The index of the design with the given position on every axis (axis_sizes' order).
  std::size_t index_of(const std::vector<std::size_t>& positions) const;

 private:
  struct Timing {
    double scale;
    TrajectorySamples samples;
    PayloadTorques torques;  // when shared
  };
  /// The robot with one combination of link factors, and its task at every time scale.
  struct Variant {
    Robot robot;
    std::vector<double> factors;
    std::vector<Timing> timings;
  };
  SweepSpec spec_;
  Task task_;
  std::vector<int> link_joints_;                   // per link axis
  std::vector<std::vector<Actuator>> candidates_;  // per joint
  /// Each candidate's voltage as its catalog entry describes it, where there is no supply (which
  /// would take them all at its own): a design may not mix them unless the spec allows it.
  std::vector<std::vector<double>> described_;
  std::vector<Variant> variants_;
  Payload unit_;
  /// The design's choice of candidate per joint, its payload's and its variant's and timing's
  /// places on their axes.
  struct Choice {
    std::vector<std::size_t> candidate;
    std::size_t payload, variant, timing;
  };
  Choice choice_of(std::size_t index) const;
  DesignResult described(std::size_t index, const Choice& c) const;
  std::size_t count_ = 0, combinations_ = 1;
  bool shares_ = false;
  std::vector<std::string> warnings_;
};

/// `budget` designs spread over the space by a Latin hypercube over its axes (each axis cut into
/// `budget` strata, one sample in each, the strata paired at random from a fixed seed), as sorted
/// distinct indices: fewer than `budget` where strata of a small axis share a value; every index
/// when `budget` is the design count or more. Every
/// process computes the same list, so shards of a sampled sweep still hold every design once.
std::vector<std::size_t> latin_hypercube_designs(const SweepEvaluator& sweep, std::size_t budget,
                                                 unsigned seed = 20261216u);

/// The non-dominated points: those no other point matches or beats in every objective and beats
/// in one (each objective to be maximized; negate one to minimize it). Points with a NaN are
/// never on the front. Returns their positions, in order.
std::vector<std::size_t> pareto_front(const std::vector<std::vector<double>>& points);

}  // namespace armcap
