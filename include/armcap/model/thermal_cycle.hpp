#pragma once
// The two-node network (thermal_network.hpp) driven by a servo's losses over one cycle of a
// repeated task, solved exactly. Over a stretch of constant heat the network is a linear ODE in
// the rise over ambient θ = (T_w − T_a, T_h − T_a): θ' = A·θ + b, the copper's rising resistance
// in A, so each stretch is an affine map θ ↦ Φ·θ + Γ·b with Φ = e^{A·h}, Γ = ∫₀ʰ e^{A·s} ds, in
// closed form from A's two real eigenvalues. A cycle is their composition, θ ↦ M·θ + c, and n
// cycles from cold are that map's n-th power (by squaring): any number of cycles costs the same.
//
// The network is cooperative (heat flows from the hotter node to the colder one: A's
// off-diagonal terms are positive) and its heat is never negative, so from cold every cycle
// starts warmer than the one before and is warmer at every instant. The hottest cycle of a run
// is its last, the temperatures approach the periodic steady state from below, and the first
// cycle to reach a limit is found by bisection on the cycle count.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "armcap/model/electrical.hpp"
#include "armcap/model/thermal_network.hpp"

namespace armcap {

/// One stretch of the cycle over which the heat is taken constant.
struct HeatInterval {
  double duration = 0.0;     // s
  double copper_loss = 0.0;  // W, I_m²·R at 25 °C; the copper's coefficient raises it with T_w
  double other_loss = 0.0;   // W that does not scale with the copper's temperature
};

/// The heat of a servo of motor `motor` over one cycle: a stretch per interval between the
/// instants `t` (s) of the motion, each the mean of its ends' copper loss I_m²·R (`current`, the
/// motor's, A) and no-load loss k_e·I₀·|q̇| (`speed`, rad/s), and the rest of `rest` seconds
/// holding at `hold_current` (A).
std::vector<HeatInterval> cycle_heat(const ElectricalModel& motor, const Eigen::VectorXd& t,
                                     const Eigen::VectorXd& speed, const Eigen::VectorXd& current,
                                     double rest, double hold_current);

/// The affine map of one stretch: θ(h) = phi·θ(0) + gamma.
struct AffineStep {
  Eigen::Matrix2d phi;
  Eigen::Vector2d gamma;
  /// This map after `first`: θ ↦ phi·(first.phi·θ + first.gamma) + gamma.
  AffineStep after(const AffineStep& first) const;
};

/// The exact step of the network over `h` seconds of heat `heat` (its duration ignored) at
/// ambient `ambient` (°C).
AffineStep thermal_step(const ThermalNetwork& network, double ambient, const HeatInterval& heat,
                        double h);

class ThermalCycle {
 public:
  /// The cycle of `heat`'s stretches in order; ambient in °C.
  ThermalCycle(const ThermalNetwork& network, double ambient, std::vector<HeatInterval> heat);

  double period() const { return period_; }
  double ambient() const { return ambient_; }
  /// The rise over ambient (winding, housing; K) at the start of cycle n from cold (n = 0: 0).
  Eigen::Vector2d start_of_cycle(long long n) const;
  /// The rise `t` seconds into a cycle that started at rise `start` (K).
  Eigen::Vector2d rise_at(const Eigen::Vector2d& start, double t) const;
  /// The winding's highest temperature (°C) at the cycle's stretch ends, the start included,
  /// from rise `start`, over the first `until` seconds of the cycle.
  double winding_peak(const Eigen::Vector2d& start, double until) const;
  double winding_peak(const Eigen::Vector2d& start) const { return winding_peak(start, period_); }
  /// The rise at the start of the periodic steady state; nullopt when there is none: the
  /// copper's resistance rises faster than the network cools it (thermal runaway).
  std::optional<Eigen::Vector2d> periodic_start() const;
  /// The winding's highest temperature in the periodic steady state (°C); +∞ in a runaway.
  double steady_state_peak() const;
  /// The time from cold until the winding first reaches `limit` (°C), solved within its stretch;
  /// nullopt when it never does.
  std::optional<double> time_to_reach(double limit) const;

 private:
  /// The rise at the end of stretch k of a cycle that started at `start`.
  Eigen::Vector2d after_stretch(const Eigen::Vector2d& start, std::size_t k) const;
  /// The rise `t` seconds into stretch k, from `before` at its start.
  Eigen::Vector2d into_stretch(std::size_t k, const Eigen::Vector2d& before, double t) const;

  ThermalNetwork network_;
  double ambient_;
  std::vector<HeatInterval> heat_;
  std::vector<AffineStep> from_start_;  // the cycle's start to each stretch's end
  std::vector<double> ends_;            // each stretch's end, s from the cycle's start
  double period_ = 0.0;
  AffineStep cycle_;  // the whole cycle
};

/// How much of its limit a winding uses when a cycle repeats without end: the rise of its
/// periodic steady state's peak (`steady_state_peak`, °C) over the air at `ambient`, against the
/// rise its limit allows; +∞ in a runaway or where the air is at the limit already. Every
/// command that judges a servo by its heat judges it by this.
double heat_utilization(const ThermalNetwork& network, double ambient, double steady_state_peak);

/// The winding's periodic steady-state peak (°C; +∞ in a runaway) of a servo repeating a motion
/// without end: its torques `torque` (N·m) at the instants `t` turning at `speed`, then `rest`
/// seconds holding `hold` (N·m), every torque times `factor` (the continuous safety factor). How
/// every command that judges a servo by its heat over a cycle heats it.
double repeated_cycle_peak(const ThermalNetwork& network, double ambient,
                           const ElectricalModel& motor, const Eigen::VectorXd& t,
                           const Eigen::VectorXd& speed, const Eigen::VectorXd& torque, double rest,
                           double hold, double factor);

}  // namespace armcap
