#pragma once
// Values given as text on a command line or as a Python keyword: lists of numbers, one value
// per joint, quantities with their units. The same parsing and the same messages for both, each
// error an InputError naming the option (`--payload`) as its place.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "armcap/core/units.hpp"
#include "armcap/model/robot.hpp"

namespace armcap {

/// A comma-separated list of plain numbers ("30,45,60,0"); `option` names it in errors.
Eigen::VectorXd parse_number_list(const std::string& text, const char* option);

/// What a per-joint option holds, which sets the dimension of each value by the joint's type.
enum class JointQuantity {
  Position,      // rad or m
  Rate,          // rad/s or m/s
  Acceleration,  // rad/s² or m/s²
  Effort,        // N·m or N
};

/// One joint value: a plain number is SI (rad, rad/s, ...; m, m/s, ... for a prismatic joint),
/// or degrees (deg/s, deg/s²) for a revolute joint's position, rate or acceleration with
/// `degrees`; text with a unit ("1 deg", "30 deg/s", "2 mm", "15 kgf*cm") is converted.
double parse_joint_value(const std::string& text, JointType type, bool degrees, const char* option,
                         JointQuantity kind = JointQuantity::Position);

/// One value per joint, each as parse_joint_value reads it.
JointVector parse_joint_list(const std::string& text, const Robot& robot, bool degrees,
                             const char* option, JointQuantity kind = JointQuantity::Position);

/// A single quantity: a plain SI number or "VALUE UNIT".
double parse_quantity_argument(const std::string& text, Dimension dim, const char* option);

/// One value for every joint (an angle for a revolute joint, a length for a prismatic one, as
/// parse_joint_value reads it) or a list of one per joint: an accuracy's joint resolution. Empty:
/// each joint's servo's own resolution (InputError at `option` where one gives none).
JointVector parse_joint_resolution(const std::string& text, const Robot& robot, bool degrees,
                                   const char* option);

/// A tool twist: vx,vy,vz (m/s) alone, or with ωx,ωy,ωz (rad/s; deg/s with `degrees`); each may
/// carry its unit ("5 cm/s").
Eigen::VectorXd parse_twist_argument(const std::string& text, bool degrees, const char* option);

/// A payload's mass: a plain number of kg or "VALUE UNIT", from 0 to 10^4 kg.
double parse_payload_argument(const std::string& text, const char* option);
/// A sag tolerance (spec's held_within): a length above 0 and at most 1 m.
double sag_tolerance_argument(const std::string& text, const char* option);

/// A time span above zero: a plain number of seconds or "VALUE UNIT".
double parse_duration_argument(const std::string& text, const char* option);

/// Which part of a sweep a run takes: the `index`-th (0-based) of `count` shards.
struct ShardArgument {
  std::size_t index = 0, count = 1;
};
/// "K/N", shard K (from 1) of N, 1 ≤ K ≤ N ≤ 10^6.
ShardArgument parse_shard_argument(const std::string& text, const char* option);

/// A comma-separated list of `count` quantities of one dimension ("126 mm,0,0"): plain numbers
/// are SI, times `plain_scale` (an option such as ik's --units may say what they are).
Eigen::VectorXd parse_quantity_list(const std::string& text, Dimension dim, int count,
                                    const char* option, double plain_scale = 1.0);
/// A list with one dimension per element (a twist: three velocities, three angular rates);
/// plain numbers are SI times the element's `plain_scales` entry (1 when it has none).
Eigen::VectorXd parse_quantity_list(const std::string& text, const std::vector<Dimension>& dims,
                                    const char* option,
                                    const std::vector<double>& plain_scales = {});

}  // namespace armcap
