#pragma once
// Benchmark kernels: each draws its input states once, from a fixed seed, before timing, and
// then performs N calls whose work does not depend on N (the states are cycled).

#include <functional>
#include <string>
#include <vector>

#include "armcap/robot.hpp"

namespace armcap::bench {

/// Performs `calls` calls and returns a checksum of the results (so nothing is optimised away).
using Runner = std::function<double(long long calls)>;

struct Kernel {
  std::string name;
  std::string unit_of_work;  // what one call is
  std::function<Runner(const Robot&)> prepare;
};

const std::vector<Kernel>& kernels();
const Kernel* find_kernel(const std::string& name);

/// States for a robot: `count` joint vectors drawn uniformly within the joint limits.
std::vector<JointVector> random_states(const Robot& robot, std::size_t count, unsigned seed);

}  // namespace armcap::bench
