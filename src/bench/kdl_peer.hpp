#pragma once
// Orocos KDL as a peer for the dynamics kernels: the same robot as a KDL chain, the same calls
// through ChainIdSolver_RNE and ChainDynParam, after checking both give the same answers.

#include <string>

#include "armcap/model/robot.hpp"
#include "kernels.hpp"

namespace armcap::bench {

/// Whether this build has KDL (liborocos-kdl-dev was present at configure time).
bool have_kdl();

/// The KDL runner for `kernel` ("rnea" or "mass_matrix") on the states armcap's kernel uses.
/// Before returning it compares every state's answer with armcap's and stores the largest
/// absolute difference in `max_difference`. Throws std::runtime_error for other kernels.
Runner kdl_runner(const std::string& kernel, const Robot& robot, double* max_difference);

}  // namespace armcap::bench
