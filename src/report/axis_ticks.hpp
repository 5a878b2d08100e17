#pragma once
// Round-number ticks for the plots' axes.

#include <string>

namespace armcap::detail {

/// Tick spacing of 1, 2 or 5 times a power of ten giving about five intervals over `span`
/// (Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990).
double nice_step(double span);

/// A tick's value with as many decimals as its step needs.
std::string tick_text(double v, double step);

}  // namespace armcap::detail
