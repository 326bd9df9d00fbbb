// The allocators registered from Python (register_allocator), for the whole process. Each
// registry the package builds (allocate(), list_allocators()) and each run() gets them beside
// the built-ins, so a scenario names one as it names a plugin's. Call everything with the GIL
// held: it guards the list.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "alloc/registry.h"
#include "episode/episode.h"

namespace garcia::python {

namespace py = pybind11;

// Registers `f` (a callable) under `name`. Raises ValueError for an empty name or one taken by a
// built-in or an earlier registration, TypeError when `f` is not callable.
void register_python_allocator(const std::string& name, py::object f,
                               const std::string& description);
// Forgets `name`; false when no Python allocator has it. Runs already started keep theirs.
bool unregister_python_allocator(const std::string& name);
std::vector<std::string> python_allocator_names();  // in registration order
// Each registered allocator as the episode takes it (options.allocators).
std::vector<episode::InProcessAllocator> python_allocators();
// Adds every registered allocator to `registry`.
void add_python_allocators(alloc::AllocatorRegistry& registry);
// Drops every registration (the module does it at interpreter exit, while Python still runs).
void clear_python_allocators();

}  // namespace garcia::python
