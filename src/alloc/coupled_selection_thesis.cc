#include "alloc/coupled_selection_thesis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "alloc/index.h"
#include "alloc/params.h"

namespace garcia::alloc {

ThesisSelectionConfig thesis_selection_config_from(const Params& params) {
  ThesisSelectionConfig c;
  ParamReader r(params, "coupled-selection-thesis");
  r.get("kappa", &c.kappa, -1e6, 1e6);
  r.get("beta", &c.beta, -1e6, 1e6);
  r.get("beta2", &c.beta2, -1e6, 1e6);
  r.get("max_iterations", &c.max_iterations, 1, 100000000);
  r.finish();
  return c;
}

std::vector<double> ThesisCoupledSelectionRobot::begin(int robots, int self_row,
                                                       std::span<const double> own_costs) {
  if (robots < 1 || self_row < 0 || self_row >= robots)
    throw std::invalid_argument("coupled-selection-thesis: self_row must be in [0, robots)");
  rows_ = robots;
  cols_ = static_cast<int>(own_costs.size());
  self_ = self_row;
  done_ = false;
  // DetermineOwnPrefs: float distances, max of them, 1 - d/max. (All targets at distance 0
  // would divide 0 by 0 in the listing; here they start at 1.)
  std::vector<float> d(at(cols_));
  float mx = 0;
  for (int j = 0; j < cols_; ++j) {
    if (!std::isfinite(own_costs[at(j)]))
      throw std::invalid_argument("coupled-selection-thesis: costs must be finite");
    d[at(j)] = static_cast<float>(own_costs[at(j)]);
    mx = std::max(mx, d[at(j)]);
  }
  std::vector<double> x(at(cols_));
  for (int j = 0; j < cols_; ++j)
    x[at(j)] = mx > 0 ? static_cast<double>(1.0f - d[at(j)] / mx) : 1.0;
  return x;
}

namespace {

Assignment first_ones(const std::vector<std::vector<float>>& m) {  // first 1 in each row
  Assignment a(m.size(), -1);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m[i].size(); ++j)
      if (m[i][j] == 1.0f) {
        a[i] = static_cast<int>(j);
        break;
      }
  return a;
}

}  // namespace

Step ThesisCoupledSelectionRobot::advance(int round,
                                          const std::vector<std::vector<double>>& received) {
  if (done_) return final_;
  if (static_cast<int>(received.size()) != rows_)
    throw std::invalid_argument("coupled-selection-thesis: expected " + std::to_string(rows_) +
                                " rows, got " + std::to_string(received.size()));
  std::vector<std::vector<float>> pm(at(rows_), std::vector<float>(at(cols_)));  // FillPrefMatrix
  for (int i = 0; i < rows_; ++i) {
    const std::vector<double>& r = received[at(i)];
    if (static_cast<int>(r.size()) != cols_)
      throw std::invalid_argument("coupled-selection-thesis: robot " + std::to_string(i) +
                                  " sent " + std::to_string(r.size()) + " values for " +
                                  std::to_string(cols_) + " targets");
    for (int j = 0; j < cols_; ++j) {
      if (!std::isfinite(r[at(j)]))
        throw std::invalid_argument("coupled-selection-thesis: non-finite value");
      pm[at(i)][at(j)] = static_cast<float>(r[at(j)]);
    }
  }
  Step s;
  const int needed = std::min(rows_, cols_);
  if (rows_ == 1 && cols_ == 1) {  // "numOfRobots==0 && numOfTargets==1": take it
    pm[0][0] = 1;
    s.done = true;
  } else {
    // ComputeOwnCoupledSelectionPrefs, as listed (float, in place, in target order).
    std::vector<float>& row = pm[at(self_)];
    bool own_converged = false;
    for (int j = 0; j < cols_; ++j) {
      float cur = row[at(j)];
      if (cur == 1) {
        own_converged = true;
        continue;
      }
      float colsum = 0.0f, rowsum = 0.0f;  // vectorColSum / vectorRowSum
      for (int i = 0; i < rows_; ++i)
        if (i != self_) colsum += pm[at(i)][at(j)];
      for (int k = 0; k < cols_; ++k)
        if (k != j) rowsum += row[at(k)];
      // All in float, as the listing compiles as 2008 C++ (C++98): there pow(float, int) is
      // float, so pow(x, 2) is x * x in float. The clamps compare with double constants.
      const float added = config_.kappa * cur *
                          (1 - ((cur * cur) - (config_.beta * (colsum * colsum)) -
                                (config_.beta2 * (rowsum * rowsum))));
      cur = cur + added;
      if (cur <= 0.00001)
        cur = 0;
      else if (cur >= .99999)
        cur = 1;
      row[at(j)] = cur;
    }
    // DetermineConvergedNumber(&prefMatrix, false): every 1 in the other rows.
    int decided = own_converged ? 1 : 0;
    for (int i = 0; i < rows_; ++i) {
      if (i == self_) continue;
      for (int j = 0; j < cols_; ++j)
        if (pm[at(i)][at(j)] == 1) ++decided;
    }
    s.done = decided == needed;
    last_decided_ = decided;
  }
  s.outgoing.assign(pm[at(self_)].begin(), pm[at(self_)].end());
  if (!s.done && round + 1 >= config_.max_iterations) {
    s.done = true;
    s.converged = false;
    s.detail = "coupled selection did not converge: stopped at max_iterations " +
               std::to_string(config_.max_iterations) + " with needed:" + std::to_string(needed) +
               " decided:" + std::to_string(last_decided_) +
               " (the thesis's robots loop here until STOP)";
  }
  if (s.done) {
    s.assignment = first_ones(pm);
    s.own_target = s.assignment[at(self_)];
    done_ = true;
    final_ = s;
  }
  return s;
}

}  // namespace garcia::alloc
