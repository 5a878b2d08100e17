#pragma once
// SVG plots of analysis results (serialisers of the result structs, no physics).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "armcap/workspace.hpp"

namespace armcap {

/// The xy, xz and yz projections of a sampled workspace side by side, optionally with a path of
/// tool points drawn over them.
std::string workspace_projections_svg(const WorkspaceResult& workspace, const std::string& title,
                                      const std::vector<Eigen::Vector3d>& path = {});

}  // namespace armcap
