#include "alloc/cbba_allocator.h"

#include <stdexcept>

#include "alloc/cbba_runner.h"
#include "alloc/params.h"

namespace garcia::alloc {

CbbaConfig cbba_config_from(const Params& params) {
  CbbaConfig c;
  ParamReader r(params, "cbba");
  r.get("bundle_length", &c.bundle_length, 0, 1000000);
  std::string score = "linear";
  r.get("score", &score, {"linear", "exp"});
  c.score = score == "exp" ? CbbaScoreKind::kExp : CbbaScoreKind::kLinear;
  r.get("c_max", &c.c_max, 0.0, 1e300);
  double scale = 0;
  r.get("scale", &scale, 0.0, 1e300);
  if (params.count("scale") && scale <= 0)
    throw std::invalid_argument("cbba: parameter scale must be > 0");
  if (scale > 0) c.scale = scale;
  r.get("max_rounds", &c.max_rounds, 0, 100000000);
  r.get("quiet_rounds", &c.quiet_rounds, 0, 100000000);
  r.finish();
  return c;
}

CbbaAllocator::CbbaAllocator(const CbbaConfig& config) : config_(config) {
  if (config_.bundle_length != 1)
    throw std::invalid_argument(
        "cbba: bundle_length=" + std::to_string(config_.bundle_length) +
        " plans routes (several tasks per robot); one target per robot needs bundle_length=1. "
        "Give the task-to-task costs (arena allocate --task-costs) or run it in a mission");
}

Solution CbbaAllocator::solve(const CostMatrix& costs) {
  costs.check_finite();
  const int n = costs.rows();
  const CbbaRun run = run_cbba(costs, CostMatrix(), config_, [n](int) { return full_graph(n); });
  Solution s;
  for (const auto& path : run.paths) s.assignment.push_back(path.empty() ? -1 : path.front());
  s.rounds = run.rounds;
  s.iterations = run.settled_round;
  s.messages = run.messages;
  s.converged = run.converged;
  s.agreed = run.agreed;
  return s;
}

RouteSolution CbbaRouteAllocator::solve(const RouteProblem& problem) {
  check_route_problem(problem);
  const int n = problem.robot_task.rows();
  const CbbaRun run = run_cbba(problem.robot_task, problem.task_task, config_,
                               [n](int) { return full_graph(n); });
  RouteSolution s;
  s.routes = run.paths;
  s.rounds = run.rounds;
  s.messages = run.messages;
  return s;
}

}  // namespace garcia::alloc
