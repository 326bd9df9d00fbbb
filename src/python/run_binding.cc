#include "python/run_binding.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "episode/episode.h"
#include "episode/result_json.h"
#include "physics/scene_builder.h"
#include "python/json_bridge.h"
#include "python/python_registry.h"
#include "python/scenario_binding.h"
#include "python/trajectory_array.h"

namespace garcia::python {

namespace {

// What run() returns.
struct Run {
  py::object result;        // result.json as a dict
  py::object trajectories;  // (samples, 8) float64 array, columns TRAJECTORY_COLUMNS
  std::string outcome;      // result["outcome"]
  int exit_code = 0;        // what `arena run` would exit with
  std::string summary;      // the line `arena run` prints last
  py::object out;           // the directory written, or None
};

Run run(const py::object& scenario, const py::object& out) {
  episode::Scenario s = scenario_of(scenario);
  if (out.is_none()) {
    s.outputs.messages = false;  // nothing is written: no directory for the message tap
  } else {
    s.outputs.dir = py::str(py::module_::import("os").attr("fspath")(out));
  }
  episode::EpisodeOptions options;
  options.models_dir = default_models_dir();
  options.allocators = python_allocators();
  std::optional<episode::EpisodeRun> ran;
  {
    py::gil_scoped_release nogil;  // robot threads take it to call Python allocators
    ran.emplace(episode::run_episode(s, options));
    if (!out.is_none()) episode::write_episode_outputs(*ran);
  }
  Run r;
  r.result = to_python(episode::to_json(ran->result));
  r.trajectories = trajectory_array(ran->trajectory);
  r.outcome = episode::to_string(ran->result.outcome);
  r.exit_code = episode::exit_code(ran->result.outcome);
  r.summary = episode::one_line_summary(ran->result);
  r.out = out.is_none() ? py::none() : py::object(py::str(s.outputs.dir));
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<Run>(m, "Run", "What run() returns.")
      .def_readonly("result", &Run::result, "result.json as a dict")
      .def_readonly("trajectories", &Run::trajectories,
                    "float64 array of shape (samples, 8), one row per robot per sample in the "
                    "order of trajectories.csv; columns TRAJECTORY_COLUMNS: t (simulated s), "
                    "robot (index), x, y, yaw (ground truth: m East, m North, rad CCW from East), "
                    "odom_x, odom_y, odom_yaw (the robot's odometry)")
      .def_readonly("outcome", &Run::outcome, "completed, time_limit, not_reached, ...")
      .def_readonly("exit_code", &Run::exit_code, "the exit status `arena run` would give")
      .def_readonly("summary", &Run::summary, "the line `arena run` prints at the end")
      .def_readonly("out", &Run::out, "the output directory written, or None")
      .def("__repr__", [](const Run& r) { return "<garcia_arena.Run " + r.summary + ">"; });
  m.def("run", &run, py::arg("scenario"), py::arg("out") = py::none(),
        "Run one episode, as `arena run`: `scenario` is a dict (the JSON file's fields) or a "
        "path. With `out` (a directory), writes result.json, trajectories.csv, messages.jsonl "
        "and paths.png there as the scenario's outputs ask (--out); with None, writes nothing "
        "(the message tap's file is off: result['scenario']['outputs']['messages'] is False). "
        "Allocators registered from Python may be named. Raises ValueError for a bad scenario "
        "with the message `arena run` prints, RuntimeError when the ports cannot be bound.");
  m.def(
      "run_dependent_fields", [] { return episode::run_dependent_fields(); },
      "JSON pointers of the result fields two runs of the same scenario and seed may differ in "
      "(wall-clock times, the output directory).");
  m.def(
      "without_run_dependent",
      [](const py::object& result) {
        return to_python(episode::without_run_dependent(from_python(result, "result")));
      },
      py::arg("result"),
      "A copy of a result dict without the run_dependent_fields(), for comparing two runs.");
  py::list columns;
  for (const char* c : kTrajectoryColumns) columns.append(c);
  m.attr("TRAJECTORY_COLUMNS") = py::tuple(columns);
}

}  // namespace garcia::python
