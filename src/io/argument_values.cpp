// Values given as text: the command line's options and Python's keywords.

#include "armcap/io/argument_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "armcap/core/error.hpp"

namespace armcap {

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();
  return items;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A plain number, or nullopt when the text carries a unit.
std::optional<double> plain_number(const std::string& text, const char* option) {
  const std::string t = trim(text);
  if (t.empty()) throw InputError("", option, "has an empty value in the list");
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str()) throw InputError("", option, quoted_value(t) + " is not a number");
  if (*end != '\0') return std::nullopt;
  if (!std::isfinite(v)) throw InputError("", option, quoted_value(t) + " is not a finite number");
  return v;
}

double quantity_text(const std::string& text, std::initializer_list<Dimension> dims,
                     const char* option) {
  try {
    return parse_quantity_text(text, dims).si_value;
  } catch (const std::invalid_argument& e) {
    throw InputError("", option, e.what());
  }
}

// A plain number checked against its dimension's accepted range (units.hpp).
double in_range(double si_value, Dimension dim, const char* option) {
  try {
    check_quantity_range(si_value, dim);
  } catch (const std::invalid_argument& e) {
    throw InputError("", option, e.what());
  }
  return si_value;
}

}  // namespace

Eigen::VectorXd parse_number_list(const std::string& text, const char* option) {
  const auto items = split(text);
  if (items.empty()) throw InputError("", option, "needs a comma-separated list of numbers");
  if (items.size() > static_cast<std::size_t>(kMaxJoints))
    throw InputError("", option, "has too many values");
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto n = plain_number(items[i], option);
    if (!n) throw InputError("", option, quoted_value(trim(items[i])) + " is not a number");
    v(static_cast<Eigen::Index>(i)) = *n;
  }
  return v;
}

JointVector parse_joint_list(const std::string& text, const Robot& robot, bool degrees,
                             const char* option, JointQuantity kind) {
  const auto items = split(text);
  if (items.size() != static_cast<std::size_t>(robot.dof()))
    throw InputError("", option,
                     "needs " + std::to_string(robot.dof()) + " values (one per joint of \"" +
                         robot.name() + "\"), got " + std::to_string(items.size()));
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = parse_joint_value(items[static_cast<std::size_t>(i)], robot.joint(i).type, degrees,
                             option, kind);
  return q;
}

double parse_joint_value(const std::string& text, JointType type, bool degrees, const char* option,
                         JointQuantity kind) {
  const bool revolute = type == JointType::Revolute;
  const Dimension dim = [&] {
    switch (kind) {
      case JointQuantity::Rate:
        return revolute ? Dimension::AngularVelocity : Dimension::LinearVelocity;
      case JointQuantity::Acceleration:
        return revolute ? Dimension::AngularAcceleration : Dimension::LinearAcceleration;
      case JointQuantity::Effort:
        return revolute ? Dimension::Torque : Dimension::Force;
      case JointQuantity::Position:
        break;
    }
    return revolute ? Dimension::Angle : Dimension::Length;
  }();
  const bool in_degrees = degrees && revolute && kind != JointQuantity::Effort;
  if (const auto n = plain_number(text, option))
    return in_range(in_degrees ? *n * kPi / 180.0 : *n, dim, option);
  return quantity_text(text, {dim}, option);
}

double parse_quantity_argument(const std::string& text, Dimension dim, const char* option) {
  if (const auto n = plain_number(text, option)) return in_range(*n, dim, option);
  return quantity_text(text, {dim}, option);
}

JointVector parse_joint_resolution(const std::string& text, const Robot& robot, bool degrees,
                                   const char* option) {
  if (text.find(',') != std::string::npos) return parse_joint_list(text, robot, degrees, option);
  JointVector resolution(robot.dof());
  if (text.empty()) {  // the servos' own
    for (int i = 0; i < robot.dof(); ++i) {
      const auto& a = robot.joint(i).actuator;
      if (!a || !a->resolution)
        throw InputError("", option,
                         "joint " + std::to_string(i + 1) + " (" + robot.joint(i).name +
                             ")'s servo gives no resolution in the catalog: give one");
      resolution(i) = *a->resolution;
    }
    return resolution;
  }
  for (int i = 0; i < robot.dof(); ++i)
    resolution(i) = parse_joint_value(text, robot.joint(i).type, degrees, option);
  return resolution;
}

Eigen::VectorXd parse_twist_argument(const std::string& text, bool degrees, const char* option) {
  const double angular = degrees ? kPi / 180.0 : 1.0;
  const Dimension v = Dimension::LinearVelocity, w = Dimension::AngularVelocity;
  // Three values are a linear velocity alone, six add the angular rates.
  if (std::count(text.begin(), text.end(), ',') == 2)
    return parse_quantity_list(text, {v, v, v}, option);
  return parse_quantity_list(text, {v, v, v, w, w, w}, option,
                             {1, 1, 1, angular, angular, angular});
}

double sag_tolerance_argument(const std::string& text, const char* option) {
  const double m = parse_quantity_argument(text, Dimension::Length, option);
  if (!(m > 0.0) || m > 1.0)
    throw InputError("", option,
                     "must be a length above 0 and at most 1 m, got " + quoted_value(text));
  return m;
}

double parse_payload_argument(const std::string& text, const char* option) {
  const double kg = parse_quantity_argument(text, Dimension::Mass, option);
  if (!(kg >= 0.0))
    throw InputError("", option, "must be a mass of 0 or more, got " + quoted_value(text));
  if (kg > 1e4)
    throw InputError("", option, "must be a mass of at most 10^4 kg, got " + quoted_value(text));
  return kg;
}

double parse_duration_argument(const std::string& text, const char* option) {
  const double s = parse_quantity_argument(text, Dimension::Time, option);
  if (!(s > 0.0))
    throw InputError("", option, "must be a positive time, got " + quoted_value(text));
  return s;
}

ShardArgument parse_shard_argument(const std::string& text, const char* option) {
  const std::size_t slash = text.find('/');
  std::size_t k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    n = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("", option, "must be K/N with 1 ≤ K ≤ N, got " + quoted_value(text));
  }
  if (k < 1 || k > n || n > 1'000'000)
    throw InputError("", option, "must be K/N with 1 ≤ K ≤ N ≤ 10^6, got " + quoted_value(text));
  return {k - 1, n};
}

Eigen::VectorXd parse_quantity_list(const std::string& text, Dimension dim, int count,
                                    const char* option, double plain_scale) {
  return parse_quantity_list(text, std::vector<Dimension>(static_cast<std::size_t>(count), dim),
                             option,
                             std::vector<double>(static_cast<std::size_t>(count), plain_scale));
}

Eigen::VectorXd parse_quantity_list(const std::string& text, const std::vector<Dimension>& dims,
                                    const char* option, const std::vector<double>& plain_scales) {
  const auto items = split(text);
  if (items.size() != dims.size())
    throw InputError("", option,
                     "needs " + std::to_string(dims.size()) + " comma-separated values, got " +
                         std::to_string(items.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(dims.size()));
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const double scale = i < plain_scales.size() ? plain_scales[i] : 1.0;
    const auto n = plain_number(items[i], option);
    v(static_cast<Eigen::Index>(i)) =
        n ? in_range(*n * scale, dims[i], option) : quantity_text(items[i], {dims[i]}, option);
  }
  return v;
}

}  // namespace armcap
