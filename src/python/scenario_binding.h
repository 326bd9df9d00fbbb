// Scenarios from Python: a dict with the fields of the JSON file (schemas/scenario.schema.json)
// or a path to such a file, parsed and checked by the same code as `arena run` (scenario_json.h),
// so a bad scenario raises ValueError with the message the command line prints.
#pragma once

#include <pybind11/pybind11.h>

#include "episode/scenario.h"

namespace garcia::python {

namespace py = pybind11;

// A dict (parse_scenario) or a str / os.PathLike path (load_scenario_file). Raises ValueError
// (std::invalid_argument) naming the field, TypeError for anything else.
episode::Scenario scenario_of(const py::handle& scenario);
// The full form of a scenario as a dict: every field written out, as result.json's "scenario".
py::object scenario_dict(const episode::Scenario& s);
// Adds load_scenario, default_scenario and check_scenario to the module.
void bind_scenarios(py::module_& m);

}  // namespace garcia::python
