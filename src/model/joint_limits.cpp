#include "armcap/model/joint_limits.hpp"

#include <cmath>
#include <sstream>

#include "armcap/core/units.hpp"

namespace armcap {

namespace {

std::string degrees(double rad) {
  std::ostringstream s;
  s.precision(4);
  s << rad * 180.0 / kPi << "°";
  return s.str();
}

std::string millimeters(double m) {
  std::ostringstream s;
  s.precision(4);
  s << m * 1e3 << " mm";
  return s.str();
}

}  // namespace

std::vector<OutsideLimits> joints_outside_limits(const Robot& robot, const JointVector& q) {
  std::vector<OutsideLimits> out;
  for (int i = 0; i < robot.dof() && i < q.size(); ++i) {
    const JointLimits& l = robot.joint(i).limits;
    const double v = q(i);
    // Within the rounding of a value written out and read back (1e-12 rad or m), as the
    // sampled motion is checked (trajectory's check_joint_limits).
    if (l.continuous || (v >= l.lower - 1e-12 && v <= l.upper + 1e-12)) continue;
    const double as_degrees = v * kPi / 180.0;
    const bool revolute = robot.joint(i).type == JointType::Revolute;
    out.push_back(
        {i, v, l.lower, l.upper, revolute && as_degrees >= l.lower && as_degrees <= l.upper});
  }
  return out;
}

std::string outside_limits_text(const Robot& robot, const OutsideLimits& o) {
  const JointDescription& j = robot.joint(o.joint);
  std::ostringstream s;
  s.precision(6);
  s << "joint " << o.joint + 1 << " (" << j.name << ") at ";
  if (j.type == JointType::Revolute)
    s << o.value << " rad = " << degrees(o.value) << " is outside its limits [" << degrees(o.lower)
      << ", " << degrees(o.upper) << "]";
  else
    s << millimeters(o.value) << " is outside its limits [" << millimeters(o.lower) << ", "
      << millimeters(o.upper) << "]";
  return s.str();
}

std::vector<std::string> outside_limits_warnings(const Robot& robot, const JointVector& q,
                                                 bool degrees, const std::string& option,
                                                 const std::string& degrees_hint) {
  std::vector<std::string> out;
  for (const OutsideLimits& o : joints_outside_limits(robot, q)) {
    std::string w = option + ": " + outside_limits_text(robot, o);
    if (o.degrees_likely && !degrees)
      w += "; plain numbers are radians: were degrees meant? " + degrees_hint;
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace armcap
