// Trajectory profiles: boundary conditions exact, derivatives equal finite differences,
// continuity at via points, trapezoids within their limits, time scaling, bad input.

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/trajectory/trajectory.hpp"
#include "support.hpp"

using namespace armcap;

namespace {

TrajectorySpec spec_of(TrajectoryProfile profile, std::vector<std::vector<double>> waypoints,
                       std::vector<double> durations, int samples = 401) {
  TrajectorySpec s;
  s.profile = profile;
  s.waypoints = std::move(waypoints);
  s.durations = std::move(durations);
  s.samples_per_segment = samples;
  return s;
}

// q̇ and q̈ against central differences of the profile's own q (h = 1e-6 s), away from the
// instants in `corners` where q̈ jumps (the ends of a trapezoid's blends).
template <typename Profile>
void check_derivatives(const Profile& at, double T, std::vector<double> corners = {}) {
  const double h = 1e-6;
  for (int k = 1; k < 50; ++k) {
    const double t = T * k / 50.0;
    if (std::any_of(corners.begin(), corners.end(),
                    [&](double c) { return std::abs(t - c) < 3 * h; }))
      continue;
    const ProfilePoint p = at(t), plus = at(t + h), minus = at(t - h);
    CHECK(std::abs((plus.q - minus.q) / (2 * h) - p.qd) < 1e-6 * std::max(1.0, std::abs(p.qd)));
    CHECK(std::abs((plus.qd - minus.qd) / (2 * h) - p.qdd) < 1e-6 * std::max(1.0, std::abs(p.qdd)));
  }
}

}  // namespace

TEST_CASE("cubic and quintic: boundary conditions exact, derivatives match differences") {
  const double q0 = 0.3, q1 = -1.2, T = 1.7;
  using RestToRest = ProfilePoint (*)(double, double, double, double);
  for (const RestToRest f : {RestToRest(cubic_profile), RestToRest(quintic_profile)}) {
    const ProfilePoint a = f(q0, q1, T, 0.0), b = f(q0, q1, T, T);
    CHECK(a.q == q0);
    CHECK(b.q == doctest::Approx(q1).epsilon(1e-15));
    CHECK(a.qd == 0.0);
    CHECK(std::abs(b.qd) < 1e-15);
    check_derivatives([&](double t) { return f(q0, q1, T, t); }, T);
  }
  CHECK(quintic_profile(q0, q1, T, 0.0).qdd == 0.0);
  CHECK(std::abs(quintic_profile(q0, q1, T, T).qdd) < 1e-14);
  // Corke's jtraj quintic peaks at 15/8 |Δq| / T at mid-time.
  CHECK(std::abs(quintic_profile(q0, q1, T, T / 2).qd) ==
        doctest::Approx(1.875 * 1.5 / T).epsilon(1e-14));
  CHECK(std::abs(cubic_profile(q0, q1, T, T / 2).qd) ==
        doctest::Approx(1.5 * 1.5 / T).epsilon(1e-14));
}

TEST_CASE("cubic and quintic with given boundary velocities and accelerations") {
  const double q0 = 0.3, q1 = -1.2, T = 1.7;
  const SegmentBoundary b{0.8, -0.5, 2.0, -1.5};
  const ProfilePoint c0 = cubic_profile(q0, q1, T, 0.0, b), c1 = cubic_profile(q0, q1, T, T, b);
  CHECK(c0.q == q0);
  CHECK(c0.qd == b.v0);
  CHECK(c1.q == doctest::Approx(q1).epsilon(1e-14));
  CHECK(c1.qd == doctest::Approx(b.v1).epsilon(1e-14));
  const ProfilePoint p0 = quintic_profile(q0, q1, T, 0.0, b), p1 = quintic_profile(q0, q1, T, T, b);
  CHECK(p0.q == q0);
  CHECK(p0.qd == b.v0);
  CHECK(p0.qdd == b.a0);
  CHECK(p1.q == doctest::Approx(q1).epsilon(1e-14));
  CHECK(p1.qd == doctest::Approx(b.v1).epsilon(1e-14));
  CHECK(p1.qdd == doctest::Approx(b.a1).epsilon(1e-13));
  check_derivatives([&](double t) { return cubic_profile(q0, q1, T, t, b); }, T);
  check_derivatives([&](double t) { return quintic_profile(q0, q1, T, t, b); }, T);
  // Zero boundaries are the rest-to-rest profiles.
  for (double t = 0.0; t <= T; t += T / 7) {
    CHECK(quintic_profile(q0, q1, T, t, {}).q == doctest::Approx(quintic_profile(q0, q1, T, t).q));
    CHECK(cubic_profile(q0, q1, T, t, {}).qd == doctest::Approx(cubic_profile(q0, q1, T, t).qd));
  }
  // Through a via point with its velocity given, the velocity is continuous and the
  // acceleration too when it is given as well; re-timing by k scales them by 1/k and 1/k².
  TrajectorySpec via = spec_of(TrajectoryProfile::Quintic, {{0.0}, {1.0}, {0.5}}, {1.0, 0.8}, 101);
  via.velocities = {{0.0}, {0.9}, {0.0}};
  via.accelerations = {{0.0}, {-0.4}, {0.0}};
  for (const double k : {1.0, 2.0}) {
    const TrajectorySamples s = sample_trajectory(via, nullptr, k);
    CHECK(s.q(0, 100) == doctest::Approx(1.0));
    CHECK(s.qd(0, 100) == doctest::Approx(0.9 / k));
    CHECK(s.qdd(0, 100) == doctest::Approx(-0.4 / (k * k)));
  }
}

TEST_CASE("trapezoidal: never beyond its limits, and on them for the slowest joint") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2.0, 2.0), pos(0.2, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double q0 = u(rng), q1 = u(rng), vmax = pos(rng), amax = pos(rng);
    const TrapezoidalProfile p = TrapezoidalProfile::fastest(q0, q1, vmax, amax);
    CHECK(p.at(0).q == q0);
    CHECK(p.at(p.T).q == doctest::Approx(q1).epsilon(1e-12));
    double peak_v = 0, peak_a = 0;
    for (int k = 0; k <= 1000; ++k) {
      const ProfilePoint x = p.at(p.T * k / 1000.0);
      peak_v = std::max(peak_v, std::abs(x.qd));
      peak_a = std::max(peak_a, std::abs(x.qdd));
    }
    CHECK(peak_v <= vmax * (1 + 1e-12));
    CHECK(peak_a == doctest::Approx(amax).epsilon(1e-12));
    if (std::abs(q1 - q0) > vmax * vmax / amax)
      CHECK(peak_v == doctest::Approx(vmax).epsilon(1e-9));
    check_derivatives([&](double t) { return p.at(t); }, p.T, {p.tb, p.T - p.tb});
    // Synchronized to a longer time, still within both limits.
    const TrapezoidalProfile slow = TrapezoidalProfile::synchronized(q0, q1, 1.5 * p.T, amax);
    CHECK(slow.at(slow.T).q == doctest::Approx(q1).epsilon(1e-12));
    CHECK(std::abs(slow.at(slow.T / 2).qd) <= vmax * (1 + 1e-12));
  }
}

TEST_CASE("limit-timed trapezoids: the slowest joint sets the time, the others finish with it") {
  TrajectorySpec s;
  s.profile = TrajectoryProfile::Trapezoidal;
  s.waypoints = {{0.0, 0.0}, {2.0, 0.5}};
  s.max_velocity = {1.0};
  s.max_acceleration = {2.0};
  s.samples_per_segment = 2001;
  const TrajectorySamples t = sample_trajectory(s);
  // Joint 1: 2 rad at 1 rad/s, 2 rad/s²: T = 2/1 + 1/2 = 2.5 s.
  CHECK(t.duration == doctest::Approx(2.5).epsilon(1e-14));
  const Eigen::Index last = t.t.size() - 1;
  CHECK(t.q(0, last) == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(t.q(1, last) == doctest::Approx(0.5).epsilon(1e-12));
  const TrajectorySummary peak = summarize(t);
  CHECK(peak.peak_speed(0) == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(peak.peak_speed(1) < 1.0);
  CHECK(peak.peak_acceleration.maxCoeff() <= 2.0 * (1 + 1e-12));
}

TEST_CASE(
    "via points: rest at every via for the segment profiles, continuous q̇ and q̈ for the spline") {
  const std::vector<std::vector<double>> wps = {
      {0.0}, {1.0}, {0.4}, {0.4}, {-0.5}};  // includes a hold
  const std::vector<double> durations = {1.0, 0.7, 0.5, 1.2};
  for (const auto profile :
       {TrajectoryProfile::Cubic, TrajectoryProfile::Quintic, TrajectoryProfile::Trapezoidal}) {
    const TrajectorySamples t = sample_trajectory(spec_of(profile, wps, durations));
    for (std::size_t s = 0; s < 4; ++s) {
      const Eigen::Index k = static_cast<Eigen::Index>(400 * (s + 1));
      CHECK(t.q(0, k) == doctest::Approx(wps[s + 1][0]).epsilon(1e-12));
      CHECK(std::abs(t.qd(0, k)) < 1e-12);
    }
  }
  const TrajectorySamples sp =
      sample_trajectory(spec_of(TrajectoryProfile::Spline, wps, durations));
  CHECK(std::abs(sp.qd(0, 0)) < 1e-12);
  CHECK(std::abs(sp.qd(0, sp.t.size() - 1)) < 1e-12);
  for (std::size_t s = 0; s < 4; ++s)
    CHECK(sp.q(0, static_cast<Eigen::Index>(400 * (s + 1))) ==
          doctest::Approx(wps[s + 1][0]).epsilon(1e-12));
  // Continuity at a via point: the change across it from the neighboring samples shrinks with
  // the sample spacing for a continuous quantity and stays for a jump (the rest-to-rest cubic's
  // q̈, the negative control).
  const auto jump = [&](TrajectoryProfile profile, int per,
                        const Eigen::MatrixXd TrajectorySamples::*what) {
    const TrajectorySamples t = sample_trajectory(spec_of(profile, wps, durations, per));
    const Eigen::Index k = per - 1;  // the first via point
    return std::abs((t.*what)(0, k + 1) - (t.*what)(0, k - 1));
  };
  for (const auto what : {&TrajectorySamples::qd, &TrajectorySamples::qdd})
    CHECK(jump(TrajectoryProfile::Spline, 4001, what) <
          0.2 * jump(TrajectoryProfile::Spline, 401, what) + 1e-12);
  CHECK(jump(TrajectoryProfile::Cubic, 4001, &TrajectorySamples::qdd) >
        0.9 * jump(TrajectoryProfile::Cubic, 401, &TrajectorySamples::qdd));
  // Spline derivatives against differences of its own positions.
  const Eigen::Index k = 600;
  const double h = sp.t(k + 1) - sp.t(k);
  CHECK(std::abs((sp.q(0, k + 1) - sp.q(0, k - 1)) / (2 * h) - sp.qd(0, k)) < 1e-4);
}

TEST_CASE("time scaling by k divides velocities by k and accelerations by k²") {
  for (const auto profile :
       {TrajectoryProfile::Quintic, TrajectoryProfile::Trapezoidal, TrajectoryProfile::Spline}) {
    const auto s = spec_of(profile, {{0.0, 1.0}, {1.0, -0.5}, {0.2, 0.0}}, {1.0, 2.0}, 51);
    const TrajectorySamples a = sample_trajectory(s), b = sample_trajectory(s, nullptr, 2.5);
    CHECK(b.duration == doctest::Approx(2.5 * a.duration).epsilon(1e-14));
    CHECK((b.q - a.q).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((2.5 * b.qd - a.qd).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((6.25 * b.qdd - a.qdd).cwiseAbs().maxCoeff() < 1e-11);
  }
}

TEST_CASE("sampling by step, limit checks, and refusals") {
  TrajectorySpec s = spec_of(TrajectoryProfile::Quintic,
                             {{0.0, 0.0, kPi / 2, 0.0}, {0.0, 3.5, kPi / 2, 0.0}}, {2.0});
  s.samples_per_segment.reset();
  s.dt = 0.001;
  const Robot s5 = load_robot(test::source_path("robots/sainsmart_s5.json"));
  // Leaving the position limits is refused unless the task allows it.
  try {
    sample_trajectory(s, &s5);
    FAIL("a motion past the shoulder's 180° was sampled");
  } catch (const InputError& e) {
    CHECK(e.path() == "/trajectory");
    CHECK(std::string(e.what()).find("joint 2 (shoulder)") != std::string::npos);
  }
  s.allow_outside_limits = true;
  const TrajectorySamples t = sample_trajectory(s, &s5);
  CHECK(t.t.size() == 2001);
  CHECK(t.t(2000) == doctest::Approx(2.0));
  REQUIRE(t.first_violation);  // 3.5 rad on the shoulder, whose range ends at 180°
  CHECK(t.first_violation->joint == 1);
  CHECK(t.first_violation->what == "position");
  CHECK(t.first_violation->limit == doctest::Approx(kPi));
  // 3 rad in 0.5 s peaks at 15/8 · 3 / 0.5 = 11.25 rad/s, beyond the DS3218's 0.16 s/60°.
  TrajectorySpec fast = spec_of(TrajectoryProfile::Quintic,
                                {{0.0, 0.0, kPi / 2, 0.0}, {0.0, 3.0, kPi / 2, 0.0}}, {0.5});
  const TrajectorySamples f = sample_trajectory(fast, &s5);
  REQUIRE(f.first_violation);
  CHECK(f.first_violation->what == "velocity");
  CHECK(f.first_violation->limit == doctest::Approx((kPi / 3) / 0.16));
  s.dt = 1e-9;
  CHECK_THROWS_AS(sample_trajectory(s), InputError);
  TrajectorySpec cartesian = s;
  cartesian.space = TrajectorySpace::Cartesian;
  CHECK_THROWS_AS(sample_trajectory(cartesian), InputError);
  CHECK_THROWS_AS(sample_trajectory(spec_of(TrajectoryProfile::Cubic, {{0.0}, {1.0}}, {1.0}), &s5),
                  InputError);
}

TEST_CASE(
    "mstraj: linear segments with parabolic blends, continuous velocity, at rest at the ends") {
  const std::vector<std::vector<double>> w = {{0.0, 1.0}, {0.8, 0.4}, {0.8, -0.2}, {-0.4, 0.3}};
  const std::vector<double> T = {1.0, 0.8, 1.2};
  const double tacc = 0.3;
  TrajectorySpec spec = spec_of(TrajectoryProfile::Blended, w, T);
  spec.samples_per_segment.reset();
  spec.dt = 1e-3;  // a uniform grid that holds the via points' times
  spec.blend_time = tacc;
  const TrajectorySamples s = sample_trajectory(spec);
  CHECK(s.duration == doctest::Approx(3.0 + tacc));
  const Eigen::Index last = s.t.size() - 1;
  for (int j = 0; j < 2; ++j) {
    CAPTURE(j);
    CHECK(s.q(j, 0) == doctest::Approx(w[0][j]));
    CHECK(s.q(j, last) == doctest::Approx(w[3][j]));
    CHECK(s.qd(j, 0) == doctest::Approx(0.0));
    CHECK(s.qd(j, last) == doctest::Approx(0.0));
    // Velocity continuous: no step larger than the acceleration allows over one sample.
    const double h = s.t(1) - s.t(0);
    for (Eigen::Index k = 1; k <= last; ++k)
      CHECK(std::abs(s.qd(j, k) - s.qd(j, k - 1)) <=
            s.qdd.row(j).cwiseAbs().maxCoeff() * h * 1.001);
    // Each segment's middle runs at (w_{i+1} - w_i) / T_i, and each via point is cut by
    // (v_k - v_{k-1}) tacc / 8 at its time.
    double c = 0.5 * tacc;
    std::vector<double> v = {0.0};
    for (std::size_t i = 0; i < 3; ++i) v.push_back((w[i + 1][j] - w[i][j]) / T[i]);
    v.push_back(0.0);
    for (std::size_t i = 0; i <= 3; ++i) {
      const auto at = [&](double t) {
        Eigen::Index k = 0;
        (s.t.array() - t).abs().minCoeff(&k);
        REQUIRE(std::abs(s.t(k) - t) < 1e-9);
        return k;
      };
      CHECK(s.q(j, at(c)) ==
            doctest::Approx(w[i][j] + (v[i + 1] - v[i]) * tacc / 8).epsilon(1e-12));
      if (i < 3) {
        CHECK(s.qd(j, at(c + 0.5 * T[i])) == doctest::Approx(v[i + 1]).epsilon(1e-12));
        c += T[i];
      }
    }
  }
  // Derivatives against differences of the samples, away from the blends' acceleration steps.
  const double h = s.t(1) - s.t(0);
  for (Eigen::Index k = 1; k < last; ++k) {
    if ((s.qdd.col(k + 1) - s.qdd.col(k - 1)).cwiseAbs().maxCoeff() > 1e-9) continue;
    CHECK(((s.q.col(k + 1) - s.q.col(k - 1)) / (2 * h) - s.qd.col(k)).cwiseAbs().maxCoeff() < 1e-9);
  }
  spec.blend_time = 0.9;  // longer than the 0.8 s segment
  CHECK_THROWS_AS(sample_trajectory(spec), InputError);
}
