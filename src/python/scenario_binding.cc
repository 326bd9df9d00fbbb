#include "python/scenario_binding.h"

#include <string>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/network_check.h"
#include "episode/scenario_json.h"
#include "physics/scene_builder.h"
#include "python/json_bridge.h"
#include "python/python_registry.h"

namespace garcia::python {

namespace {

bool is_path(const py::handle& o) {
  return py::isinstance<py::str>(o) ||
         py::isinstance(o, py::module_::import("os").attr("PathLike"));
}

std::string path_of(const py::handle& o) {
  return py::str(py::module_::import("os").attr("fspath")(o));
}

}  // namespace

episode::Scenario scenario_of(const py::handle& scenario) {
  if (py::isinstance<py::dict>(scenario))
    return episode::parse_scenario(from_python(scenario, "scenario"));
  if (is_path(scenario)) return episode::load_scenario_file(path_of(scenario));
  throw py::type_error("scenario: expected a dict or a path to a scenario JSON file, got a " +
                       std::string(py::str(scenario.get_type().attr("__name__"))));
}

py::object scenario_dict(const episode::Scenario& s) {
  return to_python(episode::to_json(s));
}

void bind_scenarios(py::module_& m) {
  m.def(
      "load_scenario",
      [](const py::object& path) {
        if (!is_path(path))
          throw py::type_error("load_scenario: expected a path (str or os.PathLike)");
        return scenario_dict(episode::load_scenario_file(path_of(path)));
      },
      py::arg("path"),
      "Read a scenario JSON file; returns its full form as a dict (every field written out). "
      "Raises ValueError naming the field for a bad scenario, as `arena run` reports it.");
  m.def(
      "default_scenario", [] { return scenario_dict(episode::default_scenario()); },
      "The built-in default scenario (`arena run` with no file) as a dict.");
  m.def(
      "check_scenario",
      [](const py::object& scenario) {
        const episode::Scenario s = scenario_of(scenario);
        episode::Catalog catalog = episode::builtin_catalog(default_models_dir());
        for (const std::string& name : python_allocator_names()) catalog.allocators.push_back(name);
        episode::check_against(s, catalog);
        episode::check_network(s);
        return scenario_dict(s);
      },
      py::arg("scenario"),
      "Check a scenario (dict or path) as run() would before it starts: fields, names (allocators "
      "registered from Python included), cells against the arena, the network. Returns its full "
      "form as a dict; raises ValueError naming the field.");
}

}  // namespace garcia::python
