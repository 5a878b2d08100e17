#include "armcap/model/bench_log.hpp"

#include <algorithm>
#include <cmath>

namespace armcap {

BenchLog processed_bench_log(const BenchLog& raw, double dt) {
  BenchLog out = raw;
  out.dt = dt;
  out.entries.clear();
  const double duration = raw.entries.back().timestamp;
  // np.arange(0, duration, dt): ceil(duration / dt) samples, the k-th at k·dt.
  const auto count = static_cast<std::size_t>(std::max(0.0, std::ceil(duration / dt)));
  out.entries.reserve(count);
  std::size_t frame = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (t > raw.entries[frame + 1].timestamp) ++frame;
    const BenchLogEntry& a = raw.entries[frame];
    const BenchLogEntry& b = raw.entries[frame + 1];
    // In process.py's order: a + (b − a)·(t − t_a)/(t_b − t_a).
    const auto between = [&](double va, double vb) {
      return va + (vb - va) * (t - a.timestamp) / (b.timestamp - a.timestamp);
    };
    BenchLogEntry e;
    e.timestamp = t;
    e.position = between(a.position, b.position);
    e.speed = between(a.speed, b.speed);
    e.goal_position = between(a.goal_position, b.goal_position);
    e.torque_enable = between(a.torque_enable ? 1.0 : 0.0, b.torque_enable ? 1.0 : 0.0) > 0.5;
    if (a.input_volts && b.input_volts) e.input_volts = between(*a.input_volts, *b.input_volts);
    out.entries.push_back(e);
  }
  return out;
}

std::optional<double> mean_input_volts(const BenchLog& log) {
  double sum = 0.0;
  for (const BenchLogEntry& e : log.entries) {
    if (!e.input_volts) return std::nullopt;
    sum += *e.input_volts;
  }
  if (log.entries.empty()) return std::nullopt;
  return sum / static_cast<double>(log.entries.size());
}

}  // namespace armcap
