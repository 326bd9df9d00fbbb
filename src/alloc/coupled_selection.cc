#include "alloc/coupled_selection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "alloc/index.h"
#include "alloc/params.h"
#include "core/rng.h"

namespace garcia::alloc {

CoupledSelectionConfig coupled_selection_config_from(const Params& params) {
  CoupledSelectionConfig c;
  ParamReader r(params, "coupled-selection");
  r.get("kappa", &c.kappa, 1e-9, 1e9);
  r.get("beta", &c.beta, 0, 1e6);
  r.get("dt", &c.dt, 1e-9, 1e9);
  r.get("max_iterations", &c.max_iterations, 1, 100000000);
  r.get("tolerance", &c.tolerance, 1e-12, 0.49);
  r.get("floor", &c.floor, 1e-30, 0.1);
  r.get("max_shrink", &c.max_shrink, 1e-3, 1e3);
  r.get("init_low", &c.init_low, 0, 1);
  r.get("init_high", &c.init_high, 0, 1);
  r.get("jitter", &c.jitter, 0, 0.5);
  r.get("seed", &c.seed);
  r.finish();
  if (!(c.kappa * c.dt < 1.0))
    throw std::invalid_argument("coupled-selection: kappa*dt must be below 1 (got " +
                                std::to_string(c.kappa * c.dt) + "); lower dt");
  if (c.init_low < c.floor || c.init_low > c.init_high)
    throw std::invalid_argument("coupled-selection: need floor <= init_low <= init_high <= 1");
  return c;
}

double selection_growth(std::span<const double> x, int rows, int cols, int i, int j, double beta) {
  const double xij = x[at(i) * at(cols) + at(j)];
  double col = 0, row = 0;
  for (int k = 0; k < rows; ++k)
    if (k != i) col += x[at(k) * at(cols) + at(j)] * x[at(k) * at(cols) + at(j)];
  for (int k = 0; k < cols; ++k)
    if (k != j) row += x[at(i) * at(cols) + at(k)] * x[at(i) * at(cols) + at(k)];
  return 1.0 - xij * xij - beta * col - beta * row;
}

CoupledSelectionRobot::CoupledSelectionRobot(CoupledSelectionConfig config) : config_(config) {}

std::vector<double> CoupledSelectionRobot::begin(int robots, int self_row,
                                                 std::span<const double> own_costs) {
  if (robots < 1 || self_row < 0 || self_row >= robots)
    throw std::invalid_argument("coupled-selection: self_row must be in [0, robots)");
  rows_ = robots;
  cols_ = static_cast<int>(own_costs.size());
  self_ = self_row;
  double dmax = 0;
  for (double d : own_costs) {
    if (!std::isfinite(d) || d < 0)
      throw std::invalid_argument("coupled-selection: costs must be finite and >= 0");
    dmax = std::max(dmax, d);
  }
  std::vector<double> x(at(cols_));
  for (int j = 0; j < cols_; ++j) {
    const double pref = dmax > 0 ? 1.0 - own_costs[at(j)] / dmax : 1.0;  // thesis: 1 - d/d_max
    const double jit =
        config_.jitter * hash_draw({config_.seed, static_cast<std::uint64_t>(self_row),
                                    static_cast<std::uint64_t>(j)});
    x[at(j)] = config_.init_low + (config_.init_high - config_.init_low) * pref + jit;
  }
  return x;
}

namespace {

// Entries above 1/2, largest first, at most one per row and column.
Assignment extract(const std::vector<double>& x, int rows, int cols) {
  struct E {
    double v;
    int i, j;
  };
  std::vector<E> es;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      if (x[at(i) * at(cols) + at(j)] > 0.5) es.push_back({x[at(i) * at(cols) + at(j)], i, j});
  std::sort(es.begin(), es.end(), [](const E& a, const E& b) {
    if (a.v != b.v) return a.v > b.v;
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  Assignment a(at(rows), -1);
  std::vector<char> taken(at(cols), 0);
  for (const E& e : es) {
    if (a[at(e.i)] != -1 || taken[at(e.j)]) continue;
    a[at(e.i)] = e.j;
    taken[at(e.j)] = 1;
  }
  return a;
}

}  // namespace

Step CoupledSelectionRobot::advance(int round, const std::vector<std::vector<double>>& received) {
  if (static_cast<int>(received.size()) != rows_)
    throw std::invalid_argument("coupled-selection: expected " + std::to_string(rows_) +
                                " rows, got " + std::to_string(received.size()));
  std::vector<double> x(at(rows_) * at(cols_));
  bool settled = true;  // every entry within tolerance of 0 or 1
  for (int i = 0; i < rows_; ++i) {
    const std::vector<double>& r = received[at(i)];
    if (static_cast<int>(r.size()) != cols_)
      throw std::invalid_argument("coupled-selection: robot " + std::to_string(i) + " sent " +
                                  std::to_string(r.size()) + " values for " +
                                  std::to_string(cols_) + " targets");
    for (int j = 0; j < cols_; ++j) {
      const double v = r[at(j)];
      if (!std::isfinite(v) || v < 0 || v > 2)
        throw std::invalid_argument("coupled-selection: robot " + std::to_string(i) +
                                    " sent a value outside [0, 2]");
      x[at(i) * at(cols_) + at(j)] = v;
      if (std::min(v, std::fabs(1.0 - v)) > config_.tolerance) settled = false;
    }
  }
  Step s;
  if (settled) {  // binary: accept if the ones form a valid assignment
    Assignment a = extract(x, rows_, cols_);
    if (is_valid(a, rows_, cols_)) {
      s.done = true;
      s.assignment = std::move(a);
    }
  }
  if (!s.done && round + 1 >= config_.max_iterations) {
    s.done = true;
    s.converged = false;
    s.assignment = extract(x, rows_, cols_);
  }
  if (s.done) {
    s.own_target = s.assignment[at(self_)];
    s.outgoing = received[at(self_)];
    return s;
  }
  s.outgoing.resize(at(cols_));
  const double step = config_.kappa * config_.dt;
  for (int j = 0; j < cols_; ++j) {
    const double xij = x[at(self_) * at(cols_) + at(j)];
    const double g = selection_growth(x, rows_, cols_, self_, j, config_.beta);
    const double log_change = std::max(step * g, -config_.max_shrink);
    s.outgoing[at(j)] = std::max(config_.floor, xij * std::exp(log_change));
  }
  return s;
}

}  // namespace garcia::alloc
