#include "armcap/core/number_text.hpp"

#include <cmath>
#include <sstream>

namespace armcap {

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << (std::abs(v) < 0.5 * std::pow(10.0, -digits) ? 0.0 : v);
  return out.str();
}

std::string scientific(double v, int digits) {
  std::ostringstream out;
  out.setf(std::ios::scientific);
  out.precision(digits);
  out << v;
  return out.str();
}

std::string utilization_text(double u, const std::string& mark) {
  if (std::isnan(u)) return "—" + mark;
  if (!std::isfinite(u)) return "∞" + mark + " !";
  return fixed(u * 100.0, 1) + " %" + mark + (u > 1.0 ? " !" : "");
}

}  // namespace armcap
