#pragma once
// What the programs that check armcap against another engine (tests/dart/, tests/mujoco/) share:
// the measure of a difference, and the file's text as the engine is given it.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace armcap::engine_check {

/// The tolerance of every agreement, and the number of random states compared.
inline constexpr double kTolerance = 1e-9;
inline constexpr int kStates = 500;

/// |a − b| relative to b, or absolute where |b| < 1.
inline double relative(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::abs(b));
}

inline std::string file_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A URDF's text without its <visual> and <collision> elements: the engines load the meshes
/// they name and refuse the file when they are absent (vendors' package:// paths), while the
/// kinematics and inertias, all that is compared, are untouched.
inline std::string without_geometry(const std::string& urdf) {
  static const std::regex geometry(R"(<(visual|collision)[\s>][\s\S]*?</\1>)");
  return std::regex_replace(urdf, geometry, "");
}

}  // namespace armcap::engine_check
