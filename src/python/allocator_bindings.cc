#include "python/allocator_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/allocate_once.h"
#include "alloc/registry.h"
#include "python/json_bridge.h"
#include "python/python_registry.h"

namespace garcia::python {

namespace {

using Matrix = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The built-ins, the plugins at `plugins` and every allocator registered from Python.
void fill(alloc::AllocatorRegistry& reg, const std::vector<std::string>& plugins) {
  for (const std::string& p : plugins) reg.load_plugin(p);
  add_python_allocators(reg);
}

alloc::CostMatrix to_costs(const Matrix& costs) {
  if (costs.ndim() != 2)
    throw std::invalid_argument("allocate: costs must be a 2-D matrix (robots x targets), got " +
                                std::to_string(costs.ndim()) + " dimensions");
  alloc::CostMatrix c(static_cast<int>(costs.shape(0)), static_cast<int>(costs.shape(1)));
  if (costs.size() > 0)
    std::memcpy(c.row(0).data(), costs.data(),  // both row-major and contiguous
                static_cast<std::size_t>(costs.size()) * sizeof(double));
  return c;
}

}  // namespace

void bind_allocators(py::module_& m) {
  m.def("register_allocator", &register_python_allocator, py::arg("name"), py::arg("f"),
        py::arg("description") = "",
        "Register f(costs) -> assignment under `name`: costs is a robots x targets float64 "
        "NumPy array, the assignment a sequence of target indices, one per robot, -1 for none. "
        "Every robot of a run() whose scenario names it calls f (one at a time, holding the "
        "GIL); allocate() and list_allocators() see it too. An exception in f, or a wrong "
        "answer (wrong length, an index out of range, a target twice), ends that robot's round "
        "with a recorded failure (outcome no_decision) naming it.");
  m.def("unregister_allocator", &unregister_python_allocator, py::arg("name"),
        "Forget an allocator registered from Python; False when none has that name.");
  m.def(
      "list_allocators",
      [](const std::vector<std::string>& plugins) {
        alloc::AllocatorRegistry reg;
        fill(reg, plugins);
        py::list out;
        for (const alloc::AllocatorInfo& i : reg.list()) {
          py::dict d;
          d["name"] = i.name;
          d["description"] = i.description;
          d["kind"] = alloc::kind_of(i);
          d["source"] = i.source;  // built-in, in-process (Python) or the plugin's path
          out.append(d);
        }
        return out;
      },
      py::arg("plugins") = std::vector<std::string>{},
      "Every allocator a scenario may name: dicts {name, description, kind, source}; the "
      "built-ins, then the plugins at `plugins`, then those registered from Python.");
  m.def(
      "allocate",
      [](const std::string& name, const Matrix& costs, std::uint64_t seed, bool tiebreak,
         const std::map<std::string, std::string>& params,
         const std::vector<std::string>& plugins) {
        alloc::AllocatorRegistry reg;
        fill(reg, plugins);
        alloc::AllocateRequest r;
        r.allocator = name;
        r.costs = to_costs(costs);
        r.params = params;
        if (tiebreak)
          r.tiebreak_seed = seed;
        else
          r.tiebreak_seed.reset();
        nlohmann::ordered_json j;
        {
          py::gil_scoped_release nogil;  // a Python allocator takes it back to run
          j = alloc::allocate_once(reg, r);
        }
        return to_python(j);
      },
      py::arg("name"), py::arg("costs"), py::arg("seed") = 1, py::arg("tiebreak") = true,
      py::arg("params") = std::map<std::string, std::string>{},
      py::arg("plugins") = std::vector<std::string>{},
      "Run one allocator on a cost matrix (robots x targets), as `arena allocate --allocator "
      "NAME --costs FILE --seed SEED [--no-tiebreak] [--param k=v] [--allocator-plugin P]`: "
      "returns the same dict {allocator, assignment, valid, cost, solve_ms, robots, targets, "
      "tiebreak, ...}. Raises ValueError for an unknown name, bad params or a non-finite cost.");
}

}  // namespace garcia::python
