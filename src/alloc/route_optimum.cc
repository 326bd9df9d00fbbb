#include "alloc/route_optimum.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace garcia::alloc {

namespace {

// Walks every way to cut `order` into n consecutive (possibly empty) pieces, piece r being
// robot r's route, and keeps the best. len(r, a, b): length of robot r driving order[a..b).
class CutSearch {
 public:
  CutSearch(const RouteProblem& p, RouteObjective objective, const std::vector<int>& order)
      : p_(p),
        objective_(objective),
        order_(order),
        n_(p.robot_task.rows()),
        m_(static_cast<int>(order.size())),
        prefix_(order.size() + 1, 0.0),
        cuts_(static_cast<std::size_t>(n_) + 1, 0) {
    for (int k = 1; k < m_; ++k)  // prefix_[k]: order[0] -> ... -> order[k] between tasks
      prefix_[static_cast<std::size_t>(k)] =
          prefix_[static_cast<std::size_t>(k - 1)] + p_.task_task.at(order[k - 1], order[k]);
  }

  // Tries every cut; updates *best and *best_cuts when a plan beats *best.
  void run(double* best, std::vector<int>* best_cuts) {
    best_ = best;
    best_cuts_ = best_cuts;
    cuts_[0] = 0;
    cuts_[static_cast<std::size_t>(n_)] = m_;
    place(1, 0, 0.0);
  }

 private:
  double len(int r, int a, int b) const {  // order[a..b) driven by robot r
    if (a == b) return 0.0;
    return p_.robot_task.at(r, order_[a]) + prefix_[static_cast<std::size_t>(b - 1)] -
           prefix_[static_cast<std::size_t>(a)];
  }
  double combine(double acc, double piece) const {
    return objective_ == RouteObjective::kSum ? acc + piece : std::max(acc, piece);
  }
  // Places cut k (where robot k's piece starts) at or after `from`, the start of robot k-1's
  // piece; `acc` is the objective over robots 0..k-2.
  void place(int k, int from, double acc) {
    const int r = k - 1;  // the robot whose piece starts at cuts_[k-1]
    if (k == n_) {
      const double total = combine(acc, len(r, from, m_));
      if (total < *best_) {
        *best_ = total;
        *best_cuts_ = cuts_;
      }
      return;
    }
    for (int c = from; c <= m_; ++c) {
      cuts_[static_cast<std::size_t>(k)] = c;
      place(k + 1, c, combine(acc, len(r, from, c)));
    }
  }

  const RouteProblem& p_;
  RouteObjective objective_;
  const std::vector<int>& order_;
  int n_, m_;
  std::vector<double> prefix_;  // path length along order_ up to each index
  std::vector<int> cuts_;       // cuts_[r]..cuts_[r+1]: robot r's piece
  double* best_ = nullptr;
  std::vector<int>* best_cuts_ = nullptr;
};

}  // namespace

RouteOptimum optimal_routes(const RouteProblem& problem, RouteObjective objective) {
  check_route_problem(problem);
  const int n = problem.robot_task.rows(), m = problem.robot_task.cols();
  if (n > kOptimumMaxRobots || m > kOptimumMaxTasks)
    throw std::invalid_argument("route optimum: exhaustive search is limited to " +
                                std::to_string(kOptimumMaxRobots) + " robots and " +
                                std::to_string(kOptimumMaxTasks) + " tasks; this problem has " +
                                std::to_string(n) + " robots and " + std::to_string(m) + " tasks");
  std::vector<int> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> best_cuts, best_order;
  do {
    const double before = best;
    CutSearch(problem, objective, order).run(&best, &best_cuts);
    if (best < before) best_order = order;
  } while (std::next_permutation(order.begin(), order.end()));
  RouteOptimum out;
  out.cost = best;
  out.routes.assign(static_cast<std::size_t>(n), {});
  if (best_cuts.empty())  // finite entries whose sums overflow to infinity
    throw std::invalid_argument("route optimum: every plan's cost overflows to infinity");
  for (int r = 0; r < n; ++r)
    for (int k = best_cuts[static_cast<std::size_t>(r)];
         k < best_cuts[static_cast<std::size_t>(r) + 1]; ++k)
      out.routes[static_cast<std::size_t>(r)].push_back(best_order[static_cast<std::size_t>(k)]);
  return out;
}

RouteGap route_gap(const RouteProblem& problem, const Routes& routes, RouteObjective objective) {
  check_route_problem(problem);
  const std::string why =
      route_problem_of(routes, problem.robot_task.rows(), problem.robot_task.cols());
  if (!why.empty()) throw std::invalid_argument("route gap: the plan is no partition: " + why);
  RouteGap g;
  g.cost = routes_cost(problem, routes, objective);
  g.optimum = optimal_routes(problem, objective).cost;
  g.gap = g.cost - g.optimum;
  g.gap_ratio = g.optimum == 0 ? 0.0 : g.gap / g.optimum;
  return g;
}

}  // namespace garcia::alloc
