#include "armcap/kinematics/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "armcap/core/error.hpp"

namespace armcap {

namespace {

// Accumulates bounds, reach, rasters and the kept subset as poses stream past.
class WorkspaceAccumulator {
 public:
  WorkspaceAccumulator(const WorkspaceOptions& options, double extent, long long total,
                       const PoseVisitor& visit, const AxisLine& axis)
      : axis_(axis),
        visit_(visit),
        progress_(options.progress),
        total_(total),
        stride_(std::max<long long>(1, total / std::max(1, options.max_points))) {
    result_.min.setConstant(std::numeric_limits<double>::infinity());
    result_.max.setConstant(-std::numeric_limits<double>::infinity());
    for (ProjectionRaster* r : {&result_.xy, &result_.xz, &result_.yz}) {
      r->size = options.raster;
      r->extent = extent;
      r->occupied.assign(
          static_cast<std::size_t>(options.raster) * static_cast<std::size_t>(options.raster), 0);
    }
    scale_ = options.raster / (2.0 * extent);
  }

  void add(const Eigen::Vector3d& p, const JointVector& q) {
    result_.min = result_.min.cwiseMin(p);
    result_.max = result_.max.cwiseMax(p);
    reach2_ = std::max(reach2_, p.squaredNorm());
    horizontal2_ = std::max(horizontal2_, p.x() * p.x() + p.y() * p.y());
    from_axis_ = std::max(from_axis_, axis_.distance(p));
    mark(result_.xy, p.x(), p.y());
    mark(result_.xz, p.x(), p.z());
    mark(result_.yz, p.y(), p.z());
    if (result_.poses % stride_ == 0) result_.points.push_back(p);
    ++result_.poses;
    if (visit_) visit_(p, q);
    if (progress_ && (result_.poses & 0xFFFF) == 0)
      progress_(static_cast<double>(result_.poses) / static_cast<double>(total_));
  }

  WorkspaceResult finish() {
    result_.reach = std::sqrt(reach2_);
    result_.horizontal_reach = std::sqrt(horizontal2_);
    result_.reach_from_axis = from_axis_;
    return std::move(result_);
  }

 private:
  void mark(ProjectionRaster& r, double horizontal, double vertical) const {
    const int col = std::clamp(static_cast<int>((horizontal + r.extent) * scale_), 0, r.size - 1);
    const int row = std::clamp(static_cast<int>((r.extent - vertical) * scale_), 0, r.size - 1);
    r.occupied[static_cast<std::size_t>(row * r.size + col)] = 1;
  }

  AxisLine axis_;
  const PoseVisitor& visit_;
  const std::function<void(double)>& progress_;
  long long total_;
  long long stride_;
  double scale_ = 1.0;
  double reach2_ = 0.0, horizontal2_ = 0.0, from_axis_ = 0.0;
  WorkspaceResult result_;
};

std::vector<double> linspace(double lower, double upper, int count) {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    v[static_cast<std::size_t>(k)] = lower + (upper - lower) * k / (count - 1);
  return v;
}

// Depth-first over the grid: prefix[i] is the product of the first i link transforms.
struct GridWalk {
  const std::vector<std::vector<Eigen::Isometry3d>>& transforms;  // joints 0..n-2
  const std::vector<Eigen::Vector3d>& tips;                       // last joint's tool points
  const std::vector<std::vector<double>>& values;
  WorkspaceAccumulator& acc;
  JointVector q;

  void walk(int depth, const Eigen::Isometry3d& prefix) {
    const int last = static_cast<int>(transforms.size());
    if (depth == last) {
      for (std::size_t k = 0; k < tips.size(); ++k) {
        q(last) = values[static_cast<std::size_t>(last)][k];
        acc.add(prefix.linear() * tips[k] + prefix.translation(), q);
      }
      return;
    }
    const auto& level = transforms[static_cast<std::size_t>(depth)];
    for (std::size_t k = 0; k < level.size(); ++k) {
      q(depth) = values[static_cast<std::size_t>(depth)][k];
      walk(depth + 1, prefix * level[k]);
    }
  }
};

}  // namespace

double AxisLine::distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d r = p - point;
  return (r - r.dot(direction) * direction).norm();
}

AxisLine first_joint_axis(const Robot& robot) {
  const Eigen::Isometry3d at =
      link_frames(robot, JointVector::Zero(robot.dof())).front() * robot.placement(0).before;
  return {at.translation(), at.linear().col(2)};
}

double reach_bound(const Robot& robot) {
  double bound = robot.tool().translation().norm();
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& j = robot.joint(i);
    const JointPlacement& p = robot.placement(i);
    bound += p.before.translation().norm() + p.after.translation().norm();
    if (j.type == JointType::Prismatic)
      bound += std::max(std::abs(j.limits.lower), std::abs(j.limits.upper)) + std::abs(j.dh.offset);
  }
  return std::max(bound, 1e-3);
}

WorkspaceResult sample_workspace(const Robot& robot, const WorkspaceOptions& options,
                                 const PoseVisitor& visit) {
  const int n = robot.dof();
  if (options.raster < 8 || options.raster > 4096)
    throw ArgumentError("raster", "must be between 8 and 4096 cells");
  const double extent = reach_bound(robot);
  const long long limit = visit ? kMaxVisitedPoses : kMaxWorkspacePoses;
  const std::string limit_text =
      std::to_string(limit) + (visit ? " poses, each written out" : " poses");
  if (options.random > 0) {
    if (options.random > limit)
      throw ArgumentError("random", "more than the limit of " + limit_text);
    WorkspaceAccumulator acc(options, extent, options.random, visit, first_joint_axis(robot));
    std::mt19937_64 rng(options.seed);
    JointVector q(n);
    for (long long s = 0; s < options.random; ++s) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      for (int i = 0; i < n; ++i) {
        const auto& l = robot.joint(i).limits;
        q(i) = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
        t = t * link_transform(robot, i, q(i));
      }
      acc.add((t * robot.tool()).translation(), q);
    }
    return acc.finish();
  }
  std::vector<int> counts = options.grid_per_joint;
  if (counts.empty()) {
    if (options.grid < 2)
      throw ArgumentError("samples", "a grid needs at least 2 values per joint");
    counts.assign(static_cast<std::size_t>(n), options.grid);
  }
  if (counts.size() != static_cast<std::size_t>(n))
    throw ArgumentError("samples", "needs one grid count per joint (" + std::to_string(n) + ")");
  double total = 1.0;
  for (const int c : counts) {
    if (c < 1) throw ArgumentError("samples", "a grid needs at least 1 value per joint");
    total *= c;
  }
  if (total > static_cast<double>(limit)) {
    char poses[32];  // exact while a double counts exactly, then as 5.42e+108
    std::snprintf(poses, sizeof poses, total < 1e15 ? "%.0f" : "%.3g", total);
    throw ArgumentError("samples", std::string("the grid has ") + poses +
                                       " poses, more than the limit of " + limit_text +
                                       ": give fewer values per joint, or --random M");
  }
  std::vector<std::vector<double>> values;
  for (int i = 0; i < n; ++i) {
    const auto& l = robot.joint(i).limits;
    const int c = counts[static_cast<std::size_t>(i)];
    values.push_back(c == 1 ? std::vector<double>{0.5 * (l.lower + l.upper)}
                            : linspace(l.lower, l.upper, c));
  }
  std::vector<std::vector<Eigen::Isometry3d>> transforms(static_cast<std::size_t>(n - 1));
  for (int i = 0; i + 1 < n; ++i)
    for (const double v : values[static_cast<std::size_t>(i)])
      transforms[static_cast<std::size_t>(i)].push_back(link_transform(robot, i, v));
  std::vector<Eigen::Vector3d> tips;
  for (const double v : values.back())
    tips.push_back((link_transform(robot, n - 1, v) * robot.tool()).translation());
  WorkspaceAccumulator acc(options, extent, static_cast<long long>(total), visit,
                           first_joint_axis(robot));
  GridWalk walk{transforms, tips, values, acc, JointVector::Zero(n)};
  walk.walk(0, Eigen::Isometry3d::Identity());
  return acc.finish();
}

}  // namespace armcap
