#include "alloc/auction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "alloc/index.h"
#include "alloc/params.h"

namespace garcia::alloc {

AuctionConfig auction_config_from(const Params& params) {
  AuctionConfig c;
  ParamReader r(params, "auction");
  r.get("epsilon", &c.epsilon, 1e-9, 1e9);
  r.get("epsilon_start", &c.epsilon_start, 0, 1e12);
  r.get("scaling", &c.scaling, 1.000001, 1e6);
  r.get("max_rounds", &c.max_rounds, 1, 1000000000);
  r.finish();
  return c;
}

// One bid: row bids `quanta` (the new price, in units of epsilon) for `target`; -1 = none.
struct Bid {
  int target = -1;
  long long quanta = 0;
};

// The state every robot replicates: prices and owners of the N x N padded problem.
class AuctionState {
 public:
  AuctionState(int robots, int targets, const AuctionConfig& c)
      : n_(robots),
        m_(targets),
        size_(std::max(robots, targets)),
        q_(c.epsilon),
        price_(at(size_), 0),
        owner_(at(size_), -1),
        holds_(at(size_), -1) {
    step_ = 1;
    if (c.epsilon_start > c.epsilon) step_ = std::max(1LL, std::llround(c.epsilon_start / q_));
    scaling_ = c.scaling;
  }
  int size() const { return size_; }
  int robots() const { return n_; }
  double quantum() const { return q_; }

  // The bid of a row that sees `costs` (m real targets; dummy targets cost 0). Dummy rows
  // pass an empty span: they see cost 0 everywhere.
  Bid bid(int row, std::span<const double> costs) const {
    if (holds_[at(row)] >= 0) return {};
    double w1 = -std::numeric_limits<double>::infinity(), w2 = w1;
    int j1 = -1;
    for (int j = 0; j < size_; ++j) {
      const double c = (j < m_ && !costs.empty()) ? costs[at(j)] : 0.0;
      const double w = -c - static_cast<double>(price_[at(j)]) * q_;
      if (w > w1) {
        w2 = w1;
        w1 = w;
        j1 = j;
      } else if (w > w2) {
        w2 = w;
      }
    }
    long long gap = 0;  // floor((w1 - w2) / q): the bid keeps eps-complementary slackness
    if (std::isfinite(w2)) gap = static_cast<long long>(std::floor((w1 - w2) / q_));
    return {j1, price_[at(j1)] + gap + step_};
  }
  // Applies one round's bids (one per row, dummy rows included).
  void apply(const std::vector<Bid>& bids) {
    std::vector<int> best(at(size_), -1);
    for (int r = 0; r < size_; ++r) {
      const Bid& b = bids[at(r)];
      if (b.target < 0 || holds_[at(r)] >= 0) continue;
      if (b.quanta <= price_[at(b.target)]) continue;  // not a raise (lost precision)
      int& w = best[at(b.target)];
      if (w < 0 || b.quanta > bids[at(w)].quanta) w = r;
    }
    for (int j = 0; j < size_; ++j) {
      const int w = best[at(j)];
      if (w < 0) continue;
      if (owner_[at(j)] >= 0) holds_[at(owner_[at(j)])] = -1;
      owner_[at(j)] = w;
      holds_[at(w)] = j;
      price_[at(j)] = bids[at(w)].quanta;
    }
  }
  // After apply(): true once the last phase is complete. Starts the next phase when one ends.
  bool settle() {
    if (std::find(holds_.begin(), holds_.end(), -1) != holds_.end()) return false;
    if (step_ == 1) return true;
    step_ = std::max(1LL, static_cast<long long>(static_cast<double>(step_) / scaling_));
    std::fill(owner_.begin(), owner_.end(), -1);
    std::fill(holds_.begin(), holds_.end(), -1);
    return false;
  }
  Assignment assignment() const {  // real robots only; dummy targets become -1
    Assignment a(at(n_), -1);
    for (int i = 0; i < n_; ++i) a[at(i)] = holds_[at(i)] < m_ ? holds_[at(i)] : -1;
    return a;
  }

 private:
  int n_, m_, size_;              // robots, targets, padded size
  double q_;                      // price quantum = final epsilon
  long long step_ = 1;            // this phase's increment, in quanta
  double scaling_ = 8;            // step divisor between phases
  std::vector<long long> price_;  // per target, in quanta
  std::vector<int> owner_;        // per target: row or -1
  std::vector<int> holds_;        // per row: target or -1
};

AuctionRobot::AuctionRobot(AuctionConfig config) : config_(config) {}
AuctionRobot::~AuctionRobot() = default;

namespace {
std::vector<double> to_vector(const Bid& b, double q) {
  return {static_cast<double>(b.target), static_cast<double>(b.quanta) * q};
}
}  // namespace

std::vector<double> AuctionRobot::begin(int robots, int self_row,
                                        std::span<const double> own_costs) {
  if (robots < 1 || self_row < 0 || self_row >= robots)
    throw std::invalid_argument("auction: self_row must be in [0, robots)");
  for (double c : own_costs)
    if (!std::isfinite(c)) throw std::invalid_argument("auction: costs must be finite");
  state_ = std::make_unique<AuctionState>(robots, static_cast<int>(own_costs.size()), config_);
  self_ = self_row;
  costs_.assign(own_costs.begin(), own_costs.end());
  return to_vector(state_->bid(self_, costs_), state_->quantum());
}

Step AuctionRobot::advance(int round, const std::vector<std::vector<double>>& received) {
  if (!state_) throw std::logic_error("auction: advance() before begin()");
  const int n = state_->robots(), size = state_->size();
  if (static_cast<int>(received.size()) != n)
    throw std::invalid_argument("auction: expected one bid per robot (" + std::to_string(n) +
                                "), got " + std::to_string(received.size()));
  std::vector<Bid> bids(at(size));
  for (int r = 0; r < n; ++r) {
    const std::vector<double>& v = received[at(r)];
    if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || v[0] != std::floor(v[0]) ||
        v[0] < -1 || v[0] >= size)
      throw std::invalid_argument("auction: robot " + std::to_string(r) +
                                  " sent a malformed bid (expected {target, amount})");
    bids[at(r)].target = static_cast<int>(v[0]);
    bids[at(r)].quanta = std::llround(v[1] / state_->quantum());
  }
  for (int r = n; r < size; ++r) bids[at(r)] = state_->bid(r, {});  // dummy robots
  state_->apply(bids);
  Step s;
  const bool finished = state_->settle();
  if (finished || round + 1 >= config_.max_rounds) {
    s.done = true;
    s.converged = finished;
    s.assignment = state_->assignment();
    s.own_target = s.assignment[at(self_)];
    s.outgoing = {-1.0, 0.0};
    return s;
  }
  s.outgoing = to_vector(state_->bid(self_, costs_), state_->quantum());
  return s;
}

Solution AuctionAllocator::solve(const CostMatrix& costs) {
  costs.check_finite();
  const int n = costs.rows();
  Solution sol;
  sol.assignment.assign(at(n), -1);
  if (n == 0) return sol;
  AuctionState state(n, costs.cols(), config_);
  const long long per_round = static_cast<long long>(n) * (n - 1);
  std::vector<Bid> bids(at(state.size()));
  for (int round = 0;; ++round) {
    for (int r = 0; r < state.size(); ++r)
      bids[at(r)] = state.bid(r, r < n ? costs.row(r) : std::span<const double>());
    state.apply(bids);
    sol.messages += per_round;
    sol.rounds = round + 1;
    sol.iterations = sol.rounds;
    const bool finished = state.settle();
    if (finished || round + 1 >= config_.max_rounds) {
      sol.converged = finished;
      break;
    }
  }
  sol.assignment = state.assignment();
  return sol;
}

}  // namespace garcia::alloc
