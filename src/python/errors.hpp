#pragma once
// armcap's errors as Python exceptions: InputError (the program's exit 2) and NoAnswer (exit 3).

#include <pybind11/pybind11.h>

namespace armcap::python {

/// Defines armcap.InputError and armcap.NoAnswer in `m` and translates the library's errors to
/// them wherever a binding throws one.
void add_errors(pybind11::module_& m);

}  // namespace armcap::python
