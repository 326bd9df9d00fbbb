// Python objects <-> nlohmann::json, through Python's own json module (dumps / loads), so a
// dict reaches the C++ parsers exactly as the same JSON in a file would: same fields, same
// errors. NumPy scalars and arrays are taken as the numbers and lists they hold.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace garcia::python {

namespace py = pybind11;

// A JSON document as Python objects (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::json& j);
py::object to_python(const nlohmann::ordered_json& j);  // keys in the document's order
// A Python object as JSON. Raises TypeError (via py::error_already_set) naming `what` for an
// object that is not JSON (a set, a function), ValueError for NaN or infinity.
nlohmann::json from_python(const py::handle& o, const std::string& what);

}  // namespace garcia::python
