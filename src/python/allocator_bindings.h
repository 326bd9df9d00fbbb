// Allocators from Python: register_allocator / unregister_allocator (python_registry.h),
// list_allocators() and allocate(name, costs) on a NumPy matrix, which returns the document
// `arena allocate` prints (allocate_once.h), computed the same way.
#pragma once

#include <pybind11/pybind11.h>

namespace garcia::python {

namespace py = pybind11;

void bind_allocators(py::module_& m);

}  // namespace garcia::python
