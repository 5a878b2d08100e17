#pragma once
// Numbers as people read them in tables and reports.

#include <string>

namespace armcap {

/// Fixed-point text with `digits` decimals ("0.0000" for values that round to zero, never
/// "-0.0000").
std::string fixed(double v, int digits);
/// Scientific text with `digits` decimals in the mantissa.
std::string scientific(double v, int digits);

}  // namespace armcap
