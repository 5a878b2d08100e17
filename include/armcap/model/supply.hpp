#pragma once
// The power supply an arm's servos run from: a bench supply or a battery.

#include <optional>

namespace armcap {

struct Supply {
  double voltage = 0.0;                 // V
  std::optional<double> current_limit;  // A, what the supply can deliver
  std::optional<double> capacity;       // C (a battery's charge; 1 mAh = 3.6 C)
  bool regeneration = false;            // whether braking servos return energy to it
};

}  // namespace armcap
