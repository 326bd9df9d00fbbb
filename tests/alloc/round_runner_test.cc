#include "alloc/round_runner.h"

#include <gtest/gtest.h>

#include <memory>

namespace garcia::alloc {
namespace {

TEST(WireRound, SixSignificantDigitsOfAFloat) {
  EXPECT_DOUBLE_EQ(wire_round(0.29289321881), static_cast<double>(0.292893f));
  EXPECT_DOUBLE_EQ(wire_round(1e-5), static_cast<double>(1e-05f));
  EXPECT_DOUBLE_EQ(wire_round(0.9999999), 1.0);
  EXPECT_DOUBLE_EQ(wire_round(123456.7), 123457.0);
  EXPECT_EQ(wire_round_vector({3.0, 0.123456789}, WireFormat::kBid),
            (std::vector<double>{3.0, 0.123456789}));
  EXPECT_DOUBLE_EQ(wire_round_vector({0.123456789}, WireFormat::kXPref)[0],
                   static_cast<double>(0.123457f));
}

// A scripted robot: publishes its row index plus 0.1234567, finishes after `rounds` rounds,
// and appends every round's received vectors to `sink` (if given).
using Seen = std::vector<std::vector<std::vector<double>>>;
class Echo : public DistributedAllocator {
 public:
  explicit Echo(int rounds, std::shared_ptr<Seen> sink = nullptr,
                WireFormat wire = WireFormat::kXPref)
      : rounds_(rounds), sink_(std::move(sink)), wire_(wire) {}
  WireFormat wire() const override { return wire_; }
  std::vector<double> begin(int, int self, std::span<const double>) override {
    self_ = self;
    return {static_cast<double>(self) + 0.1234567};
  }
  Step advance(int round, const std::vector<std::vector<double>>& rx) override {
    if (sink_) sink_->push_back(rx);
    Step s;
    s.outgoing = {static_cast<double>(self_) + 0.1234567};
    if (round + 1 >= rounds_) {
      s.done = true;
      s.own_target = self_;
      s.assignment = {0, 1, 2};
    }
    return s;
  }

 private:
  int rounds_;                  // rounds before done
  std::shared_ptr<Seen> sink_;  // where received vectors go
  int self_ = 0;                // row
  WireFormat wire_;             // as told
};

// Appendix C's exchange: a robot sees the others' rows as the wire rounds them, its own exact.
TEST(RunRounds, ThesisPrefKeepsTheOwnRowExact) {
  auto seen = std::make_shared<Seen>();
  int made = 0;
  run_rounds(CostMatrix(2, 2, 1.0), [&]() -> std::unique_ptr<DistributedAllocator> {
    return std::make_unique<Echo>(1, made++ == 0 ? seen : nullptr, WireFormat::kThesisPref);
  });
  ASSERT_EQ(seen->size(), 1u);                                 // robot 0's only round
  EXPECT_EQ((*seen)[0][0][0], 0.1234567);                      // its own, exact
  EXPECT_EQ((*seen)[0][1][0], static_cast<double>(1.12346f));  // robot 1's, off the wire
}

TEST(RunRounds, CountsRoundsAndMessagesAndRoundsValues) {
  const CostMatrix c(3, 3, 1.0);
  const Solution s = run_rounds(c, [] { return std::make_unique<Echo>(4); });
  EXPECT_EQ(s.rounds, 4);
  EXPECT_EQ(s.iterations, 4);  // a distributed allocator's iterations are its rounds
  EXPECT_EQ(s.messages, 4 * 3 * 2);
  EXPECT_EQ(s.assignment, (Assignment{0, 1, 2}));
  EXPECT_TRUE(s.agreed);
  EXPECT_TRUE(s.converged);
}

TEST(RunRounds, StopsAtTheLimit) {
  RunnerOptions o;
  o.max_rounds = 5;
  const Solution s = run_rounds(
      CostMatrix(2, 2, 1.0), [] { return std::make_unique<Echo>(100); }, o);
  EXPECT_FALSE(s.converged);
  EXPECT_FALSE(s.agreed);
  EXPECT_EQ(s.rounds, 5);
  EXPECT_EQ(s.iterations, 5);
}

TEST(RunRounds, EveryRobotSeesRoundedValuesItsOwnIncluded) {
  auto seen = std::make_shared<Seen>();
  run_rounds(CostMatrix(2, 1, 1.0), [&] { return std::make_unique<Echo>(1, seen); });
  ASSERT_EQ(seen->size(), 2u);  // one round, two robots
  for (const auto& rx : *seen) {
    ASSERT_EQ(rx.size(), 2u);
    EXPECT_DOUBLE_EQ(rx[0][0], static_cast<double>(0.123457f));
    EXPECT_DOUBLE_EQ(rx[1][0], static_cast<double>(1.12346f));
  }
}

}  // namespace
}  // namespace garcia::alloc
