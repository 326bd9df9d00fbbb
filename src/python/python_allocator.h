// A Python callable f(costs) -> assignment as a centralized allocator. solve() runs on a robot's
// thread: it takes a process-wide lock, then the GIL (so the robots call f one at a time, even
// an f that lets the GIL go), hands f the matrix as a robots x targets float64 NumPy array and
// checks the answer (one target index or -1 per robot, every
// index in range, no target twice). A Python exception or a bad answer becomes a
// std::runtime_error naming the allocator and the problem, which ends that robot's round with a
// recorded failure; the process and the other robots go on.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "alloc/allocator.h"

namespace garcia::python {

namespace py = pybind11;

// A Python object that may be copied and dropped on any thread: the last owner takes the GIL to
// release it (or leaks it once the interpreter has shut down, when no Python code can run).
using SharedObject = std::shared_ptr<py::object>;
SharedObject share(py::object o);  // call with the GIL held

class PythonAllocator : public alloc::Allocator {
 public:
  PythonAllocator(std::string name, SharedObject f);  // `name` for messages
  alloc::Solution solve(const alloc::CostMatrix& costs) override;

 private:
  std::string name_;  // the registered name
  SharedObject f_;    // the callable
};

}  // namespace garcia::python
