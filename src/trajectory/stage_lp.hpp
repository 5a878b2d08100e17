#pragma once
// The small linear program of one TOPP-RA stage: over (u, x), constraints p·u + r·x ≤ w, find
// the largest and the smallest x for which some u is feasible, or the feasible u at a given x.
//
// u is eliminated (Fourier-Motzkin): each row with p > 0 bounds u from above by a line in x, each
// with p < 0 from below, so x is feasible where F(x) = min(upper lines) − max(lower lines) ≥ 0.
// F is concave and piecewise linear, and Newton's method on it from the end of the x range
// reaches its last root in as many steps as pieces it crosses (usually two or three), each
// O(rows), instead of an O(rows²) elimination or a general LP solver.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace armcap::detail {

class StageLp {
 public:
  /// Starts a program over x in [x_low, x_high], with room for `rows` rows so that adding them
  /// never grows the buffers (kept from program to program).
  void reset(double x_low, double x_high, std::size_t rows) {
    upper_.clear();
    lower_.clear();
    upper_.reserve(rows);
    lower_.reserve(rows);
    x_low_ = x_low;
    x_high_ = x_high;
    empty_ = !(x_low <= x_high);
  }

  /// Adds p·u + r·x ≤ w.
  void add(double p, double r, double w) {
    if (p != 0.0) {
      const double inverse = 1.0 / p;  // one division a row, not two
      (p > 0.0 ? upper_ : lower_).push_back({w * inverse, -r * inverse});
    } else if (r > 0.0) {
      x_high_ = std::min(x_high_, w / r);
    } else if (r < 0.0) {
      x_low_ = std::max(x_low_, w / r);
    } else if (w < 0.0) {
      empty_ = true;
    }
  }

  /// The largest feasible x, or NaN when there is none.
  double max_x() const { return last_root(x_high_, -1.0); }
  /// The smallest feasible x, or NaN when there is none.
  double min_x() const { return last_root(x_low_, 1.0); }

  /// The feasible u at x: [lowest, highest] (lowest > highest by rounding when x is at the edge
  /// of the feasible range).
  std::pair<double, double> u_range(double x) const {
    return {lower_at(x, 1.0).value, upper_at(x, 1.0).value};
  }

 private:
  struct Line {
    double alpha, beta;  // u bound: alpha + beta·x
  };
  struct Value {
    double value, slope;
  };
  // The bound at x and the slope of the piece that holds on the side `direction` points to
  // (+1: towards larger x): at a kink, the line that binds beyond it.
  Value upper_at(double x, double direction) const {
    Value best{std::numeric_limits<double>::infinity(), 0.0};
    for (const Line& l : upper_) {
      const double v = l.alpha + l.beta * x;
      if (v < best.value || (v == best.value && l.beta * direction < best.slope * direction))
        best = {v, l.beta};
    }
    return best;
  }
  Value lower_at(double x, double direction) const {
    Value best{-std::numeric_limits<double>::infinity(), 0.0};
    for (const Line& l : lower_) {
      const double v = l.alpha + l.beta * x;
      if (v > best.value || (v == best.value && l.beta * direction > best.slope * direction))
        best = {v, l.beta};
    }
    return best;
  }
  // Newton's method on F from `start`, moving in `direction` (-1: down from x_high).
  double last_root(double start, double direction) const {
    const double none = std::numeric_limits<double>::quiet_NaN();
    if (empty_ || !(x_low_ <= x_high_)) return none;
    double x = start;
    for (int step = 0; step < 200; ++step) {
      const Value up = upper_at(x, direction), low = lower_at(x, direction);
      const double gap = up.value - low.value;
      if (!(gap < -1e-12 * (std::abs(up.value) + std::abs(low.value)))) return x;
      const double slope = up.slope - low.slope;    // dF/dx on the side we move to
      if (!(slope * direction > 0.0)) return none;  // F only falls that way
      const double next = x - gap / slope;
      if (next == x) return x;  // the root, to the last bit
      if (next < x_low_ || next > x_high_) return none;
      x = next;
    }
    return none;
  }

  std::vector<Line> upper_, lower_;
  double x_low_ = 0.0, x_high_ = 0.0;
  bool empty_ = false;
};

}  // namespace armcap::detail
