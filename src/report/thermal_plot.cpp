// The winding temperatures of a thermal run, plotted.

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "armcap/core/number_text.hpp"
#include "armcap/model/joint_text.hpp"

#include "armcap/report/plots.hpp"

namespace armcap {

std::string thermal_svg(const ThermalResult& r, const Robot& robot, const std::string& title) {
  static const char* const colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                       "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  const bool minutes = r.duration > 600.0;
  ChartPanel panel{"winding temperature over the run",
                   minutes ? "time (min)" : "time (s)",
                   "temperature (°C)",
                   {}};
  // One line for each limit the windings share, naming its joints (five servos alike draw one).
  std::map<double, std::vector<int>> limits;
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointThermal& jt = r.joints[j];
    if (!jt.network) continue;
    const std::string color = colors[j % std::size(colors)];
    ChartSeries peak{
        {}, {}, std::to_string(j + 1) + " " + robot.joint(static_cast<int>(j)).name, color};
    // Each joint's line thinner than the one before, drawn over it: windings that heat alike
    // (a shoulder and an elbow) show both colours, not only the last.
    peak.width = std::max(0.8, 3.0 - 0.45 * static_cast<double>(j));
    ChartSeries start{{}, {}, "", color, false, false, true};
    for (const ThermalTraceRow& row : r.trace) {
      const double t = minutes ? row.t / 60.0 : row.t;
      peak.x.push_back(t);
      peak.y.push_back(row.winding_peak[j]);
      start.x.push_back(t);
      start.y.push_back(row.winding_start[j]);
    }
    panel.series.push_back(std::move(peak));
    if (r.trace.size() > 1) panel.series.push_back(std::move(start));
    limits[jt.network->limit].push_back(static_cast<int>(j));
  }
  const double end = minutes ? r.duration / 60.0 : r.duration;
  for (const auto& [limit, joints] : limits)
    panel.series.push_back({{0.0, end},
                            {limit, limit},
                            "limit " + fixed(limit, 1) + " °C (" + joints_text(joints) + ")",
                            "#d62728",
                            true});
  return charts_svg(title, {panel});
}

}  // namespace armcap
