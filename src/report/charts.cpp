// Line and point charts: axes with round-number ticks, one panel per quantity.

#include <algorithm>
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

constexpr double kWidth = 760, kPanelHeight = 200, kLeft = 80, kRight = 170, kTop = 50, kGap = 60;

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
  const double w = kWidth - kLeft - kRight, h = kPanelHeight;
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
  // Point labels that would overlap one already drawn are left out (points that coincide, as
  // the same design on several fronts, keep the first label).
  std::vector<std::pair<double, double>> labelled;
  const auto free_place = [&](double x, double y) {
    for (const auto& [lx, ly] : labelled)
      if (std::abs(lx - x) < 24 && std::abs(ly - y) < 9) return false;
    labelled.emplace_back(x, y);
    return true;
  };
  for (const auto& s : panel.series) {
    if (s.points) {
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
          svg.circle(X(s.x[i]), Y(s.y[i]), s.radius, s.color);
          const double lx = X(s.x[i]) + s.radius + 2, ly = Y(s.y[i]) - s.radius - 1;
          if (i < s.point_labels.size() && free_place(lx, ly))
            svg.text(lx, ly, s.point_labels[i], 9);
        }
    } else {
      std::ostringstream pts;
      pts.precision(6);
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          pts << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
      svg.polyline(pts.str(), s.color, 1.5, dash(s));
    }
    if (s.label.empty()) continue;
    const double lx = kLeft + w + 12;
    if (s.points)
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
  detail::SvgWriter svg(kWidth, height);
  svg.text(kLeft, 28, title, 16, "start", "bold");
  for (std::size_t p = 0; p < panels.size(); ++p)
    draw_panel(svg, panels[p], kTop + 10 + p * (kPanelHeight + kGap));
  return svg.finish();
}

}  // namespace armcap
