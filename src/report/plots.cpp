#include "armcap/report/plots.hpp"

#include <cmath>
#include <sstream>

#include "report/axis_ticks.hpp"
#include "report/svg_writer.hpp"

namespace armcap {

namespace {

std::string meters(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v << " m";
  return out.str();
}

}  // namespace

std::string workspace_projections_svg(const WorkspaceResult& ws, const std::string& title,
                                      const std::vector<Eigen::Vector3d>& path) {
  constexpr double kPanel = 300, kMargin = 50, kTop = 60;
  detail::SvgWriter svg(3 * kPanel + 4 * kMargin, kPanel + kTop + kMargin);
  std::ostringstream heading;
  heading << title << " — " << ws.poses << " poses, reach " << meters(ws.reach_from_axis)
          << " from joint 1's axis, " << meters(ws.reach) << " from the base";
  svg.title(kMargin, 28, heading.str(), 3 * kPanel + 2 * kMargin);
  struct Panel {
    const ProjectionRaster* raster;
    const char* h;
    const char* v;
    int hi, vi;  // coordinate indices of the path points
  };
  const Panel panels[] = {
      {&ws.xy, "x", "y", 0, 1}, {&ws.xz, "x", "z", 0, 2}, {&ws.yz, "y", "z", 1, 2}};
  for (int p = 0; p < 3; ++p) {
    const Panel& panel = panels[p];
    const ProjectionRaster& r = *panel.raster;
    const double x0 = kMargin + p * (kPanel + kMargin), y0 = kTop;
    const double cell = kPanel / r.size;
    svg.rect(x0, y0, kPanel, kPanel, "#f7f7f7", "#999999");
    // One rectangle per horizontal run of occupied cells keeps the file small.
    for (int row = 0; row < r.size; ++row) {
      for (int col = 0; col < r.size;) {
        if (!r.at(row, col)) {
          ++col;
          continue;
        }
        const int start = col;
        while (col < r.size && r.at(row, col)) ++col;
        svg.rect(x0 + start * cell, y0 + row * cell, (col - start) * cell, cell, "#4a7fb5");
      }
    }
    // Round-number ticks on both axes, the same in metres: the panel is square and centered
    // on the base.
    const double step = detail::nice_step(2 * r.extent);
    for (double v = -std::floor(r.extent / step) * step; v <= r.extent + 1e-9 * step; v += step) {
      const double at = kPanel / 2 + v / r.extent * (kPanel / 2);
      const char* dash = std::abs(v) < 1e-9 * step ? "3,3" : "";
      const char* color = std::abs(v) < 1e-9 * step ? "#bbbbbb" : "#e0e0e0";
      svg.line(x0 + at, y0, x0 + at, y0 + kPanel, color, 0.5, dash);
      svg.line(x0, y0 + kPanel - at, x0 + kPanel, y0 + kPanel - at, color, 0.5, dash);
      svg.text(x0 + at, y0 + kPanel + 13, detail::tick_text(v, step), 9, "middle");
      svg.text(x0 - 4, y0 + kPanel - at + 3, detail::tick_text(v, step), 9, "end");
    }
    svg.text(x0 + kPanel / 2, y0 + kPanel + 28, std::string(panel.h) + " (m)", 12, "middle");
    svg.vertical_text(x0 - 34, y0 + kPanel / 2, std::string(panel.v) + " (m)", 12);
    svg.text(x0, y0 - 6, std::string(panel.h) + panel.v + " projection", 12);
    if (!path.empty()) {
      std::ostringstream pts;
      const double scale = kPanel / (2 * r.extent);
      for (const auto& q : path)
        pts << x0 + (q(panel.hi) + r.extent) * scale << ',' << y0 + (r.extent - q(panel.vi)) * scale
            << ' ';
      svg.polyline(pts.str(), "#d62728", 2.0);
    }
  }
  return svg.finish();
}

}  // namespace armcap
