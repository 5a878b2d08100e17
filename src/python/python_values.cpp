// Conversions between Python values and the library's.

#include "python_values.hpp"

#include <cmath>

#include "armcap/core/error.hpp"

namespace armcap::python {

py::object to_python(const nlohmann::json& value) {
  using Type = nlohmann::json::value_t;
  switch (value.type()) {
    case Type::null:
    case Type::discarded:
      return py::none();
    case Type::boolean:
      return py::bool_(value.get<bool>());
    case Type::number_integer:
      return py::int_(value.get<std::int64_t>());
    case Type::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case Type::number_float: {
      const double v = value.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::none();
    }
    case Type::string: {
      const auto& s = value.get_ref<const std::string&>();
      PyObject* text = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
      if (!text) throw py::error_already_set();
      return py::reinterpret_steal<py::object>(text);
    }
    case Type::array: {
      py::list list(value.size());
      std::size_t i = 0;
      for (const auto& item : value) list[i++] = to_python(item);
      return list;
    }
    case Type::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) {
        PyObject* k =
            PyUnicode_DecodeUTF8(key.data(), static_cast<Py_ssize_t>(key.size()), "replace");
        if (!k) throw py::error_already_set();
        dict[py::reinterpret_steal<py::object>(k)] = to_python(item);
      }
      return dict;
    }
    case Type::binary:
      break;
  }
  throw std::logic_error("a JSON value of no known type");
}

namespace {

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

// A number's shortest text that reads back as the same double.
std::string number_text(const py::handle& value) {
  const auto object = py::reinterpret_borrow<py::object>(value);
  if (PyIndex_Check(value.ptr())) return py::str(py::int_(object)).cast<std::string>();
  return py::repr(py::float_(object)).cast<std::string>();
}

}  // namespace

std::string option_text(const py::handle& value, const char* keyword) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value))
    throw InputError("", keyword, "takes a value, not True or False");
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
      PyIndex_Check(value.ptr()) ||
      (py::hasattr(value, "__float__") && !py::hasattr(value, "__len__")))
    return number_text(value);
  if (py::hasattr(value, "__iter__")) {
    std::string text;
    bool first = true;
    for (const py::handle item : value) {
      text += (first ? "" : ",") + option_text(item, keyword);
      first = false;
    }
    return text;
  }
  throw InputError(
      "", keyword,
      "takes a number, a string with a unit or a list of them, not a " + type_name(value));
}

std::optional<std::string> optional_text(const py::handle& value, const char* keyword) {
  if (value.is_none()) return std::nullopt;
  return option_text(value, keyword);
}

std::string path_text(const py::handle& value, const char* keyword) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) {
    const py::object p = value.attr("__fspath__")();
    if (py::isinstance<py::str>(p)) return p.cast<std::string>();
  }
  throw InputError("", keyword, "takes a path (str or os.PathLike), not a " + type_name(value));
}

std::vector<std::string> path_list(const py::handle& value, const char* keyword) {
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"))
    return {path_text(value, keyword)};
  std::vector<std::string> paths;
  if (py::hasattr(value, "__iter__"))
    for (const py::handle item : value) paths.push_back(path_text(item, keyword));
  else
    paths.push_back(path_text(value, keyword));
  return paths;
}

long long integer_option(const py::handle& value, const char* keyword, long long lo, long long hi) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw InputError("", keyword, "takes an integer, not a " + type_name(value));
  const auto i = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!i) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow != 0 || v < lo || v > hi)
    throw InputError("", keyword,
                     "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                         py::str(value).cast<std::string>());
  return v;
}

double number_option(const py::handle& value, const char* keyword, double lo, double hi) {
  if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr()) ||
      py::isinstance<py::str>(value))
    throw InputError("", keyword, "takes a number, not a " + type_name(value));
  const double v = value.cast<double>();
  if (!(v >= lo && v <= hi))
    throw InputError("", keyword,
                     "must be from " + number_text(py::float_(lo)) + " to " +
                         number_text(py::float_(hi)) + ", got " + number_text(value));
  return v;
}

std::string choice_option(const py::handle& value, const char* keyword,
                          std::initializer_list<const char*> choices) {
  const std::string v = py::isinstance<py::str>(value) ? value.cast<std::string>() : "";
  std::string names;
  for (const char* c : choices) {
    if (v == c) return v;
    names += (names.empty() ? "" : ", ") + std::string(c);
  }
  throw InputError("", keyword,
                   "must be one of " + names + ", got " + py::repr(value).cast<std::string>());
}

}  // namespace armcap::python
