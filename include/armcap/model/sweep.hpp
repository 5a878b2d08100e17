#pragma once
// A design sweep: every combination of candidate actuators per joint, time scales of the task
// and payload masses, evaluated on one robot and task (SI only).

#include <string>
#include <vector>

namespace armcap {

/// Scale factors for one link's length, by the name of the joint that moves it.
struct LinkAxis {
  std::string joint;
  std::vector<double> factors;
};

struct SweepSpec {
  std::string file;  // where it was loaded from, for messages
  std::string name;
  std::string robot_file, task_file, catalog_file;  // resolved paths
  /// Candidates per joint, in joint order: catalog names.
  std::vector<std::vector<std::string>> actuators;
  std::vector<double> time_scales;  // factors of the task's own timing
  std::vector<double> payloads;     // kg, of the task's payload shape
  std::vector<LinkAxis> links;      // link lengths scaled (link_scaling.hpp's rule)
  /// Whether a design may mix servos described at different voltages (without a supply, each is
  /// taken at its own): by default such a design is infeasible, as no arm has a bus of two
  /// voltages.
  bool allow_mixed_voltages = false;
};

/// The most designs one sweep may enumerate.
inline constexpr double kMaxSweepDesigns = 1e9;

}  // namespace armcap
