// BAM's balance solved piece by piece. Along a line x ↦ (τm(x), τe(x)) through the torque
// plane the residual r(x) = τm − A − s·F(τm, τe), A = τj + d·q̇, is a polynomial of degree at
// most two between the budget's switches (budget_switches), so its first sign change is a root
// of one of a handful of polynomials. The motor torque is the first zero of r along τm
// (r increases with τm wherever the budget grows more slowly than the torque, as BAM's fitted
// shares, at most 0.5, make it); the payload at a motor limit is the first zero along m with τm
// held at the limit.

#include "armcap/dynamics/gearbox_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/detail.hpp"

namespace armcap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// τm, τe and A as affine functions of the line's parameter x; s and c are the balance's sign and
// Stribeck coefficient.
struct BalanceLine {
  double tm0 = 0.0, tm1 = 0.0, te0 = 0.0, te1 = 0.0, a0 = 0.0, a1 = 0.0;
  double s = 1.0, c = 0.0;
};

struct Quadratic {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
  double at(double x) const { return c0 + x * (c1 + x * c2); }
};

// r on the budget piece that holds at x_rep, times `sense`.
Quadratic residual_piece(const GearboxFriction& f, const BalanceLine& l, double x_rep,
                         double sense) {
  const LocalBudget b = budget_piece(f, l.c, l.tm0 + l.tm1 * x_rep, l.te0 + l.te1 * x_rep);
  Quadratic r;
  r.c0 = l.tm0 - l.a0 - l.s * b.at(l.tm0, l.te0);
  r.c1 = l.tm1 - l.a1 -
         l.s * (b.km * l.tm1 + b.ke * l.te1 + 2.0 * (b.qm * l.tm0 * l.tm1 + b.qe * l.te0 * l.te1));
  r.c2 = -l.s * (b.qm * l.tm1 * l.tm1 + b.qe * l.te1 * l.te1);
  return {sense * r.c0, sense * r.c1, sense * r.c2};
}

// The smallest y > 0 where p(l + y) = 0, p(l) < 0; inf when none.
double first_root_after(const Quadratic& p, double l) {
  const double d0 = p.at(l), d1 = p.c1 + 2.0 * p.c2 * l, d2 = p.c2;
  if (d2 == 0.0) return d1 > 0.0 ? -d0 / d1 : kInf;
  const double disc = d1 * d1 - 4.0 * d2 * d0;
  if (disc < 0.0) return kInf;
  // Both roots without cancellation (Numerical Recipes §5.6).
  const double q = -0.5 * (d1 + std::copysign(std::sqrt(disc), d1));
  double best = kInf;
  for (const double y : {q / d2, q != 0.0 ? d0 / q : kInf})
    if (y > 0.0 && y < best) best = y;
  return best;
}

// The smallest x ≥ x0 with sense·r(x) ≥ 0 along the line; inf when none. The piece holding
// `guess` is tried first: where r rises through zero once (BAM's fitted budgets), r < 0 at the
// piece's start and a zero inside it is the first one. Otherwise the pieces are walked from x0.
double first_crossing(const GearboxFriction& f, const BalanceLine& l, double x0, double sense,
                      double guess) {
  const BudgetSwitches switches = budget_switches(f);
  std::array<double, 6> at{};
  int n = 0;
  double before = x0, after = kInf;  // the switches around the guess
  for (int i = 0; i < switches.count; ++i) {
    const BudgetSwitch& w = switches.lines[static_cast<std::size_t>(i)];
    const double u0 = w.motor * l.tm0 + w.external * l.te0;
    const double u1 = w.motor * l.tm1 + w.external * l.te1;
    if (u1 == 0.0) continue;
    const double x = -u0 / u1;
    if (!(x > x0)) continue;
    at[static_cast<std::size_t>(n++)] = x;
    if (x <= guess) before = std::max(before, x);
    if (x > guess) after = std::min(after, x);
  }
  if (guess >= x0 && guess < kInf) {
    const Quadratic p = residual_piece(f, l, guess, sense);
    if (p.at(before) < 0.0) {
      const double y = first_root_after(p, before);
      if (before + y <= after) return before + y;
    }
  }
  std::sort(at.begin(), at.begin() + n);
  double lo = x0;
  for (int i = 0; i <= n; ++i) {
    const double hi = i < n ? at[static_cast<std::size_t>(i)] : kInf;
    if (hi <= lo) continue;
    const double rep = i < n ? 0.5 * (lo + hi) : lo + 1.0 + std::abs(lo);
    const Quadratic p = residual_piece(f, l, rep, sense);
    if (p.at(lo) >= 0.0) return lo;
    const double y = first_root_after(p, lo);
    if (lo + y <= hi) return lo + y;
    lo = hi;
  }
  return kInf;
}

double sign_of(double v) {
  return (v > 0.0) - (v < 0.0);
}

}  // namespace

GearboxMotion gearbox_motion(const GearboxFriction& f, double armature_torque, double speed,
                             double acceleration) {
  return {speed, acceleration, armature_torque, f.stribeck_coefficient(speed)};
}

MotorTorque motor_torque(const GearboxFriction& f, const GearboxMotion& motion,
                         double joint_torque) {
  const double speed = motion.speed, c = motion.stribeck;
  const double te = motion.armature_torque - joint_torque;
  double s = sign_of(speed != 0.0 ? speed : motion.acceleration);
  if (s == 0.0) {
    // At rest: friction alone holds what its budget covers with the motor off; beyond that the
    // motor gives the rest, and the friction pushes with it (the balance of a load about to
    // backdrive the servo: s opposite to the joint torque).
    if (std::abs(joint_torque) <= f.budget(0.0, te, c)) return {0.0, -joint_torque, 0.0};
    s = -sign_of(joint_torque);
  }
  const double a = joint_torque + f.friction_viscous * speed;
  MotorTorque m;
  if (!f.load_dependent()) {
    // m1, m2: the budget depends on neither torque, and the balance is explicit.
    m.torque = joint_torque + (f.friction_viscous * speed + s * f.budget(0.0, 0.0, c));
    m.friction = m.torque - joint_torque;
    return m;
  }
  // Solved for s = +1: the budget is even in (τm, τe), so s = −1 is the mirror image. r ≤ −F < 0
  // at τm = A, so the zero lies above it.
  BalanceLine line;
  line.tm1 = 1.0;
  line.te0 = s * te;
  line.a0 = s * a;
  line.c = c;
  // The first guess: A plus the budget there, which the load's shares raise a little more.
  m.torque = s * first_crossing(f, line, s * a, 1.0, s * a + f.budget(s * a, s * te, c));
  m.friction = m.torque - joint_torque;
  if (!std::isfinite(m.torque)) return m;
  const LocalBudget b = budget_piece(f, c, m.torque, te);
  m.slope = (1.0 - s * (b.ke + 2.0 * b.qe * te)) / (1.0 - s * (b.km + 2.0 * b.qm * m.torque));
  return m;
}

double payload_at_motor_limit(const GearboxFriction& f, const GearboxMotion& motion, double t0,
                              double t1, double limit) {
  const double moving = sign_of(motion.speed != 0.0 ? motion.speed : motion.acceleration);
  BalanceLine line;
  line.te0 = motion.armature_torque - t0;
  line.te1 = -t1;
  line.a0 = t0 + f.friction_viscous * motion.speed;
  line.a1 = t1;
  line.c = motion.stribeck;
  // τm rises with the joint torque, so only the limit on the side the payload pushes it to can
  // be reached: +limit where r(+limit) falls to zero, −limit where r(−limit) rises to it. At rest
  // the load is about to backdrive the servo: s opposite to τm. The first guess: the payload at
  // the limit without friction.
  const double side = t1 > 0.0 ? 1.0 : -1.0;
  line.tm0 = side * limit;
  line.s = moving != 0.0 ? moving : -side;
  return first_crossing(f, line, 0.0, -side, std::max(0.0, (side * limit - t0) / t1));
}

JointVector motor_torques(const DynamicsModel& model, const JointVector& qd, const JointVector& qdd,
                          const JointVector& joint_torque) {
  const detail::DynamicsConstants& k = detail::constants(model);
  if (!k.has_gearbox_friction) return joint_torque;
  JointVector tau = joint_torque;
  for (int j = 0; j < k.dof(); ++j) {
    const auto& f = k.gearbox[static_cast<std::size_t>(j)];
    if (!f) continue;
    const double armature = k.body(j).reflected_inertia * qdd(j);
    tau(j) = motor_torque(*f, gearbox_motion(*f, armature, qd(j), qdd(j)), joint_torque(j)).torque;
  }
  return tau;
}

}  // namespace armcap
