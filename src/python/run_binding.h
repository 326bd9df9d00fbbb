// run(scenario, out=None): one episode from Python, the same run_episode as `arena run`, with the
// allocators registered from Python known to it. The GIL is released while the episode runs, so
// robot threads can take it to call a Python allocator.
#pragma once

#include <pybind11/pybind11.h>

namespace garcia::python {

namespace py = pybind11;

// Adds run(), the Run class it returns, run_dependent_fields(), without_run_dependent() and
// TRAJECTORY_COLUMNS to the module.
void bind_run(py::module_& m);

}  // namespace garcia::python
