#pragma once
// SVG plots of analysis results (serializers of the result structs, no physics).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "armcap/kinematics/workspace.hpp"
#include "armcap/model/robot.hpp"
#include "armcap/sizing/thermal.hpp"

namespace armcap {

/// The xy, xz and yz projections of a sampled workspace side by side, optionally with a path of
/// tool points drawn over them.
std::string workspace_projections_svg(const WorkspaceResult& workspace, const std::string& title,
                                      const std::vector<Eigen::Vector3d>& path = {});

/// One curve or point cloud of a chart panel.
struct ChartSeries {
  std::vector<double> x, y;
  std::string label;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool points = false;  // dots instead of a line
  bool dotted = false;  // a dotted line (a rating), apart from the dashed ones (limits)
  double radius = 1.6;  // of a point
  bool hollow = false;  // points as rings, drawn over what they share a place with
  double width = 1.5;   // of a line
  std::vector<std::string> point_labels = {};  // beside each point, where given (a design's index)
};

struct ChartPanel {
  std::string title, x_label, y_label;  // labels carry their units
  std::vector<ChartSeries> series;
};

/// Panels stacked top to bottom under one title, each with its axes, ticks and legend.
std::string charts_svg(const std::string& title, const std::vector<ChartPanel>& panels);

/// Each modelled servo's winding over a thermal run (its trace): the highest of each traced
/// cycle and its start, against the servo's limit.
std::string thermal_svg(const ThermalResult& r, const Robot& robot, const std::string& title);

}  // namespace armcap
