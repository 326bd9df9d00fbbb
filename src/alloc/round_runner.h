// Plays every robot's instance of a distributed allocator in one process, over the same
// interface the agents use, with the vectors passed through the wire's rounding (a kThesisPref
// robot sees its own row unrounded, as Appendix C keeps it). Used by tests,
// `arena allocate` and the benchmarks.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

// What an XPREF/PREF value looks like after the wire in the thesis format: a float printed
// with 6 significant digits (as `ostream << float`), then parsed back.
double wire_round(double v);
// The vector as a receiver sees it: XPREF/PREF: wire_round() of every value; BID: unchanged (the
// codec sends BID amounts as shortest round-trip doubles).
std::vector<double> wire_round_vector(const std::vector<double>& v, WireFormat wire);

struct RunnerOptions {
  bool wire_rounding = true;  // pass every vector through wire_round_vector()
  int max_rounds = 100000;    // safety limit on top of the allocator's own limit
};

// Makes one instance per robot.
using InstanceFactory = std::function<std::unique_ptr<DistributedAllocator>()>;

// Runs all n robots on `costs` (robot i gets row i). The Solution's assignment is each robot's
// own target; `agreed` says whether all robots' views of the whole assignment are equal;
// `converged` is false if any robot stopped at its iteration limit; `rounds` counts advance()
// rounds until the last robot was done; messages = n*(n-1) per published round.
Solution run_rounds(const CostMatrix& costs, const InstanceFactory& make,
                    const RunnerOptions& options = {});

// A centralized Allocator that runs a distributed one through run_rounds().
class RoundRunnerAllocator : public Allocator {
 public:
  RoundRunnerAllocator(InstanceFactory make, RunnerOptions options = {})
      : make_(std::move(make)), options_(options) {}
  Solution solve(const CostMatrix& costs) override;  // run_rounds(costs, make_, options_)

 private:
  InstanceFactory make_;   // one instance per robot
  RunnerOptions options_;  // rounding, limit
};

}  // namespace garcia::alloc
