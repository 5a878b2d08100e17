#include "report/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armcap::detail {

double nice_step(double span) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * power;
}

std::string tick_text(double v, double step) {
  std::ostringstream out;
  const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << (std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
  return out.str();
}

}  // namespace armcap::detail
