#include "alloc/coupled_selection.h"

#include <gtest/gtest.h>

#include "alloc/round_runner.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

Solution run(const CostMatrix& c, CoupledSelectionConfig cfg = {}, bool wire = true) {
  RunnerOptions o;
  o.wire_rounding = wire;
  return run_rounds(
      c, [cfg] { return std::make_unique<CoupledSelectionRobot>(cfg); }, o);
}

TEST(CoupledSelection, ValidInAtLeast99PercentIncludingRectangular) {
  Rng rng(41);
  int valid = 0, total = 0, rect = 0, rect_valid = 0;
  for (int t = 0; t < 1000; ++t) {
    const auto in = testing::random_instance(rng);
    const Solution s = run(in.costs);
    EXPECT_TRUE(s.agreed) << "robots disagree on instance " << t;
    const bool ok = s.converged && is_valid(s.assignment, in.n, in.m);
    ++total;
    valid += ok;
    if (in.n != in.m) {
      ++rect;
      rect_valid += ok;
    }
  }
  EXPECT_GE(valid, 990) << valid << " of " << total;
  EXPECT_GE(rect, 700);
  EXPECT_GE(rect_valid * 100, rect * 99) << rect_valid << " of " << rect << " rectangular";
}

TEST(CoupledSelection, ExactTiesAreBrokenDeterministically) {
  // Two robots at the same cell, two targets at the same distance: only the jitter differs.
  const CostMatrix c = distance_costs({{5, 5}, {5, 5}}, {{5, 3}, {5, 7}});
  const Solution a = run(c), b = run(c);
  EXPECT_TRUE(a.converged);
  EXPECT_TRUE(is_valid(a.assignment, 2, 2));
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_EQ(a.rounds, b.rounds);
}

TEST(CoupledSelection, OneTargetManyRobots) {  // the thesis's failure case
  const CostMatrix c = distance_costs({{0, 0}, {3, 3}, {6, 1}}, {{2, 2}});
  const Solution s = run(c);
  EXPECT_TRUE(s.converged);
  EXPECT_TRUE(is_valid(s.assignment, 3, 1));
}

TEST(CoupledSelection, PrefersNearTargets) {
  // Each robot sits on its own target: the start values already favour the diagonal.
  const CostMatrix c = distance_costs({{0, 0}, {0, 9}, {9, 0}}, {{0, 0}, {0, 9}, {9, 0}});
  const Solution s = run(c);
  EXPECT_EQ(s.assignment, (Assignment{0, 1, 2}));
  EXPECT_GT(s.rounds, 1);
  EXPECT_EQ(s.messages, static_cast<long long>(s.rounds) * 6);
}

TEST(CoupledSelection, GrowthIsThePublishedBracket) {
  const std::vector<double> x = {0.5, 0.2, 0.1, 0.3};  // 2 x 2
  // entry (0,0): 1 - 0.25 - beta*0.1^2 - beta*0.2^2
  EXPECT_DOUBLE_EQ(selection_growth(x, 2, 2, 0, 0, 2.0), 1 - 0.25 - 2 * 0.01 - 2 * 0.04);
}

TEST(CoupledSelection, ParamsAreChecked) {
  EXPECT_EQ(coupled_selection_config_from({{"beta", "0.75"}}).beta, 0.75);
  EXPECT_THROW(coupled_selection_config_from({{"dt", "2"}}), std::invalid_argument);
  EXPECT_THROW(coupled_selection_config_from({{"kappa", "-1"}}), std::invalid_argument);
  EXPECT_THROW(coupled_selection_config_from({{"nope", "1"}}), std::invalid_argument);
}

TEST(CoupledSelection, RejectsMalformedRows) {
  CoupledSelectionRobot r;
  const std::vector<double> own = {1.0, 2.0};
  r.begin(2, 1, own);
  EXPECT_THROW(r.advance(0, {{0.5, 0.5}}), std::invalid_argument);
  EXPECT_THROW(r.advance(0, {{0.5, 0.5}, {0.5}}), std::invalid_argument);
  EXPECT_THROW(r.advance(0, {{0.5, 0.5}, {0.5, -3}}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
