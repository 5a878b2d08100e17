#pragma once
// Python values in and out of the library: JSON documents as dicts and lists, keyword values as
// the text the command line would give, paths as strings.

#include <pybind11/pybind11.h>

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace armcap::python {

namespace py = pybind11;

/// A JSON document as Python values: objects as dicts, arrays as lists, numbers as int or float
/// (not finite: None, as the program prints null), text as str (bytes that are not UTF-8 as
/// U+FFFD, as the program prints them).
py::object to_python(const nlohmann::json& value);

/// A keyword's value as the command line's text for the same option: a str as given, a number
/// in full precision ("0.25" for 0.25), a sequence (list, tuple, NumPy array) joined by commas.
/// InputError naming `keyword` for anything else.
std::string option_text(const py::handle& value, const char* keyword);
/// The same, or nothing for None.
std::optional<std::string> optional_text(const py::handle& value, const char* keyword);

/// A path: str or os.PathLike.
std::string path_text(const py::handle& value, const char* keyword);
/// One path or a sequence of them.
std::vector<std::string> path_list(const py::handle& value, const char* keyword);

/// An integer keyword within [lo, hi], as the command line checks its option.
long long integer_option(const py::handle& value, const char* keyword, long long lo, long long hi);
/// A number keyword within [lo, hi].
double number_option(const py::handle& value, const char* keyword, double lo, double hi);
/// A keyword whose value is one of `choices`.
std::string choice_option(const py::handle& value, const char* keyword,
                          std::initializer_list<const char*> choices);

}  // namespace armcap::python
