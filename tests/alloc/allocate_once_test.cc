// allocate_once: the document of one allocator on one matrix (what `arena allocate` prints and
// the Python package's allocate() returns): fields, the tie-break, costs on the matrix as given,
// the distributed fields, an in-process allocator, and its errors.
#include "alloc/allocate_once.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "alloc/registry.h"

namespace garcia::alloc {
namespace {

AllocateRequest request(const std::string& name, std::vector<std::vector<double>> rows) {
  AllocateRequest r;
  r.allocator = name;
  r.costs = CostMatrix::from_rows(rows);
  return r;
}

TEST(AllocateOnce, HungarianGivesTheOptimumWithEveryFieldInOrder) {
  AllocatorRegistry reg;
  const auto j = allocate_once(reg, request("hungarian", {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"allocator", "assignment", "valid", "cost", "solve_ms",
                                            "robots", "targets", "tiebreak"}));
  EXPECT_EQ(j["assignment"], (std::vector<int>{1, 0, 2}));
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), 5.0);  // on the costs as given, not tie-broken
  EXPECT_TRUE(j["tiebreak"].get<bool>());
  EXPECT_GE(j["solve_ms"].get<double>(), 0.0);
}

TEST(AllocateOnce, TheTieBreakSeedDecidesBetweenEqualCosts) {
  AllocatorRegistry reg;
  AllocateRequest r = request("hungarian", {{1, 1}, {1, 1}});
  std::set<std::vector<int>> seen;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    r.tiebreak_seed = seed;
    seen.insert(allocate_once(reg, r)["assignment"].get<std::vector<int>>());
    EXPECT_EQ(allocate_once(reg, r)["assignment"], allocate_once(reg, r)["assignment"]);
  }
  EXPECT_EQ(seen.size(), 2u);  // both optimal assignments occur across seeds
  r.tiebreak_seed.reset();
  EXPECT_FALSE(allocate_once(reg, r)["tiebreak"].get<bool>());
}

TEST(AllocateOnce, DistributedAllocatorsReportTheirRounds) {
  AllocatorRegistry reg;
  const auto j = allocate_once(reg, request("auction", {{1, 5}, {5, 1}}));
  EXPECT_EQ(j["assignment"], (std::vector<int>{0, 1}));
  EXPECT_TRUE(j.contains("rounds") && j.contains("messages") && j.contains("converged") &&
              j.contains("agreed"));
  EXPECT_GT(j["rounds"].get<int>(), 0);
}

TEST(AllocateOnce, CbbaReportsItsRoundsToo) {  // centralized, but played in rounds
  AllocatorRegistry reg;
  AllocateRequest r = request("cbba", {{1, 2}, {2, 100}});
  r.tiebreak_seed.reset();
  const auto j = allocate_once(reg, r);
  EXPECT_EQ(j["assignment"], (std::vector<int>{0, 1}));  // greedy's, not the optimum {1, 0}
  EXPECT_GT(j["rounds"].get<int>(), 0);
  EXPECT_EQ(j["messages"].get<int>(), 2 * j["rounds"].get<int>());
  EXPECT_TRUE(j["converged"].get<bool>() && j["agreed"].get<bool>());
}

// A centralized allocator of the process that gives every robot target 0.
class AllZero : public Allocator {
 public:
  Solution solve(const CostMatrix& c) override {
    Solution s;
    s.assignment.assign(static_cast<std::size_t>(c.rows()), 0);
    return s;
  }
};

TEST(AllocateOnce, AnInvalidAnswerIsReportedNotHidden) {
  AllocatorRegistry reg;
  reg.add("all-zero", "test", [](const Params&) { return std::make_unique<AllZero>(); });
  const auto j = allocate_once(reg, request("all-zero", {{1, 2}, {3, 4}}));
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_NE(j["invalid_because"].get<std::string>().find("target 0"), std::string::npos);
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), 4.0);
}

TEST(AllocateOnce, UnknownNamesBadParamsAndNaNThrowInvalidArgument) {
  AllocatorRegistry reg;
  EXPECT_THROW(allocate_once(reg, request("telepathy", {{1}})), std::invalid_argument);
  AllocateRequest p = request("hungarian", {{1}});
  p.params["beta"] = "2";
  EXPECT_THROW(allocate_once(reg, p), std::invalid_argument);
  EXPECT_THROW(allocate_once(reg, request("hungarian", {{1, std::nan("")}})),
               std::invalid_argument);
}

}  // namespace
}  // namespace garcia::alloc
