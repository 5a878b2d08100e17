#pragma once
// The reachable set of the tool point, by sampling the joint-limit box on a grid (seed 000
// uses 50 values per joint) or at random.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "armcap/model/robot.hpp"

namespace armcap {

/// Largest number of poses one workspace analysis visits (10 million random poses of a 6-joint
/// arm take 4 s on one core), and the largest handed to a visitor (each a CSV row: 2 million
/// rows are 220 MB written in 5 s; reports/BENCHMARKS.md, "Largest inputs").
inline constexpr long long kMaxWorkspacePoses = 10'000'000;
inline constexpr long long kMaxVisitedPoses = 2'000'000;

struct WorkspaceOptions {
  int grid = 50;                    // values per joint, limits included (used when random == 0)
  std::vector<int> grid_per_joint;  // overrides `grid` joint by joint when not empty
  long long random = 0;             // > 0: this many poses drawn uniformly in the joint-limit box
  unsigned seed = 1;                // for random sampling
  int max_points = 2000;            // evenly spread subset kept in the result for plots and JSON
  int raster = 160;                 // cells per side of the projection rasters
  /// Called now and then with the fraction of poses done (for a progress bar), when set.
  std::function<void(double)> progress;
};

/// Occupancy of one projection plane, over [-extent, extent]² (m).
struct ProjectionRaster {
  int size = 0;
  double extent = 0.0;
  std::vector<unsigned char> occupied;  // size x size, row-major, row 0 at +extent
  bool at(int row, int col) const {
    return occupied[static_cast<std::size_t>(row * size + col)] != 0;
  }
};

/// Joint 1's axis as a line in the world (its origin and unit direction): the base does not move
/// it, so "reach" (the datasheet's, the workspace's, a maker's usually) and "half the reach out"
/// are measured from it.
struct AxisLine {
  Eigen::Vector3d point, direction;
  double distance(const Eigen::Vector3d& p) const;
};
AxisLine first_joint_axis(const Robot& robot);

struct WorkspaceResult {
  long long poses = 0;
  Eigen::Vector3d min, max;             // m, bounding box of the tool point
  double reach = 0.0;                   // m, farthest tool point from the base origin
  double horizontal_reach = 0.0;        // m, farthest from the base z axis
  double reach_from_axis = 0.0;         // m, farthest from joint 1's axis: the datasheet's reach
  std::vector<Eigen::Vector3d> points;  // subset of the samples
  ProjectionRaster xy, xz, yz;
};

/// Called for every sampled pose (tool point, joint values); used to stream points to a file.
using PoseVisitor = std::function<void(const Eigen::Vector3d&, const JointVector&)>;

/// Samples the workspace; the grid is walked joint by joint reusing the partial products, so a
/// pose costs one 3x3 product.
WorkspaceResult sample_workspace(const Robot& robot, const WorkspaceOptions& options,
                                 const PoseVisitor& visit = nullptr);

/// Upper bound of the distance from the base origin to the tool point, from the link lengths;
/// used as the plotting extent.
double reach_bound(const Robot& robot);

}  // namespace armcap
