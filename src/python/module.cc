// garcia_arena._core: the compiled part of the garcia_arena package (python/garcia_arena), built
// by pybind11. Each binding lives in its own file; this one only assembles the module.
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "core/data_dir.h"
#include "core/log.h"
#include "physics/scene_builder.h"
#include "python/allocator_bindings.h"
#include "python/python_registry.h"
#include "python/run_binding.h"
#include "python/scenario_binding.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "garcia-arena episodes, scenarios and allocators (compiled part)";
  garcia::python::bind_scenarios(m);
  garcia::python::bind_allocators(m);
  garcia::python::bind_run(m);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        garcia::LogLevel l;
        if (!garcia::parse_log_level(level, &l))
          throw std::invalid_argument("set_log_level: '" + level +
                                      "' is not debug, info, warn, error or off");
        garcia::set_log_level(l);
      },
      py::arg("level"),
      "Verbosity of the log lines on stderr, as `arena --log-level`: debug, info, warn, error "
      "or off.");
  m.def(
      "models_dir", [] { return garcia::default_models_dir(); },
      "Where arenas and the robot model are read from: <prefix>/share/garcia-arena/models of "
      "the installed package, else $GARCIA_MODELS_DIR, else (a build tree's module) the source "
      "tree's models/. Raises RuntimeError when none is found.");
  m.attr("__version__") = garcia::garcia_version();
  // Python allocators hold Python objects: drop them while the interpreter can still take them.
  py::module_::import("atexit").attr("register")(
      py::cpp_function([] { garcia::python::clear_python_allocators(); }));
}
