#include "alloc/coupled_selection_thesis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "alloc/round_runner.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

Solution run(const CostMatrix& c, ThesisSelectionConfig cfg = {}) {
  return run_rounds(c, [cfg] { return std::make_unique<ThesisCoupledSelectionRobot>(cfg); });
}

TEST(CoupledSelectionThesis, StartsAtOneMinusDOverDmax) {
  ThesisCoupledSelectionRobot r;
  const std::vector<double> d = {1.0, 4.0, 2.0};
  const std::vector<double> x = r.begin(3, 2, d);
  ASSERT_EQ(x.size(), 3u);
  EXPECT_FLOAT_EQ(static_cast<float>(x[0]), 0.75f);
  EXPECT_FLOAT_EQ(static_cast<float>(x[1]), 0.0f);  // the farthest target starts at 0
  EXPECT_FLOAT_EQ(static_cast<float>(x[2]), 0.5f);
}

TEST(CoupledSelectionThesis, UpdateAsListed) {
  // Two robots, two targets; robot 1 updates its row in place with the listing's formula.
  ThesisCoupledSelectionRobot r;
  const std::vector<double> d = {1.0, 2.0};
  r.begin(2, 1, d);
  const Step s = r.advance(0, {{0.2, 0.4}, {0.5, 0.1}});
  float x0 = 0.5f;                                                // colsum = 0.2, rowsum = 0.1
  x0 += 1.0f * x0 * (1 - (x0 * x0 - 0.2f * 0.2f - 0.1f * 0.1f));  // float, as C++98 compiles it
  float x1 = 0.1f;  // colsum = 0.4, rowsum = the new x0
  x1 += 1.0f * x1 * (1 - (x1 * x1 - 0.4f * 0.4f - x0 * x0));
  x0 = x0 >= .99999f ? 1 : x0;
  ASSERT_EQ(s.outgoing.size(), 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(s.outgoing[0]), x0);
  EXPECT_FLOAT_EQ(static_cast<float>(s.outgoing[1]), x1);
}

// The matrices the transcribed listing (tests/thesis) printed as robot (0,0) beside robot (0,4),
// targets (2,1), (2,3), (3,2): its own row last, the other's as received.
TEST(CoupledSelectionThesis, FollowsTheListingsOwnPrintout) {
  ThesisCoupledSelectionRobot r;
  EXPECT_EQ(r.wire(), WireFormat::kThesisPref);
  const std::vector<double> d = {std::sqrt(5.0), std::sqrt(13.0), std::sqrt(13.0)};
  const std::vector<double> x0 = r.begin(2, 1, d);
  EXPECT_EQ(wire_round_vector(x0, r.wire()), (std::vector<double>{wire_round(0.379826), 0, 0}));
  // Iteration #1: other [0, 0.704856, 0]; "needed:2 decided:0".
  Step s = r.advance(0, {{0, wire_round(0.704856), 0}, x0});
  EXPECT_FALSE(s.done);
  EXPECT_EQ(wire_round(s.outgoing[0]), wire_round(0.704856));
  EXPECT_EQ(s.outgoing[1], 0);
  // Iteration #2: other [0, 1, 0]; "needed:2 decided:1"; own row reaches 1.
  s = r.advance(1, {{0, 1, 0}, s.outgoing});
  EXPECT_FALSE(s.done);
  EXPECT_EQ(s.outgoing, (std::vector<double>{1, 0, 0}));
  // Iteration #3: "needed:2 decided:2"; it takes the first 1 of its own row.
  s = r.advance(2, {{0, 1, 0}, s.outgoing});
  EXPECT_TRUE(s.done);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.own_target, 0);
  EXPECT_EQ(s.assignment, (Assignment{1, 0}));
}

TEST(CoupledSelectionThesis, LivelockSaysSoInItsDetail) {
  // Targets (1,2), (2,1) are equally far from (0,0): that robot's row starts at 0 and stays
  // there, the other's reaches one 1, so decided is 1 of needed 2 for ever.
  ThesisSelectionConfig cfg;
  cfg.max_iterations = 20;
  const CostMatrix c = distance_costs({{0, 0}, {0, 4}}, {{1, 2}, {2, 1}});
  const Solution s = run(c, cfg);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.rounds, 20);
  ThesisCoupledSelectionRobot r(cfg);
  const std::vector<double> mine = r.begin(2, 1, c.row(0));
  EXPECT_EQ(mine, (std::vector<double>{0, 0}));
  Step step;
  for (int k = 0; k < 20 && !step.done; ++k) step = r.advance(k, {{1, 0}, mine});
  EXPECT_TRUE(step.done);
  EXPECT_FALSE(step.converged);
  EXPECT_NE(step.detail.find("needed:2 decided:1"), std::string::npos) << step.detail;
}

TEST(CoupledSelectionThesis, OneTargetStaysAtZeroAndNeverConverges) {
  // Thesis, Chapter IV: with one target the matrix "would instantly stabilize to all zeros".
  ThesisSelectionConfig cfg;
  cfg.max_iterations = 50;
  const CostMatrix c = distance_costs({{0, 0}, {3, 3}, {6, 1}}, {{2, 2}});
  const Solution s = run(c, cfg);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.assignment, (Assignment{-1, -1, -1}));
  EXPECT_EQ(s.rounds, 50);
}

TEST(CoupledSelectionThesis, SingleRobotSingleTargetTakesIt) {
  const Solution s = run(CostMatrix::from_rows({{3.0}}));
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.assignment, Assignment{0});
}

TEST(CoupledSelectionThesis, ConvergesOnlySometimes) {
  ThesisSelectionConfig cfg;
  cfg.max_iterations = 200;
  Rng rng(61);
  int valid = 0, total = 0, square_valid = 0;
  for (int t = 0; t < 300; ++t) {
    const auto in = testing::random_instance(rng, 2, 4);
    const Solution s = run(in.costs, cfg);
    ++total;
    const bool ok = s.converged && s.agreed && is_valid(s.assignment, in.n, in.m);
    valid += ok;
    if (ok && in.n == in.m) ++square_valid;
  }
  EXPECT_GT(square_valid, 0) << "some square problems converge (Figure 25)";
  EXPECT_LT(valid, total * 9 / 10) << "the listing's update fails often";
}

}  // namespace
}  // namespace garcia::alloc
