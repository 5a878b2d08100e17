#pragma once
// The payload an arm carries while it moves, as ISO 9283 tests a robot: along a stated test
// motion at a stated share of its speed, with the accelerations fixed before the payload is.

#include <string>

#include "armcap/dynamics/model.hpp"
#include "armcap/model/torque_limits.hpp"
#include "armcap/trajectory/trajectory.hpp"

namespace armcap {

/// ISO 9283's middle test speed, 50 % of rated: the test motion runs at this share of each
/// joint's max speed and of the acceleration the whole arm reaches on it unloaded.
inline constexpr double kDynamicPayloadFraction = 0.5;
/// The share of each joint's range the test motion sweeps (less where a limit is nearer).
inline constexpr double kDynamicTestRangeShare = 0.5;
/// Samples of the test motion: odd, so that its middle, the worst static pose, is one.
inline constexpr int kDynamicTestSamples = 401;

/// The datasheet's test motion: one straight joint-space line through `pose` (the rated
/// payload's worst pose, at its middle), each joint over kDynamicTestRangeShare of its range
/// centred there, or less where a limit is nearer (a joint at a limit stays still), timed by one
/// trapezoid of the line's coordinate: cruising at kDynamicPayloadFraction of the max speed of
/// the joint that allows least (where no moving joint gives one, of the speed at which the
/// unloaded arm cruising along the line reaches a limit), and accelerating at
/// kDynamicPayloadFraction of the largest acceleration with which the unloaded arm stays within
/// every limit along it (bisection on full inverse dynamics).
struct DynamicTestMotion {
  TrajectorySamples samples;
  std::string reason;  // why there is none: no joint moves, or the arm cannot make it unloaded
};
DynamicTestMotion dynamic_test_motion(const DynamicsModel& model, const TorqueLimits& limits,
                                      const JointVector& pose, const JointVector& max_speed);

/// One sentence that says what the dynamic payload is, for the datasheet beside its figure.
inline constexpr const char* kDynamicPayloadDefinition =
    "carried along a test motion through the rated payload's worst pose: every joint over half "
    "its range on one straight line (less where a limit is nearer), at 50 % of its max speed "
    "(of the unloaded arm's, where no joint gives one) and at 50 % of the acceleration the "
    "unloaded arm reaches on that line (ISO 9283's 50 %), "
    "so at most the rated (peak) payload";

}  // namespace armcap
