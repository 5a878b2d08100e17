#pragma once
// A servo's gearbox friction as Rhoban's BAM identifies it (Duclusaud, Passault et al., "Better
// Actuator Models", ICRA 2025; github.com/Rhoban/bam, bam/model.py): a friction budget that may
// grow with the torques the gears carry, from the motor and from the load, and differently for
// each, plus a viscous term. Six models, m1 (Coulomb) to m6 (Stribeck, load-dependent,
// directional, quadratic); every parameter BAM's m6 lacks is zero here.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace armcap {

struct GearboxFriction {
  int model = 1;  // BAM's m1 ... m6
  // N·m: always there, and added near rest (weighted by the Stribeck coefficient).
  double friction_base = 0.0, friction_stribeck = 0.0;
  // m3, m4: a share of |τe − τm| (and its Stribeck share).
  double load_friction_base = 0.0, load_friction_stribeck = 0.0;
  // m5, m6: |τe·external − τm·motor| (and the Stribeck pair).
  double load_friction_motor = 0.0, load_friction_external = 0.0;
  double load_friction_motor_stribeck = 0.0, load_friction_external_stribeck = 0.0;
  // m6, 1/(N·m): near rest, τe² when the motor drives, τm² when the load does.
  double load_friction_motor_quad = 0.0, load_friction_external_quad = 0.0;
  double dtheta_stribeck = 1.0;   // rad/s, the Stribeck speed
  double alpha = 1.0;             // the Stribeck curvature
  double friction_viscous = 0.0;  // N·m·s/rad: BAM's `damping`, d·|q̇| beside the budget
  std::string source;             // the BAM file (or the inline entry) it came from

  bool stribeck() const { return model >= 2 && model != 3; }
  bool load_dependent() const { return model >= 3; }
  bool directional() const { return model >= 5; }
  bool quadratic() const { return model == 6; }

  /// BAM's Stribeck coefficient exp(−|q̇ / dtheta_stribeck|^alpha): 1 at rest, 0 fast; 0 for the
  /// models without a Stribeck term. Computed as BAM computes it (a pow), so a replay is BAM's.
  double stribeck_coefficient(double speed) const {
    return stribeck() ? std::exp(-std::pow(std::abs(speed / dtheta_stribeck), alpha)) : 0.0;
  }
  /// The coefficient's three steps, which a batch of speeds takes one at a time over all of them
  /// (so that many speeds' libm calls run at once; equal to it within rounding): ln x with x = |q̇ /
  /// dtheta_stribeck|, x^alpha as e^(alpha·ln x) (a log and an exp, which take less time than pow),
  /// and e^−(x^alpha).
  double stribeck_log(double speed) const { return std::log(std::abs(speed / dtheta_stribeck)); }
  double stribeck_power(double log) const { return std::exp(alpha * log); }
  static double stribeck_of_power(double power) { return std::exp(-power); }
  /// BAM's friction budget (compute_frictions' `frictionloss`, N·m) with motor torque τm,
  /// external torque τe and Stribeck coefficient c, term by term in BAM's order (a replay is
  /// BAM's to the rounding; budget_piece gives the same budget as a polynomial for the solvers).
  double budget(double motor_torque, double external_torque, double stribeck) const;
  /// The budget's part that depends on neither torque, on every piece: friction_base, and
  /// friction_stribeck weighted by the Stribeck coefficient.
  double fixed_budget(double stribeck) const {
    return friction_base + stribeck * friction_stribeck;
  }
};

/// The budget on the part of the (τm, τe) plane where every absolute value and every switch of
/// BAM's budget keeps its side: k0 + km·τm + ke·τe + qm·τm² + qe·τe².
struct LocalBudget {
  double k0 = 0.0, km = 0.0, ke = 0.0, qm = 0.0, qe = 0.0;
  double at(double tm, double te) const {
    return k0 + km * tm + ke * te + qm * tm * tm + qe * te * te;
  }
};
/// Which piece of the budget holds, whatever the Stribeck coefficient: the side of each absolute
/// value's argument (BAM's |external·τe − motor·τm|, and its Stribeck twin), and which of m6's
/// squares is on. A solve near another starts on the other's sides, at its own coefficient.
struct BudgetSides {
  bool first = true, second = true;  // each argument ≥ 0
  int square = 0;                    // m6: 0 none, 1 the external torque's, 2 the motor's
  bool operator==(const BudgetSides& o) const {
    return first == o.first && second == o.second && square == o.square;
  }
};
/// The sides at (τm, τe). Here, not in a source file, because the balance solvers call it several
/// times per sample.
inline BudgetSides budget_sides(const GearboxFriction& f, double tm, double te) {
  BudgetSides sides;
  if (!f.load_dependent()) return sides;
  if (!f.directional()) {
    sides.first = te - tm >= 0.0;
    return sides;
  }
  sides.first = f.load_friction_external * te - f.load_friction_motor * tm >= 0.0;
  sides.second =
      f.load_friction_external_stribeck * te - f.load_friction_motor_stribeck * tm >= 0.0;
  if (f.quadratic()) {
    // Only when the torques oppose (np.sign differs, zero counting as its own sign): the
    // external torque squared while the motor's is the larger, the motor's while the load's is.
    const bool oppose = (tm > 0.0) - (tm < 0.0) != (te > 0.0) - (te < 0.0);
    if (oppose && std::abs(te) < std::abs(tm)) sides.square = 1;
    if (oppose && std::abs(te) > std::abs(tm)) sides.square = 2;
  }
  return sides;
}
/// The piece of `f`'s budget (Stribeck coefficient c) on those sides.
inline LocalBudget budget_piece(const GearboxFriction& f, double c, const BudgetSides& sides) {
  LocalBudget b;
  b.k0 = f.fixed_budget(c);
  // w·|external·τe − motor·τm| on the given side.
  const auto add_absolute = [&](bool positive, double w, double external, double motor) {
    const double side = positive ? w : -w;
    b.ke += side * external;
    b.km -= side * motor;
  };
  if (!f.load_dependent()) return b;
  if (!f.directional()) {
    // BAM: (load_friction_base + c·load_friction_stribeck)·|τe − τm|
    add_absolute(sides.first, f.load_friction_base + c * f.load_friction_stribeck, 1.0, 1.0);
    return b;
  }
  add_absolute(sides.first, 1.0, f.load_friction_external, f.load_friction_motor);
  add_absolute(sides.second, c, f.load_friction_external_stribeck, f.load_friction_motor_stribeck);
  if (sides.square == 1) b.qe = c * f.load_friction_external_quad;
  if (sides.square == 2) b.qm = c * f.load_friction_motor_quad;
  return b;
}
/// The piece that holds at (τm, τe).
inline LocalBudget budget_piece(const GearboxFriction& f, double c, double tm, double te) {
  return budget_piece(f, c, budget_sides(f, tm, te));
}

/// The lines motor·τm + external·τe = 0 across which the budget changes piece: at most six
/// (the absolute values' arguments, and m6's switches τe = 0, τm = 0, τe = ±τm).
struct BudgetSwitch {
  double motor = 0.0, external = 0.0;
};
struct BudgetSwitches {
  std::array<BudgetSwitch, 6> lines;
  int count = 0;
};
BudgetSwitches budget_switches(const GearboxFriction& f);

/// A bound on the budget at Stribeck coefficient c, whatever the torques:
/// F ≤ fixed + per_motor·|τm| + per_external·|τe| + square·min(τm², τe²).
struct BudgetBound {
  double fixed = 0.0, per_motor = 0.0, per_external = 0.0, square = 0.0;
};
/// Here, not in a source file, as budget_sides: the payload limits bound every sample with it.
inline BudgetBound budget_bound(const GearboxFriction& f, double c) {
  BudgetBound b;
  b.fixed = f.fixed_budget(c);
  if (!f.load_dependent()) return b;
  if (!f.directional()) {
    // w·|τe − τm| ≤ w·|τe| + w·|τm|
    b.per_motor = b.per_external = f.load_friction_base + c * f.load_friction_stribeck;
    return b;
  }
  b.per_motor = f.load_friction_motor + c * f.load_friction_motor_stribeck;
  b.per_external = f.load_friction_external + c * f.load_friction_external_stribeck;
  // A square only where the torques oppose: τe² while |τe| < |τm|, else τm².
  if (f.quadratic())
    b.square = c * std::max(f.load_friction_motor_quad, f.load_friction_external_quad);
  return b;
}

}  // namespace armcap
