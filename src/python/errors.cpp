// The library's errors raised in Python: each InputError with the file and the JSON Pointer of
// the value (or the keyword it came from), each NoAnswerError as armcap.NoAnswer.

#include "errors.hpp"

#include <new>
#include <string>

#include "armcap/core/error.hpp"

namespace armcap::python {

namespace py = pybind11;

namespace {

// The exception types, created once at import and kept for the interpreter's life.
PyObject* input_error_type = nullptr;
PyObject* no_answer_type = nullptr;

py::object text_or_none(const std::string& s) {
  return s.empty() ? py::object(py::none()) : py::object(py::str(s));
}

void raise_input_error(const std::string& what, const std::string& file, const std::string& pointer,
                       const std::string& message) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(what);
  error.attr("file") = text_or_none(file);
  error.attr("pointer") = text_or_none(pointer);
  error.attr("message") = message;
  PyErr_SetObject(input_error_type, error.ptr());
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ArgumentError& e) {
    // The library names its parameter ("time_scale"), which is the keyword's name.
    raise_input_error(e.argument() + ": " + e.message(), "", e.argument(), e.message());
  } catch (const InputError& e) {
    raise_input_error(e.what(), e.file(), e.path(), e.message());
  } catch (const NoAnswerError& e) {
    PyErr_SetString(no_answer_type, e.what());
  }
}

}  // namespace

void add_errors(py::module_& m) {
  input_error_type = PyErr_NewExceptionWithDoc(
      "armcap.InputError",
      "Bad input (the program's exit 2): an unreadable file, malformed JSON, URDF or MJCF, a unit\n"
      "or a value out of range. Attributes: file (the file, or None where the value came from a\n"
      "keyword), pointer (the value's JSON Pointer in the file, the XML element, or the\n"
      "keyword's name; None where the whole file is at fault) and message (without them).",
      PyExc_ValueError, nullptr);
  no_answer_type = PyErr_NewExceptionWithDoc(
      "armcap.NoAnswer",
      "A well-formed question without an answer (the program's exit 3): a target out of reach,\n"
      "an arm that cannot hold even no payload along the motion, no servo of the catalog that\n"
      "fits a joint.",
      PyExc_Exception, nullptr);
  if (!input_error_type || !no_answer_type) throw py::error_already_set();
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("NoAnswer", py::handle(no_answer_type));
  py::register_exception_translator(translate);
}

}  // namespace armcap::python
