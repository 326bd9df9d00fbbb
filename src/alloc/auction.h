// Bertsekas' auction, run as a synchronous distributed algorithm (Jacobi auction with
// epsilon-scaling). Every robot replicates the whole auction state (prices, owners) and
// updates it from the same round's bids, so all robots agree; each computes only its own bid.
//
// Round k: every robot without a target bids for its best target j (value = -cost - price),
// raising j's price by (best - second best) + eps; robots holding a target publish {-1, 0}.
// Every target goes to its highest bid (ties: lower row); the previous owner loses it. A phase
// ends when every row holds a target; eps is then divided by `scaling` (keeping the prices,
// releasing all targets) until it reaches `epsilon`; the last phase's assignment is within
// N*epsilon of optimal, N = max(n, m).
//
// Rectangular problems are made square, N x N: with more robots than targets, N - m dummy
// targets of cost 0 for everyone (a robot that wins one gets -1); with fewer robots, N - n
// dummy robots of cost 0, whose bids every robot computes itself from the shared state (they
// need no messages). Padding with equal costs keeps the optimum and the N*eps bound.
//
// Vector (BID): {target, amount}, target in [0, N) (>= m: a dummy target) or -1 for no bid;
// amount = the new price in cost units. Prices are integer multiples of `epsilon`; receivers
// snap amounts to that grid, so a price survives the wire's 6 significant digits exactly while
// it stays below 10^6 * epsilon. A bid not above the current price is ignored.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

struct AuctionConfig {
  double epsilon = 1e-3;       // final bid increment (cost units); result within N*epsilon
  double epsilon_start = 1.0;  // first phase's increment; 0 or <= epsilon: no scaling
  double scaling = 8.0;        // eps divisor between phases (> 1)
  int max_rounds = 1000000;    // stop (converged = false) after this many rounds
};
AuctionConfig auction_config_from(const Params& params);  // keys as the fields; throws

class AuctionState;  // the replicated auction state (auction.cc)

// One robot's instance.
class AuctionRobot : public DistributedAllocator {
 public:
  explicit AuctionRobot(AuctionConfig config = {});
  ~AuctionRobot() override;
  WireFormat wire() const override { return WireFormat::kBid; }
  std::vector<double> begin(int robots, int self_row, std::span<const double> own_costs) override;
  Step advance(int round, const std::vector<std::vector<double>>& received) override;

 private:
  AuctionConfig config_;                 // parameters
  std::unique_ptr<AuctionState> state_;  // replicated state
  std::vector<double> costs_;            // this robot's row
  int self_ = 0;                         // this robot's row index
};

// The same auction with one shared state (every row's bid computed here): the centralized
// solver, identical rounds and result to running AuctionRobot on every robot.
class AuctionAllocator : public Allocator {
 public:
  explicit AuctionAllocator(AuctionConfig config = {}) : config_(config) {}
  Solution solve(const CostMatrix& costs) override;  // rounds and messages as if distributed

 private:
  AuctionConfig config_;  // parameters
};

}  // namespace garcia::alloc
