// BAM's balance solved piece by piece. With the joint torque τj = a − τe (a the armature's
// torque), BAM's balance reads τm + τe − s·F(τm, τe) = a + d·q̇: symmetric in the two torques but
// for the budget's parameters. Both questions asked of it hold one torque and move the other: the
// motor torque moves τm with τe held, the payload at a motor limit moves τe (through τj) with τm
// held at the limit. Along such a line the residual is a polynomial of degree at most two between
// the budget's switches (budget_switches), so its first zero is a root of one of a handful of
// polynomials. It is found two ways: Newton's method on the pieces with a proof that nothing
// crosses earlier (proved_crossing, nearly always), else by walking the pieces in order
// (walked_crossing).

#include "armcap/dynamics/gearbox_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/detail.hpp"

namespace armcap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Quadratic {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;
  double at(double x) const { return c0 + x * (c1 + x * c2); }
};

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

// One torque u moving (τm, or τe), the other h held, both seen from the side where u increases
// and, for the motor torque, s = +1 (the budget is even in (τm, τe)): the first u ≥ u0 where
// ρ(u) = u − B − sp·F(u, h) reaches zero.
struct HeldLine {
  bool motor_moves = true;
  double h = 0.0, B = 0.0, sp = 1.0, c = 0.0;
};

BudgetSides sides_along(const GearboxFriction& f, const HeldLine& l, double u) {
  return l.motor_moves ? budget_sides(f, u, l.h) : budget_sides(f, l.h, u);
}

LocalBudget piece_along(const GearboxFriction& f, const HeldLine& l, double u) {
  return budget_piece(f, l.c, sides_along(f, l, u));
}

// ρ on budget piece b, as a polynomial in u.
Quadratic residual_along(const LocalBudget& b, const HeldLine& l) {
  const double ku = l.motor_moves ? b.km : b.ke, kh = l.motor_moves ? b.ke : b.km;
  const double qu = l.motor_moves ? b.qm : b.qe, qh = l.motor_moves ? b.qe : b.qm;
  return {-(l.B + l.sp * (b.k0 + kh * l.h + qh * l.h * l.h)), 1.0 - l.sp * ku, -l.sp * qu};
}

// The first u ≥ u0 where ρ reaches zero, the pieces walked from u0 in order: on each, ρ is a
// polynomial whose first root after the piece's start is found in closed form. Inf when there is
// none.
double walked_crossing(const GearboxFriction& f, const HeldLine& l, double u0) {
  // The switches motor·τm + external·τe = 0, where u crosses them.
  const BudgetSwitches switches = budget_switches(f);
  std::array<double, 6> at{};
  int n = 0;
  for (int i = 0; i < switches.count; ++i) {
    const BudgetSwitch& w = switches.lines[static_cast<std::size_t>(i)];
    const double on_u = l.motor_moves ? w.motor : w.external,
                 on_h = l.motor_moves ? w.external : w.motor;
    if (on_u == 0.0) continue;
    const double u = -on_h * l.h / on_u;
    if (u > u0) at[static_cast<std::size_t>(n++)] = u;
  }
  std::sort(at.begin(), at.begin() + n);
  double lo = u0;
  for (int i = 0; i <= n; ++i) {
    const double hi = i < n ? at[static_cast<std::size_t>(i)] : kInf;
    if (hi <= lo) continue;
    const double rep = i < n ? 0.5 * (lo + hi) : lo + 1.0 + std::abs(lo);
    const Quadratic p = residual_along(piece_along(f, l, rep), l);
    if (p.at(lo) >= 0.0) return lo;
    const double y = first_root_after(p, lo);
    if (lo + y <= hi) return lo + y;
    lo = hi;
  }
  return kInf;
}

// Along the line BAM's budget is convex but at one point, u = −h, where m6's squares switch from
// one torque's to the other's and it jumps (the absolute values are convex; each square is a
// constant or a parabola reaching zero flat). So ρ is concave (sp = +1) or convex (sp = −1) on
// either side of that point. Where it lies between u0 and a root y (rising there, where ρ is
// concave), y is the first root if both sides are below zero there, and a concave left side
// still rising.
[[gnu::noinline]] bool first_across_this_jump(const GearboxFriction& f, const HeldLine& l) {
  const double jump = -l.h;
  // At the jump |τm| = |τe| = |h| with the torques opposed, so BAM's absolute values there are
  // the magnitudes of −(external + motor)·τm and its Stribeck twin, whatever the sides, and u's
  // coefficient in each is its derivative on the side its argument takes.
  const double tm = l.motor_moves ? jump : l.h;
  const double first = -(f.load_friction_external + f.load_friction_motor) * tm;
  const double second = -(f.load_friction_external_stribeck + f.load_friction_motor_stribeck) * tm;
  const double side1 = first >= 0.0 ? 1.0 : -1.0, side2 = second >= 0.0 ? 1.0 : -1.0;
  const double ku =
      l.motor_moves
          ? -(side1 * f.load_friction_motor + l.c * side2 * f.load_friction_motor_stribeck)
          : side1 * f.load_friction_external + l.c * side2 * f.load_friction_external_stribeck;
  const double linear = f.fixed_budget(l.c) + side1 * first + l.c * side2 * second;
  // Either side of the jump the smaller torque's square: u's before and h's after where |u|
  // grows through |h| (h < 0), else the reverse.
  const double u_quad = l.motor_moves ? f.load_friction_motor_quad : f.load_friction_external_quad;
  const double h_quad = l.motor_moves ? f.load_friction_external_quad : f.load_friction_motor_quad;
  const bool growing = l.h < 0.0;
  const double base = jump - l.B - l.sp * linear, squared = l.c * l.h * l.h;
  const double before = base - l.sp * squared * (growing ? u_quad : h_quad);
  const double after = base - l.sp * squared * (growing ? h_quad : u_quad);
  const double rise_before = 1.0 - l.sp * ku - (growing ? 2.0 * l.sp * l.c * u_quad * jump : 0.0);
  return before < 0.0 && after < 0.0 && (!(l.sp > 0.0) || rise_before >= 0.0);
}

// Whether a root y of the residual past u0 (rising there, where ρ is concave) is the first: only
// m6's jump can hide one before it (first_across_this_jump, out of line so that the path with no
// jump between stays short).
bool first_across_jump(const GearboxFriction& f, const HeldLine& l, double u0, double y) {
  const double jump = -l.h;
  return !(f.quadratic() && l.h != 0.0 && jump > u0 && jump < y) || first_across_this_jump(f, l);
}

// The first crossing by Newton's method on the pieces from the sides `at` (the root of a piece,
// then of the piece holding that root, until a root lies on its own piece), and the proof that it
// is the first. Convex and below zero at u0, ρ's first zero is the root; concave, a root where ρ
// rises is the first; across m6's jump, first_across_jump. `below_at_u0`: ρ(u0) < 0 is known.
// NaN where the proof fails.
double proved_crossing(const GearboxFriction& f, const HeldLine& l, double u0, BudgetSides at,
                       bool below_at_u0, BudgetSides& sides) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const bool concave = l.sp > 0.0;
  if (!below_at_u0 && !(residual_along(piece_along(f, l, u0), l).at(u0) < 0.0)) return kNaN;
  for (int step = 0; step < 4; ++step) {
    const Quadratic p = residual_along(budget_piece(f, l.c, at), l);
    if (!(p.at(u0) < 0.0)) {
      // A concave piece's extension lies above ρ: start again from u0's own piece.
      const BudgetSides at_u0 = sides_along(f, l, u0);
      if (at_u0 == at) return kNaN;
      at = at_u0;
      continue;
    }
    const double y = u0 + first_root_after(p, u0);
    if (!(y < kInf)) return kNaN;
    const BudgetSides at_y = sides_along(f, l, y);
    if (!(at_y == at)) {
      at = at_y;
      continue;
    }
    if (concave && !(p.c1 + 2.0 * p.c2 * y > 0.0)) return kNaN;
    if (!first_across_jump(f, l, u0, y)) return kNaN;
    sides = at;
    return y;
  }
  return kNaN;
}

// proved_crossing's first step for the motor torque, in closed form: the root of the balance on
// the sides `at` (its smaller root where m6's τm² is in it), where it lies on those sides and the
// proof holds; NaN otherwise (`b`: the piece on those sides). A solve started near its answer
// nearly always ends here, and without the general step's polynomial algebra it costs a fraction
// of it.
double motor_root_on(const GearboxFriction& f, const HeldLine& l, const BudgetSides& at,
                     LocalBudget& b) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  b = budget_piece(f, l.c, at);
  const double r = 1.0 - b.km, e = l.h, A = l.B;
  // x·r − qm·x² = C: the residual ρ = −F < 0 at A (k0 > 0), rising at x (r − 2·qm·x > 0).
  const double C = A + b.k0 + b.ke * e + b.qe * e * e;
  if (!(b.k0 > 0.0 && r > 0.0)) return kNaN;
  double x = C / r;
  if (b.qm != 0.0) {
    const double disc = r * r - 4.0 * b.qm * C;
    if (!(disc > 0.0)) return kNaN;
    x = 2.0 * C / (r + std::sqrt(disc));
  }
  if (!(x > A) || !(sides_along(f, l, x) == at) || !first_across_jump(f, l, A, x)) return kNaN;
  return x;
}

// The motor line's first crossing where no closed-form step from a hint holds: Newton's method
// from the hint's sides (or A's), else the walk. Out of line: the path with a good hint stays
// short.
[[gnu::noinline]] double motor_crossing(const GearboxFriction& f, const HeldLine& l,
                                        const BudgetSides* hint, BudgetSides& sides) {
  const double A = l.B, e = l.h;
  const BudgetSides first = hint ? *hint : budget_sides(f, A, e);
  double x = proved_crossing(f, l, A, first, f.fixed_budget(l.c) > 0.0, sides);
  if (std::isnan(x)) {
    x = walked_crossing(f, l, A);
    if (std::isfinite(x)) sides = budget_sides(f, x, e);
  }
  return x;
}

double sign_of(double v) {
  return (v > 0.0) - (v < 0.0);
}

// The balance's sign s: that of q̇; where q̇ = 0 and q̈ ≠ 0 (arriving or leaving), of the path's
// direction, else of q̈ (the joint starting from rest); 0 at rest (q̇ = q̈ = 0), where the
// friction holds.
double moving_sign(const GearboxMotion& motion) {
  if (motion.speed != 0.0) return sign_of(motion.speed);
  if (motion.acceleration == 0.0) return 0.0;
  return motion.heading != 0.0 ? sign_of(motion.heading) : sign_of(motion.acceleration);
}

// The motor torque at a limit, for a payload pushing the joint torque by t1 per kg: τm rises
// with the joint torque, so only the limit on that side can be reached (+limit where t1 > 0,
// −limit where t1 < 0), and at rest the load is about to backdrive the servo (s opposite to τm).
struct AtLimit {
  double side = 1.0, s = 1.0;
};
AtLimit at_limit(const GearboxMotion& motion, double t1) {
  const double side = t1 > 0.0 ? 1.0 : -1.0, moving = moving_sign(motion);
  return {side, moving != 0.0 ? moving : -side};
}

}  // namespace

GearboxMotion gearbox_motion(const GearboxFriction& f, double armature_torque, double speed,
                             double acceleration) {
  return {speed, acceleration, armature_torque, f.stribeck_coefficient(speed)};
}

double sample_heading(const SampleRow& speed, Eigen::Index k) {
  if (speed(k) != 0.0) return 0.0;
  if (k + 1 < speed.size() && speed(k + 1) != 0.0) return sign_of(speed(k + 1));
  return k > 0 ? sign_of(speed(k - 1)) : 0.0;
}

JointVector sample_headings(const Eigen::MatrixXd& speeds, Eigen::Index k) {
  JointVector heading(speeds.rows());
  for (Eigen::Index j = 0; j < speeds.rows(); ++j) heading(j) = sample_heading(speeds.row(j), k);
  return heading;
}

void gearbox_motions(const GearboxFriction& f, double armature, const SampleRow& speed,
                     const SampleRow& acceleration, std::vector<GearboxMotion>& out) {
  out.resize(static_cast<std::size_t>(speed.size()));
  const bool stribeck = f.stribeck();
  for (Eigen::Index k = 0; k < speed.size(); ++k) {
    GearboxMotion& m = out[static_cast<std::size_t>(k)];
    m.speed = speed(k);
    m.acceleration = acceleration(k);
    m.armature_torque = armature * acceleration(k);
    m.stribeck = stribeck ? f.stribeck_log(speed(k)) : 0.0;
    m.heading = sample_heading(speed, k);
  }
  if (!stribeck) return;
  for (GearboxMotion& m : out) m.stribeck = f.stribeck_power(m.stribeck);
  for (GearboxMotion& m : out) m.stribeck = GearboxFriction::stribeck_of_power(m.stribeck);
}

MotorTorque motor_torque(const GearboxFriction& f, const GearboxMotion& motion, double joint_torque,
                         const MotorTorque* near) {
  const double speed = motion.speed, c = motion.stribeck;
  const double te = motion.armature_torque - joint_torque;
  double s = moving_sign(motion);
  if (s == 0.0) {
    // At rest: friction alone holds what its budget covers with the motor off; beyond that the
    // motor gives the rest, and the friction pushes with it (the balance of a load about to
    // backdrive the servo: s opposite to the joint torque).
    if (std::abs(joint_torque) <= f.budget(0.0, te, c))
      return {0.0, -joint_torque, 0.0, 0.0, 0.0, {}};
    s = -sign_of(joint_torque);
  }
  const double a = joint_torque + f.friction_viscous * speed;
  MotorTorque m;
  if (!f.load_dependent()) {
    // m1, m2: the budget depends on neither torque, and the balance is explicit.
    m.torque = joint_torque + (f.friction_viscous * speed + s * f.fixed_budget(c));
    m.friction = m.torque - joint_torque;
    return m;
  }
  // Seen from s = +1, x = s·τm ≥ A = s·(τj + d·q̇) with e = s·τe held: ρ(x) = x − A − F(x, e),
  // ρ(A) = −F ≤ −k0. Newton's method starts on the sides `near` was solved on (its first step in
  // closed form), or on A's.
  const double A = s * a, e = s * te;
  const HeldLine held{true, e, A, 1.0, c};
  const bool near_fits = near && near->sign == s && std::isfinite(near->torque);
  LocalBudget b;
  BudgetSides sides;  // not m's own: m then stays out of memory where the hint's sides hold
  double x = near_fits ? motor_root_on(f, held, near->sides, b) : kInf;
  if (std::isfinite(x)) {
    sides = near->sides;
  } else {
    x = motor_crossing(f, held, near_fits ? &near->sides : nullptr, sides);
    b = budget_piece(f, c, sides);
  }
  m.sides = sides;
  m.torque = s * x;
  m.friction = m.torque - joint_torque;
  m.sign = s;
  if (!std::isfinite(m.torque)) return m;
  // On the piece, by implicit differentiation of x = A + F(x, e) with dA/dτj = s, de/dτj = −s.
  const double rise = 1.0 - (b.km + 2.0 * b.qm * x);
  m.slope = (1.0 - (b.ke + 2.0 * b.qe * e)) / rise;
  m.curvature = s * 2.0 * (b.qm * m.slope * m.slope + b.qe) / rise;
  return m;
}

double payload_at_motor_limit(const GearboxFriction& f, const GearboxMotion& motion, double t0,
                              double t1, double limit) {
  const auto [side, s] = at_limit(motion, t1);
  const double a = motion.armature_torque, viscous = f.friction_viscous * motion.speed;
  // τe = a − t0 − m·t1 moves against the side; seen from σ = −side, u = σ·τe increases with m by
  // |t1|, h = σ·side·limit = −limit, and τm = side·limit is reached where
  // u − σ·(a + d·q̇ − side·limit) − σ·s·F(u, h) rises to zero.
  const double sigma = -side, u0 = sigma * (a - t0);
  const HeldLine held{false, -limit, sigma * (a + viscous - side * limit), sigma * s,
                      motion.stribeck};
  // Newton's method starts at the payload at the limit without friction.
  const double guess = std::max(0.0, (side * limit - t0) / t1);
  BudgetSides sides;
  const double u =
      proved_crossing(f, held, u0, sides_along(f, held, u0 + guess * std::abs(t1)), false, sides);
  double kg = (u - u0) / std::abs(t1);
  if (std::isnan(u)) kg = (walked_crossing(f, held, u0) - u0) / std::abs(t1);
  if (!f.quadratic() || !std::isfinite(kg)) return kg;
  // Where m6's budget jumps up (|τm| = |τe|) between the motor line's start and the limit, the
  // balance can hold at the limit while its first root, the motor torque, is still below it:
  // the motor torque then jumps past the limit at a larger payload, found by bisection on the
  // motor torque itself.
  const double tj = t0 + kg * t1, jump = -s * (a - tj), start = s * (tj + viscous);
  if (!(jump > std::min(start, s * side * limit) && jump < std::max(start, s * side * limit)))
    return kg;
  // The balance at the limit as the motor torque's hint: its sides are those of the answer
  // wherever the motor torque does reach the limit there, the usual case.
  MotorTorque at_kg;
  at_kg.torque = side * limit;
  at_kg.sign = s;
  at_kg.sides = budget_sides(f, s * side * limit, s * (a - tj));
  const auto reaches = [&](double at, double share, const MotorTorque* near = nullptr) {
    return std::abs(motor_torque(f, motion, t0 + at * t1, near).torque) >= share * limit;
  };
  if (reaches(kg, 1.0 - 1e-9, &at_kg)) return kg;
  double lo = kg, step = 1e-9 * (1.0 + kg);
  while (!reaches(lo + step, 1.0)) {
    lo += step;
    step *= 2.0;
    if (lo > 1e7) return kInf;  // kg: beyond it, no limit
  }
  double hi = lo + step;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i)
    (reaches(0.5 * (lo + hi), 1.0) ? hi : lo) = 0.5 * (lo + hi);
  return hi;
}

double payload_at_motor_limit_lower_bound(const GearboxFriction& f, const GearboxMotion& motion,
                                          double t0, double t1, double limit) {
  // Where |τm| reaches the limit, τj = side·limit − d·q̇ − s·F with F the budget there (or
  // between its two sides, where it jumps), so m = (limit − side·(t0 + d·q̇) − side·s·F) / |t1|:
  // least with F = 0 where the friction helps (side·s < 0), else with F at its largest. F grows
  // with |τe| = |a − τj| ≤ |a| + limit + |d·q̇| + F, which bounds it.
  const auto [side, s] = at_limit(motion, t1);
  const double viscous = f.friction_viscous * motion.speed;
  double friction = 0.0;
  if (side * s > 0.0) {
    const BudgetBound b = budget_bound(f, motion.stribeck);
    if (!(b.per_external < 1.0)) return -kInf;
    // min(τm², τe²) ≤ limit²
    const double at_limit = b.fixed + limit * (b.per_motor + b.square * limit);
    friction = (at_limit +
                b.per_external * (std::abs(motion.armature_torque) + limit + std::abs(viscous))) /
               (1.0 - b.per_external);
  }
  // A little below the bound itself, where it is tight (m1, m2: F is a constant), so that
  // rounding never skips the sample that sets the minimum.
  const double bound = (limit - side * (t0 + viscous) - friction) / std::abs(t1);
  return bound - 1e-9 * std::abs(bound);
}

MotorTorqueBound motor_torque_bound(const GearboxFriction& f, const GearboxMotion& motion,
                                    double t0, double t1) {
  // x = s·τm is the first x ≥ A = s·(τj + d·q̇) where ρ(x) = x − A − F(x, e) reaches zero (at
  // rest, with s the sign of a load about to backdrive the servo; or τm = 0). With
  // F ≤ fixed + per_motor·|x| + G, G = per_external·|τe| + square·τe² (budget_bound, the square's
  // minimum taken at τe), ρ(x*) ≥ 0 at x* = (|A| + fixed + G) / (1 − per_motor) ≥ |A|, so
  // −|A| ≤ A ≤ x ≤ x*: |τm| ≤ x*, where |A| ≤ |t0 + d·q̇| + m·|t1| and |τe| ≤ |a − t0| + m·|t1|.
  const BudgetBound b = budget_bound(f, motion.stribeck);
  if (!(b.per_motor < 1.0)) return {kInf, 0.0, 0.0};
  const double k = 1.0 / (1.0 - b.per_motor), T = std::abs(t1);
  const double A0 = std::abs(t0 + f.friction_viscous * motion.speed);
  const double E0 = std::abs(motion.armature_torque - t0);
  return {k * (A0 + b.fixed + E0 * (b.per_external + b.square * E0)),
          k * T * (1.0 + b.per_external + 2.0 * b.square * E0), k * b.square * T * T};
}

JointVector gearbox_friction_torques(const DynamicsModel& model, const JointVector& qd,
                                     const JointVector& motor_torque, const JointVector& bias,
                                     const DynamicsTerms& terms) {
  const detail::DynamicsConstants& k = detail::constants(model);
  JointVector friction = JointVector::Zero(k.dof());
  if (!k.has_gearbox_friction) return friction;
  for (int j = 0; j < k.dof(); ++j) {
    const auto& f = k.gearbox[static_cast<std::size_t>(j)];
    if (!f) continue;
    const double v = qd(j);
    // As rnea's Coulomb-viscous friction, viscous then budget, so that BAM's m1 is it to the bit.
    friction(j) =
        f->friction_viscous * v + f->budget(motor_torque(j), -bias(j), f->stribeck_coefficient(v)) *
                                      detail::friction_direction(v, terms);
  }
  return friction;
}

JointVector motor_torques(const DynamicsModel& model, const JointVector& qd, const JointVector& qdd,
                          const JointVector& joint_torque, JointVector* slope,
                          const JointVector* heading) {
  const detail::DynamicsConstants& k = detail::constants(model);
  if (slope) *slope = JointVector::Ones(joint_torque.size());
  if (!k.has_gearbox_friction) return joint_torque;
  JointVector tau = joint_torque;
  for (int j = 0; j < k.dof(); ++j) {
    const auto& f = k.gearbox[static_cast<std::size_t>(j)];
    if (!f) continue;
    const double armature = k.body(j).reflected_inertia * qdd(j);
    GearboxMotion motion = gearbox_motion(*f, armature, qd(j), qdd(j));
    if (heading) motion.heading = (*heading)(j);
    const MotorTorque m = motor_torque(*f, motion, joint_torque(j));
    tau(j) = m.torque;
    if (slope) (*slope)(j) = m.slope;
  }
  return tau;
}

}  // namespace armcap
