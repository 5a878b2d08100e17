// The Python module armcap: the library's models, kernels and analyses, each analysis returning
// the dict its command's --json prints.

#include <pybind11/pybind11.h>

#include "analyses.hpp"
#include "armcap/version.hpp"
#include "errors.hpp"
#include "models.hpp"

PYBIND11_MODULE(armcap, m) {
  m.doc() =
      "armcap: what a serial robot arm can really do. Where it reaches, what torque every joint\n"
      "needs along a motion, the largest payload its servos carry, which servo each joint\n"
      "should get, what current they draw, how hot they run, how fast the arm can move.\n\n"
      "load_robot and load_task read the program's files (JSON, URDF, MJCF); Robot's kernels\n"
      "take NumPy arrays (SI: m, rad, kg, N·m) of one state (n,) or N states (N, n); each\n"
      "analysis (payload, size, power, thermal, timing, spec, dynamics, trajectory, workspace,\n"
      "report, sweep, pareto) takes the program's options as keywords and returns the dict its\n"
      "command's --json prints. Errors: InputError (bad input) and NoAnswer (no answer).";
  m.attr("__version__") = armcap::kVersion;
  armcap::python::add_errors(m);
  armcap::python::add_models(m);
  armcap::python::add_analyses(m);
  armcap::python::add_sweeps(m);
}
