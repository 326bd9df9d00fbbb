#include "python/json_bridge.h"

namespace garcia::python {

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::object to_python(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json from_python(const py::handle& o, const std::string& what) {
  // json.dumps calls `default` for what it cannot write itself: NumPy scalars and arrays become
  // Python numbers and lists (.tolist()), anything else is a TypeError naming the type.
  py::cpp_function as_plain([what](py::handle v) -> py::object {
    if (py::hasattr(v, "tolist") && py::hasattr(v, "dtype")) return v.attr("tolist")();
    throw py::type_error(what + ": a " + std::string(py::str(v.get_type().attr("__name__"))) +
                         " is not JSON (use dict, list, str, int, float, bool or None)");
  });
  const std::string text = py::str(py::module_::import("json").attr("dumps")(
      o, py::arg("default") = as_plain, py::arg("allow_nan") = false));
  return nlohmann::json::parse(text);
}

}  // namespace garcia::python
