#pragma once
// The analyses as module functions (analyses.cpp) and the sweep's (sweeps.cpp).

#include <pybind11/pybind11.h>

namespace armcap::python {

/// payload, size, power, thermal, thermal_fit, timing, spec, dynamics, trajectory, workspace,
/// report.
void add_analyses(pybind11::module_& m);
/// sweep (an iterator of designs) and pareto.
void add_sweeps(pybind11::module_& m);

}  // namespace armcap::python
