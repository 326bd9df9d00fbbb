"""garcia-arena from Python: scenarios, episodes and allocators of the C++ testbed.

    import garcia_arena as ga
    s = ga.load_scenario("scenarios/thesis-figure-24.json")   # a dict, the JSON file's fields
    s["seed"] = 7
    run = ga.run(s, out="out-py")       # result.json etc. in out-py/ (out=None: nothing written)
    run.result["outcome"]               # result.json as a dict
    run.trajectories                    # NumPy (samples, 8): see TRAJECTORY_COLUMNS
    ga.allocate("hungarian", costs)     # as `arena allocate`, on a NumPy matrix
    ga.register_allocator("mine", f)    # f(costs) -> assignment; scenarios may name "mine"

Everything is computed by the same C++ code as the `arena` command (the compiled module
garcia_arena._core); a bad scenario or option raises ValueError with the message `arena`
prints.
"""

from ._core import (
    TRAJECTORY_COLUMNS,
    __version__,
    Run,
    allocate,
    check_scenario,
    default_scenario,
    list_allocators,
    load_scenario,
    models_dir,
    register_allocator,
    run,
    run_dependent_fields,
    set_log_level,
    unregister_allocator,
    without_run_dependent,
)

__all__ = [
    "TRAJECTORY_COLUMNS",
    "Run",
    "allocate",
    "check_scenario",
    "default_scenario",
    "list_allocators",
    "load_scenario",
    "models_dir",
    "register_allocator",
    "run",
    "run_dependent_fields",
    "set_log_level",
    "unregister_allocator",
    "without_run_dependent",
]

