// `arena allocate`: runs one allocator on a cost matrix from a CSV file, without physics or
// sockets, and prints the result as one JSON object. Distributed allocators are played by the
// in-process round runner (every robot's instance, vectors rounded as on the wire). With
// --task-costs (required by a route allocator) it solves a route problem instead and prints
// each robot's route, both objectives and, when small enough, the exhaustive optimum's gaps.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/allocate_once.h"
#include "alloc/cost_csv.h"
#include "alloc/costs.h"
#include "alloc/params.h"
#include "alloc/registry.h"
#include "alloc/route_optimum.h"
#include "cli/commands.h"
#include "core/rng.h"

namespace garcia::cli {
namespace {

struct AllocateOptions {
  std::string allocator;             // registry name
  std::string costs;                 // CSV file
  std::string task_costs;            // CSV file of task-to-task travel: a route problem
  std::uint64_t seed = 1;            // tie-break RNG seed
  bool no_tiebreak = false;          // use the costs as given
  std::vector<std::string> plugins;  // shared libraries to load first
  std::vector<std::string> params;   // key=value
  bool list = false;                 // print the allocators instead
};

// The route problem's answer: routes, both objectives on the costs as given and, for problems
// within the exhaustive search's limits, the optimum of each and the gap to it.
void run_allocate_routes(const alloc::AllocatorRegistry& reg, const AllocateOptions& o,
                         const alloc::Params& params) {
  std::unique_ptr<alloc::RouteAllocator> solver;
  alloc::RouteProblem given;
  try {
    solver = reg.make_routes(o.allocator, params);
    given.robot_task = alloc::read_cost_csv(o.costs);
    given.task_task = alloc::read_cost_csv(o.task_costs);
    alloc::check_route_problem(given);
  } catch (const std::exception& e) {  // invalid_argument or runtime_error: exit 2
    throw CommandError(2, e.what());
  }
  alloc::RouteProblem used = given;
  if (!o.no_tiebreak) {  // on the robot-to-task costs, as a robot adds it to its own row
    Rng rng(o.seed);
    alloc::add_tiebreak(used.robot_task, rng);
  }
  const auto t0 = std::chrono::steady_clock::now();
  alloc::RouteSolution s;
  try {
    s = solver->solve(used);
  } catch (const std::exception& e) {
    throw CommandError(2, e.what());
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const int n = given.robot_task.rows(), m = given.robot_task.cols();
  nlohmann::ordered_json j;
  j["allocator"] = o.allocator;
  j["routes"] = s.routes;
  const std::string problem = alloc::route_problem_of(s.routes, n, m);
  j["valid"] = problem.empty();
  if (!problem.empty()) j["invalid_because"] = problem;
  if (static_cast<int>(s.routes.size()) == n) {  // a plugin's odd answer has no cost
    try {
      j["cost"] = alloc::routes_cost(given, s.routes, alloc::RouteObjective::kSum);
      j["makespan"] = alloc::routes_cost(given, s.routes, alloc::RouteObjective::kMakespan);
    } catch (const std::invalid_argument&) {  // a task index outside the problem: no cost
    }
  }
  if (problem.empty() && n <= alloc::kOptimumMaxRobots && m <= alloc::kOptimumMaxTasks) {
    const alloc::RouteGap sum = alloc::route_gap(given, s.routes, alloc::RouteObjective::kSum);
    const alloc::RouteGap span =
        alloc::route_gap(given, s.routes, alloc::RouteObjective::kMakespan);
    j["optimal_cost"] = sum.optimum;
    j["gap"] = sum.gap;
    j["optimal_makespan"] = span.optimum;
    j["makespan_gap"] = span.gap;
  }
  j["solve_ms"] = ms;
  j["robots"] = n;
  j["targets"] = m;
  j["tiebreak"] = !o.no_tiebreak;
  j["rounds"] = s.rounds;
  j["messages"] = s.messages;
  std::printf("%s\n", j.dump().c_str());
}

void run_allocate(const AllocateOptions& o) {
  alloc::AllocatorRegistry reg;
  for (const std::string& p : o.plugins) {
    try {
      reg.load_plugin(p);
    } catch (const std::runtime_error& e) {
      throw CommandError(2, e.what());
    }
  }
  if (o.list) {
    for (const alloc::AllocatorInfo& i : reg.list())
      std::printf("%-26s %s [%s%s]\n", i.name.c_str(), i.description.c_str(),
                  alloc::kind_of(i).c_str(),
                  i.source == "built-in" ? "" : ("; " + i.source).c_str());
    return;
  }
  if (o.allocator.empty() || o.costs.empty())
    throw CommandError(2, "--allocator and --costs are required (see --list for the names)");
  const alloc::AllocatorInfo* named = reg.find(o.allocator);
  if (named && named->routes && o.task_costs.empty())
    throw CommandError(2, "allocator '" + o.allocator +
                              "' plans routes: --task-costs FILE.csv (travel between tasks, "
                              "one row and one column per target) is required");
  if (!o.task_costs.empty()) {
    alloc::Params params;
    try {
      for (const std::string& kv : o.params) alloc::parse_param_assignment(kv, params);
    } catch (const std::invalid_argument& e) {
      throw CommandError(2, e.what());
    }
    run_allocate_routes(reg, o, params);
    return;
  }
  alloc::AllocateRequest request;
  request.allocator = o.allocator;
  if (o.no_tiebreak)
    request.tiebreak_seed.reset();
  else
    request.tiebreak_seed = o.seed;
  try {
    for (const std::string& kv : o.params) alloc::parse_param_assignment(kv, request.params);
    request.costs = alloc::read_cost_csv(o.costs);
  } catch (const std::invalid_argument& e) {
    throw CommandError(2, e.what());
  } catch (const std::runtime_error& e) {
    throw CommandError(2, e.what());
  }
  nlohmann::ordered_json j;
  try {
    j = alloc::allocate_once(reg, request);
  } catch (const std::exception& e) {  // unknown name, bad params, a plugin's refused output
    throw CommandError(2, e.what());
  }
  std::printf("%s\n", j.dump().c_str());
}

}  // namespace

CLI::App* add_allocate_command(CLI::App& app) {
  auto o = std::make_shared<AllocateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "allocate",
      "Run one allocator on a cost matrix (CSV: one row per robot, one column per target) and "
      "print JSON {allocator, assignment, valid, cost, solve_ms, ...}");
  cmd->add_option("--allocator", o->allocator, "allocator name (see --list)");
  cmd->add_option("--costs", o->costs, "CSV file of costs (distances), rows = robots");
  cmd->add_option("--task-costs", o->task_costs,
                  "CSV file of travel between targets (targets x targets): solve a route "
                  "problem and print each robot's route {routes, valid, cost, makespan, "
                  "optimal_cost, gap, ...}; required by route allocators");
  cmd->add_option("--seed", o->seed,
                  "seed of the tie-break (a random amount below 0.01 added "
                  "to every cost, as the thesis does)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-tiebreak", o->no_tiebreak, "use the costs exactly as given");
  cmd->add_option("--allocator-plugin", o->plugins,
                  "shared library exporting garcia_alloc_plugin_entry() and/or "
                  "garcia_round_plugin_entry() (repeatable)");
  cmd->add_option("--param", o->params, "allocator parameter key=value (repeatable)");
  cmd->add_flag("--list", o->list, "list the allocators (with plugins loaded) and exit");
  cmd->callback([o] { run_allocate(*o); });
  return cmd;
}

}  // namespace garcia::cli
