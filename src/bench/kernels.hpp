#pragma once
// Benchmark kernels: each draws its input states once, from a fixed seed, before timing, and
// then performs N calls whose work does not depend on N (the states are cycled).

#include <functional>
#include <string>
#include <vector>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/robot.hpp"

namespace armcap::bench {

/// States are cycled through this many draws, so per-call work is the same for every N.
inline constexpr std::size_t kStates = 1024;
inline constexpr unsigned kSeed = 20261214u;

/// The dynamics kernels time the rigid-body terms only (no friction, no rotor inertia): the
/// calls a peer library such as KDL makes too.
inline const DynamicsTerms kRigidBody{true, false, false, false, 1e-3};

/// Performs `calls` calls and returns a checksum of the results (so nothing is optimized away).
using Runner = std::function<double(long long calls)>;

struct Kernel {
  std::string name;
  std::string unit_of_work;  // what one call is
  std::function<Runner(const Robot&)> prepare;
  long long table_calls = 1'000'000;  // calls per robot in the no-argument table
};

const std::vector<Kernel>& kernels();
const Kernel* find_kernel(const std::string& name);

/// States for a robot: `count` joint vectors drawn uniformly within the joint limits.
std::vector<JointVector> random_states(const Robot& robot, std::size_t count, unsigned seed);

}  // namespace armcap::bench
