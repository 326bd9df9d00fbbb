#include "python/python_allocator.h"

#include <pybind11/numpy.h>

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace garcia::python {

SharedObject share(py::object o) {
  return SharedObject(new py::object(std::move(o)), [](py::object* p) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete p;
    } else {
      p->release();  // no interpreter left to hand the reference back to
      delete p;
    }
  });
}

PythonAllocator::PythonAllocator(std::string name, SharedObject f)
    : name_(std::move(name)), f_(std::move(f)) {}

namespace {

std::string type_name(const py::handle& o) {
  return py::str(o.get_type().attr("__name__"));
}

// The answer as an assignment, or a message saying why it is not one (with the GIL held).
std::vector<int> read_assignment(const py::object& out, int rows, int cols, std::string* problem) {
  std::vector<int> a;
  if (py::isinstance<py::str>(out) || py::isinstance<py::bytes>(out) ||
      !py::hasattr(out, "__iter__")) {
    *problem = "returned a " + type_name(out) + ", not a sequence of target indices";
    return a;
  }
  for (py::handle h : out) {
    // operator.index: ints and NumPy integers pass, floats and strings do not.
    PyObject* i = PyNumber_Index(h.ptr());
    if (i == nullptr) {
      PyErr_Clear();
      *problem = "returned a " + type_name(h) + " for robot " + std::to_string(a.size()) +
                 ", not a target index";
      return a;
    }
    const long v = PyLong_AsLong(i);
    Py_DECREF(i);
    if (v == -1 && PyErr_Occurred()) {  // past a C long
      PyErr_Clear();
      *problem = "gave robot " + std::to_string(a.size()) + " a target index past any column";
      return a;
    }
    if (v < -1 || v >= cols) {
      *problem = "gave robot " + std::to_string(a.size()) + " target " + std::to_string(v) +
                 ", outside -1.." + std::to_string(cols - 1);
      return a;
    }
    a.push_back(static_cast<int>(v));
  }
  if (static_cast<int>(a.size()) != rows) {
    *problem = "returned " + std::to_string(a.size()) + " entries for " + std::to_string(rows) +
               " robots (one target index, or -1, per robot)";
    return a;
  }
  std::vector<int> holder(static_cast<std::size_t>(cols), -1);
  for (int r = 0; r < rows; ++r) {
    const int t = a[static_cast<std::size_t>(r)];
    if (t < 0) continue;
    if (holder[static_cast<std::size_t>(t)] >= 0) {
      *problem = "gave target " + std::to_string(t) + " to robots " +
                 std::to_string(holder[static_cast<std::size_t>(t)]) + " and " + std::to_string(r);
      return a;
    }
    holder[static_cast<std::size_t>(t)] = r;
  }
  return a;
}

}  // namespace

alloc::Solution PythonAllocator::solve(const alloc::CostMatrix& costs) {
  costs.check_finite();
  const int rows = costs.rows();
  const int cols = costs.cols();
  std::string problem;
  std::vector<int> a;
  {
    // One call at a time, even when f lets the GIL go (time.sleep, I/O): the lock first, then
    // the GIL, so no thread ever holds the GIL while it waits for the lock. Recursive: f may
    // itself call allocate() on a Python allocator.
    static std::recursive_mutex one_at_a_time;
    std::lock_guard<std::recursive_mutex> lock(one_at_a_time);
    py::gil_scoped_acquire gil;
    try {
      py::array_t<double> m({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
      if (!costs.data().empty())
        std::memcpy(m.mutable_data(), costs.data().data(), costs.data().size() * sizeof(double));
      const py::object out = (*f_)(m);
      a = read_assignment(out, rows, cols, &problem);
    } catch (py::error_already_set& e) {
      problem = "raised " + type_name(e.value()) + ": " + std::string(py::str(e.value()));
    } catch (const std::exception& e) {  // a pybind11 cast error and the like
      problem = std::string("failed: ") + e.what();
    }
  }
  if (!problem.empty()) throw std::runtime_error("python allocator '" + name_ + "' " + problem);
  alloc::Solution s;
  s.assignment = std::move(a);
  return s;
}

}  // namespace garcia::python
