#include "alloc/round_runner.h"

#include <cstdio>
#include <cstdlib>
#include <utility>

namespace garcia::alloc {

double wire_round(double v) {
  const float f = static_cast<float>(v);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(f));
  return static_cast<double>(std::strtof(buf, nullptr));
}

std::vector<double> wire_round_vector(const std::vector<double>& v, WireFormat wire) {
  if (wire == WireFormat::kBid) return v;
  std::vector<double> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = wire_round(v[k]);
  return out;
}

Solution run_rounds(const CostMatrix& costs, const InstanceFactory& make,
                    const RunnerOptions& options) {
  costs.check_finite();
  const int n = costs.rows();
  Solution sol;
  sol.assignment.assign(static_cast<std::size_t>(n), -1);
  if (n == 0) return sol;
  const long long per_round = static_cast<long long>(n) * (n - 1);
  std::vector<std::unique_ptr<DistributedAllocator>> robots;
  std::vector<std::vector<double>> published(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    robots.push_back(make());
    published[static_cast<std::size_t>(i)] = robots.back()->begin(n, i, costs.row(i));
  }
  std::vector<Step> final_steps(static_cast<std::size_t>(n));
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  int remaining = n;
  sol.messages = per_round;  // round 0
  for (int round = 0; remaining > 0; ++round) {
    if (round >= options.max_rounds) {
      sol.converged = false;
      break;
    }
    std::vector<std::vector<double>> received(published.size());
    for (std::size_t i = 0; i < published.size(); ++i)
      received[i] =
          options.wire_rounding ? wire_round_vector(published[i], robots[i]->wire()) : published[i];
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (done[i]) continue;  // keeps publishing its final vector
      // Appendix C's robot keeps its own row as computed; only the others' come off the wire.
      const bool own_exact = robots[i]->wire() == WireFormat::kThesisPref;
      if (own_exact) std::swap(received[i], published[i]);
      Step step = robots[i]->advance(round, received);
      if (own_exact) std::swap(received[i], published[i]);
      published[i] = step.outgoing;
      if (step.done) {
        done[i] = 1;
        --remaining;
        final_steps[i] = std::move(step);
      }
    }
    sol.rounds = round + 1;
    sol.iterations = sol.rounds;
    if (remaining > 0) sol.messages += per_round;
  }
  for (std::size_t i = 0; i < final_steps.size(); ++i) {
    if (!done[i]) continue;
    sol.assignment[i] = final_steps[i].own_target;
    if (!final_steps[i].converged) sol.converged = false;
    if (final_steps[i].assignment != final_steps[0].assignment) sol.agreed = false;
  }
  if (remaining > 0) sol.agreed = false;
  return sol;
}

Solution RoundRunnerAllocator::solve(const CostMatrix& costs) {
  return run_rounds(costs, make_, options_);
}

}  // namespace garcia::alloc
