#include "alloc/cbba_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace garcia::alloc {

namespace {

double largest_finite(const CostMatrix& c) {  // -inf when there is none
  double best = -std::numeric_limits<double>::infinity();
  for (double v : c.data())
    if (std::isfinite(v)) best = std::max(best, v);
  return best;
}

void check_costs(std::span<const double> costs, const char* what) {
  for (std::size_t k = 0; k < costs.size(); ++k)
    if (std::isnan(costs[k]) || costs[k] == -std::numeric_limits<double>::infinity())
      throw std::invalid_argument(std::string("cbba: ") + what + " entry " + std::to_string(k) +
                                  " is " + (std::isnan(costs[k]) ? "NaN" : "-inf") +
                                  "; costs must be numbers (+inf marks a forbidden pair)");
}

}  // namespace

CbbaConfig resolve_cbba_config(CbbaConfig c, const CostMatrix& robot_task,
                               const CostMatrix& task_task) {
  const int m = robot_task.cols();
  const double rt = std::max(0.0, largest_finite(robot_task));
  if (c.c_max < 0) {
    const int len = c.bundle_length == 0 ? m : std::min(c.bundle_length, m);
    const double tt = task_task.rows() > 0 ? std::max(0.0, largest_finite(task_task)) : 0.0;
    c.c_max = rt + std::max(0, len - 1) * tt;
  }
  if (c.scale <= 0) c.scale = rt > 0 ? rt : 1.0;
  return c;
}

CbbaScorer::CbbaScorer(std::span<const double> own_costs, CostMatrix task_task,
                       const CbbaConfig& config)
    : own_(own_costs.begin(), own_costs.end()), task_task_(std::move(task_task)), config_(config) {
  const int m = tasks();
  if (config_.bundle_length < 0)
    throw std::invalid_argument("cbba: bundle_length must be >= 0 (0 = no limit)");
  if (config_.c_max < 0 || config_.scale <= 0 || !std::isfinite(config_.c_max) ||
      !std::isfinite(config_.scale))
    throw std::invalid_argument("cbba: c_max and scale must be resolved (resolve_cbba_config)");
  check_costs(own_, "robot-to-task cost");
  if (config_.bundle_length != 1 && m > 1) {
    if (task_task_.rows() != m || task_task_.cols() != m)
      throw std::invalid_argument(
          "cbba: bundles of more than one task need the task-to-task costs, " +
          std::to_string(m) + " x " + std::to_string(m) + " (got " +
          std::to_string(task_task_.rows()) + " x " + std::to_string(task_task_.cols()) + ")");
    check_costs(task_task_.data(), "task-to-task cost");
  }
  for (int j = 0; j < m; ++j) {  // e.g. exp of a large negative cost
    const double r = reward(own_[static_cast<std::size_t>(j)]);
    if (std::isnan(r) || r == std::numeric_limits<double>::infinity())
      throw std::invalid_argument("cbba: the score of task " + std::to_string(j) +
                                  " is not finite (cost " + std::to_string(own_[static_cast<std::size_t>(j)]) +
                                  "); use costs >= 0 or a larger scale");
  }
}

double CbbaScorer::reward(double arrival) const {
  if (config_.score == CbbaScoreKind::kExp) return std::exp(-arrival / config_.scale);
  return config_.c_max + 1.0 - arrival;
}

std::vector<double> CbbaScorer::arrivals(const std::vector<int>& path) const {
  std::vector<double> t(path.size());
  for (std::size_t k = 0; k < path.size(); ++k)
    t[k] = k == 0 ? own_[static_cast<std::size_t>(path[0])]
                  : t[k - 1] + task_task_.at(path[k - 1], path[k]);
  return t;
}

double CbbaScorer::path_score(const std::vector<int>& path) const {
  double s = 0;
  for (double t : arrivals(path)) s += reward(t);
  return s;
}

CbbaInsertion CbbaScorer::best_insertion(const std::vector<int>& path, int task) const {
  const std::vector<double> t = arrivals(path);
  const std::size_t len = path.size();
  // after[n]: the rewards of the tasks from place n on. A detour of d delays each of them by
  // d: linear rewards lose d each, exp ones are scaled by exp(-d / scale).
  std::vector<double> after(len + 1, 0.0);
  for (std::size_t k = len; k-- > 0;) after[k] = after[k + 1] + reward(t[k]);
  const auto j = static_cast<std::size_t>(task);
  CbbaInsertion best{-std::numeric_limits<double>::infinity(), 0};
  for (std::size_t n = 0; n <= len; ++n) {
    const double at_j = n == 0 ? own_[j] : t[n - 1] + task_task_.at(path[n - 1], task);
    double marginal = reward(at_j);
    if (n < len) {
      const double delay = at_j + task_task_.at(task, path[n]) - t[n];
      marginal += config_.score == CbbaScoreKind::kExp
                      ? after[n] * (std::exp(-delay / config_.scale) - 1.0)
                      : -delay * static_cast<double>(len - n);
    }
    if (n == 0 || marginal > best.marginal) best = {marginal, static_cast<int>(n)};
  }
  return best;
}

}  // namespace garcia::alloc
