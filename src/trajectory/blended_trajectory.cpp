// Multi-segment motion through via points: linear segments at constant velocity joined by
// parabolic blends of constant acceleration (Corke: mstraj; Spong, Hutchinson, Vidyasagar
// section 5.6). Each blend is centered on its via point, so the path passes near the via points
// and exactly through the first and last waypoints, at rest; the velocity is continuous.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "armcap/core/error.hpp"
#include "trajectory/detail.hpp"

namespace armcap::detail {

void sample_blended(const TrajectorySpec& spec, const Robot* robot, double time_scale,
                    TrajectorySamples& out) {
  const std::size_t m = spec.waypoints.size() - 1;                // segments
  const int n = static_cast<int>(spec.waypoints.front().size());  // checked by the caller
  if (!spec.blend_time || spec.durations.size() != m)
    throw InputError("", "/trajectory", "a blended profile needs durations and blend_time");
  const double tacc = *spec.blend_time * time_scale;
  out.durations.clear();
  for (const double T : spec.durations) out.durations.push_back(T * time_scale);
  if (tacc > *std::min_element(out.durations.begin(), out.durations.end()) * (1 + 1e-12))
    throw InputError("", "/trajectory/blend_time",
                     "must not exceed the shortest segment's duration, or blends would overlap");
  out.duration = std::accumulate(out.durations.begin(), out.durations.end(), 0.0) + tacc;
  out.first_violation.reset();
  // Time pieces for the sampler: half a blend is added before the first segment and after the
  // last.
  std::vector<double> pieces = out.durations;
  pieces.front() += 0.5 * tacc;
  pieces.back() += 0.5 * tacc;
  sample_times(spec, pieces, out);
  const Eigen::Index N = out.t.size();
  out.q.resize(n, N);
  out.qd.resize(n, N);
  out.qdd.resize(n, N);

  // Via point k is passed (or cut) at c_k; segment i runs at v_i between blends.
  std::vector<double> c = {0.5 * tacc};
  for (const double T : out.durations) c.push_back(c.back() + T);
  const auto w = [&](std::size_t k, int j) {
    return spec.waypoints[k][static_cast<std::size_t>(j)];
  };
  const auto v = [&](std::ptrdiff_t i, int j) {  // 0 before the start and after the end
    if (i < 0 || i >= static_cast<std::ptrdiff_t>(m)) return 0.0;
    const auto s = static_cast<std::size_t>(i);
    return (w(s + 1, j) - w(s, j)) / out.durations[s];
  };
  std::size_t k = 0;  // the nearest via point at or after the sample, advanced monotonically
  for (Eigen::Index s = 0; s < N; ++s) {
    const double t = out.t(s);
    while (k < m && t > c[k] + 0.5 * tacc) ++k;
    const bool blending = t >= c[k] - 0.5 * tacc;
    for (int j = 0; j < n; ++j) {
      ProfilePoint p{};
      if (blending) {
        const auto kk = static_cast<std::ptrdiff_t>(k);
        const double before = v(kk - 1, j), after = v(kk, j);
        const double a = tacc > 0.0 ? (after - before) / tacc : 0.0;
        const double tau = t - (c[k] - 0.5 * tacc);
        p = {w(k, j) - before * 0.5 * tacc + before * tau + 0.5 * a * tau * tau, before + a * tau,
             a};
      } else {  // on segment k - 1, between the blends of its via points
        const double vel = v(static_cast<std::ptrdiff_t>(k) - 1, j);
        p = {w(k - 1, j) + vel * (t - c[k - 1]), vel, 0.0};
      }
      out.q(j, s) = p.q;
      out.qd(j, s) = p.qd;
      out.qdd(j, s) = p.qdd;
    }
  }
  if (robot) check_joint_limits(*robot, spec, out);
}

}  // namespace armcap::detail
