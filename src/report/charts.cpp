// Line and point charts: axes with round-number ticks, one panel per quantity.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "armcap/report/plots.hpp"
#include "report/axis_ticks.hpp"
#include "report/svg_writer.hpp"

namespace armcap {

namespace {

using detail::nice_step;
using detail::tick_text;

// The frame is kPlot wide; the legend right of it as wide as its longest entry (10 px text,
// 0.6 of that a character, after a 36 px sample), at least kLegend.
constexpr double kPlot = 510, kPanelHeight = 200, kLeft = 80, kLegend = 134, kTop = 50, kGap = 60;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // Widened by a margin (so that no point lies on the frame) to whole ticks, never empty, and
  // never below zero for values that are not (masses, payloads, durations).
  double step() {
    if (!(hi >= lo)) lo = 0.0, hi = 1.0;
    const bool nonnegative = lo >= 0.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      const double half = hi != 0.0 ? 0.1 * std::abs(hi) : 0.5;  // one value: ±10 % around it
      lo -= half, hi += half;
    } else {
      const double margin = 0.03 * (hi - lo);
      lo -= margin, hi += margin;
    }
    if (nonnegative) lo = std::max(lo, 0.0);
    const double s = nice_step(hi - lo);
    lo = std::floor(lo / s + 1e-9) * s;
    hi = std::ceil(hi / s - 1e-9) * s;
    return s;
  }
};

const char* dash(const ChartSeries& s) {
  return s.dotted ? "1.5,3" : s.dashed ? "6,4" : "";
}

void draw_panel(detail::SvgWriter& svg, const ChartPanel& panel, double y0) {
  const double w = kPlot, h = kPanelHeight;
  Range xr, yr;
  for (const auto& s : panel.series) {
    for (const double v : s.x) xr.add(v);
    for (const double v : s.y) yr.add(v);
  }
  const double xs = xr.step(), ys = yr.step();
  const auto X = [&](double v) { return kLeft + (v - xr.lo) / (xr.hi - xr.lo) * w; };
  const auto Y = [&](double v) { return y0 + h - (v - yr.lo) / (yr.hi - yr.lo) * h; };
  svg.rect(kLeft, y0, w, h, "#fbfbfb", "#999999");
  for (double v = xr.lo; v <= xr.hi + 1e-9 * xs; v += xs) {
    svg.line(X(v), y0, X(v), y0 + h, "#e4e4e4", 0.5);
    svg.text(X(v), y0 + h + 14, tick_text(v, xs), 10, "middle");
  }
  for (double v = yr.lo; v <= yr.hi + 1e-9 * ys; v += ys) {
    svg.line(kLeft, Y(v), kLeft + w, Y(v), "#e4e4e4", 0.5);
    svg.text(kLeft - 6, Y(v) + 3, tick_text(v, ys), 10, "end");
  }
  svg.text(kLeft, y0 - 8, panel.title, 13, "start", "bold");
  svg.text(kLeft + w / 2, y0 + h + 32, panel.x_label, 11, "middle");
  svg.vertical_text(16, y0 + h / 2, panel.y_label, 11);
  double legend_y = y0 + 12;
  // A point's label goes to the first of eight places around it that overlaps no label drawn
  // and stays inside the frame; where none is free it is left out (points that coincide, as the
  // same design on several fronts, keep the first label).
  std::vector<std::array<double, 4>> labelled;  // x0, y0, x1, y1 of each label's box
  const auto place_label = [&](double x, double y, double r, const std::string& text) {
    const double tw = 5.4 * static_cast<double>(text.size()), th = 9;
    for (const auto& [dx, dy] :
         {std::pair{1, -1}, {1, 1}, {-1, -1}, {-1, 1}, {0, -1}, {0, 1}, {1, 0}, {-1, 0}}) {
      const double lx = dx > 0 ? x + r + 2 : dx < 0 ? x - r - 2 - tw : x - tw / 2;
      const double ly = dy < 0 ? y - r - 1 : dy > 0 ? y + r + th : y + th / 2 - 1;
      const std::array<double, 4> box{lx, ly - th, lx + tw, ly};
      if (box[0] < kLeft || box[2] > kLeft + w || box[1] < y0 || box[3] > y0 + h) continue;
      const bool free = std::none_of(labelled.begin(), labelled.end(), [&](const auto& b) {
        return box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3];
      });
      if (!free) continue;
      labelled.push_back(box);
      svg.text(lx, ly, text, 9);
      return;
    }
  };
  for (const auto& s : panel.series) {
    if (s.points) {
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
          if (s.hollow)
            svg.ring(X(s.x[i]), Y(s.y[i]), s.radius, s.color);
          else
            svg.circle(X(s.x[i]), Y(s.y[i]), s.radius, s.color);
          if (i < s.point_labels.size())
            place_label(X(s.x[i]), Y(s.y[i]), s.radius, s.point_labels[i]);
        }
    } else {
      std::ostringstream pts;
      pts.precision(6);
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          pts << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
      svg.polyline(pts.str(), s.color, s.width, dash(s));
    }
    if (s.label.empty()) continue;
    const double lx = kLeft + w + 12;
    if (s.points && s.hollow)
      svg.ring(lx + 9, legend_y - 4, 3, s.color);
    else if (s.points)
      svg.circle(lx + 9, legend_y - 4, 3, s.color);
    else
      svg.line(lx, legend_y - 4, lx + 18, legend_y - 4, s.color, 2, dash(s));
    svg.text(lx + 24, legend_y, s.label, 10);
    legend_y += 16;
  }
}

}  // namespace

std::string charts_svg(const std::string& title, const std::vector<ChartPanel>& panels) {
  const double height = kTop + panels.size() * (kPanelHeight + kGap) + 10;
  double legend = kLegend;
  for (const ChartPanel& panel : panels)
    for (const ChartSeries& s : panel.series)
      legend = std::max(legend, 6.0 * static_cast<double>(detail::characters(s.label)) + 10.0);
  const double width = kLeft + kPlot + 36 + legend;
  detail::SvgWriter svg(width, height);
  svg.title(kLeft, 28, title, width - kLeft - 10);
  for (std::size_t p = 0; p < panels.size(); ++p)
    draw_panel(svg, panels[p], kTop + 10 + p * (kPanelHeight + kGap));
  return svg.finish();
}

}  // namespace armcap
