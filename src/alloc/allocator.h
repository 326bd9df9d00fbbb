// The two kinds of allocator behind the registry.
//  - Allocator: a centralized solver, run by every robot on the full matrix it has gathered
//    (column-decided, hungarian, greedy, ...). Same matrix in, same assignment out.
//  - DistributedAllocator: one instance per robot, seeing only its own row of costs. The
//    robots run synchronous rounds: in round k every robot publishes a small vector of doubles;
//    once a robot holds every robot's round-k vector (its own included, all in row order and as
//    they came off the wire) it calls advance(k, ...) and publishes the result for round k+1,
//    until advance() says done. Every robot that sees the same vectors reaches the same answer.
//    Row order must be the same on every robot (e.g. robots sorted by address).
#pragma once

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "alloc/cost_matrix.h"

namespace garcia::alloc {

// Allocator parameters as given on the command line (--param key=value). Each allocator
// parses its own keys and throws std::invalid_argument on an unknown key or a bad value.
using Params = std::map<std::string, std::string>;

// What a solve produced.
struct Solution {
  Assignment assignment;   // per robot: target index or -1
  int rounds = 0;          // synchronous message rounds used (0 for centralized solvers)
  int iterations = 0;      // the solver's own count: column visits (column-decided*), rounds
                           // (auction, round-run distributed ones); 0 for one-pass solvers
                           // (hungarian, greedy, plugins)
  long long messages = 0;  // robot-to-robot messages of those rounds (n*(n-1) per round)
  bool converged = true;   // false: a distributed allocator stopped at its iteration limit
  bool agreed = true;      // false: the robots' own views of the assignment differ
};

// A centralized solver.
class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual Solution solve(const CostMatrix& costs) = 0;  // costs: robots x targets; throws on NaN
};

// How a distributed allocator's vectors travel (src/net/message.h).
enum class WireFormat {
  kXPref,  // Q|ip|XPREF|<round>|<m>|<v0>|t0|...: the vector has one value per target
  kBid,    // Q|ip|BID|<round>|<target>|<amount>: the vector is {target or -1, amount}
  // Q|ip|PREF|<m>|<v0>|t0|...: Appendix C's own exchange. No round numbers: round 0's vector
  // is the initial PREF; after every advance() the robot re-sends a plain PREF with its row,
  // forgets the others' rows and waits for a new PREF from each. Rows are the other robots in
  // the order learnt, the robot itself last; its own row is kept as computed (not rounded by
  // the wire); received values are taken by position.
  kThesisPref,
};

// The outcome of one round on one robot.
struct Step {
  bool done = false;             // true: this robot has its final answer
  std::vector<double> outgoing;  // vector to publish for the next round; when done, the vector
                                 // to keep answering with if others still ask for later rounds
  Assignment assignment;         // when done: this robot's view of every robot's target
  int own_target = -1;           // when done: the target this robot goes to (-1: none)
  bool converged = true;         // when done: false if it stopped at its iteration limit
  std::string detail;            // when done: how it ended, for the result (may be empty)
};

// One robot's instance of a distributed allocator.
class DistributedAllocator {
 public:
  virtual ~DistributedAllocator() = default;
  virtual WireFormat wire() const = 0;  // how its vectors are carried
  // Starts a decision: `robots` rows in all, this robot is `self_row`, `own_costs` its costs
  // to every target. Returns the round-0 vector to publish.
  virtual std::vector<double> begin(int robots, int self_row,
                                    std::span<const double> own_costs) = 0;
  // All robots' round-`round` vectors, in row order, as received (own included). Returns the
  // round+1 vector to publish, or done. Throws std::invalid_argument on malformed vectors.
  virtual Step advance(int round, const std::vector<std::vector<double>>& received) = 0;
};

}  // namespace garcia::alloc
