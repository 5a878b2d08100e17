#pragma once
// The checks every number read from a file passes, whatever the format (URDF attributes, MJCF's
// compiled model): finite, of the right sign, within its quantity's accepted range.

#include <cmath>
#include <stdexcept>
#include <string>

#include "armcap/core/units.hpp"

namespace armcap::detail {

enum class Sign { Any, NonNegative };

/// Why `v` (written `shown` in the file) is not a value of dimension `d`: not finite, negative
/// where `sign` forbids it, or outside quantity_range (check_quantity_range's message); "" when
/// it is one.
inline std::string value_problem(double v, Dimension d, Sign sign, const std::string& shown) {
  if (!std::isfinite(v)) return "must be a finite number, got " + shown;
  if (sign == Sign::NonNegative && v < 0.0) return "must be non-negative, got " + shown;
  try {
    check_quantity_range(v, d);
  } catch (const std::invalid_argument& range) {
    return range.what();
  }
  return "";
}

}  // namespace armcap::detail
