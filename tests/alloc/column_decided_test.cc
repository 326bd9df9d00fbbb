#include "alloc/column_decided.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "alloc/greedy.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

using testing::random_instance;

// Appendix H transcribed statement by statement (prefs as pair<float, string>, the int rank
// matrix, the unsigned `needed` of ResolveConflicts), as the reference for the faithful
// implementation. FillPrefMatrix for ints is not listed: ranks 1..m by the sorted prefs.
Assignment appendix_h_literal(const CostMatrix& c) {
  using Pref = std::pair<float, std::string>;
  const int numOfRobots = c.rows(), numOfTargets = c.cols();
  std::vector<std::vector<Pref>> prefs(static_cast<std::size_t>(numOfRobots));
  for (int i = 0; i < numOfRobots; ++i) {
    for (int j = 0; j < numOfTargets; ++j)
      prefs[static_cast<std::size_t>(i)].push_back(
          {static_cast<float>(c.at(i, j)), "t" + std::to_string(j)});
    std::sort(prefs[static_cast<std::size_t>(i)].begin(), prefs[static_cast<std::size_t>(i)].end());
  }
  std::vector<std::vector<int>> pMat(static_cast<std::size_t>(numOfRobots),
                                     std::vector<int>(static_cast<std::size_t>(numOfTargets)));
  for (int i = 0; i < numOfRobots; ++i)
    for (int r = 0; r < numOfTargets; ++r) {
      const int target = std::stoi(
          prefs[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)].second.substr(1));
      pMat[static_cast<std::size_t>(i)][static_cast<std::size_t>(target)] = r + 1;
    }
  auto unsort = [](const Pref& l, const Pref& r) { return l.second < r.second; };
  int needed = (numOfRobots - numOfTargets <= 0) ? numOfRobots : numOfTargets;
  int decided = 0, curCol = 0;
  long long guard = 0;
  while (decided != needed) {
    if (++guard > 1000000) return {};
    if (curCol == 0) decided = 0;
    std::vector<int> conflictedRows;
    for (unsigned int i = 0; i < pMat.size(); i++)
      if (pMat.at(i).at(static_cast<std::size_t>(curCol)) == 1)
        conflictedRows.push_back(static_cast<int>(i));
    if (conflictedRows.size() > 1) {
      unsigned int prefSize = static_cast<unsigned int>(pMat.at(0).size());
      unsigned int rowSize = static_cast<unsigned int>(pMat.size());
      int rneeded = static_cast<int>((rowSize - prefSize <= 0) ? rowSize : prefSize);
      int closest = conflictedRows.at(0);
      for (unsigned int cur = 1; cur < conflictedRows.size(); cur++) {
        std::vector<Pref> rob1 = prefs[static_cast<std::size_t>(conflictedRows[cur])];
        std::vector<Pref> rob2 = prefs[static_cast<std::size_t>(closest)];
        std::sort(rob1.begin(), rob1.end(), unsort);
        std::sort(rob2.begin(), rob2.end(), unsort);
        if (rob1[static_cast<std::size_t>(curCol)].first <
            rob2[static_cast<std::size_t>(curCol)].first)
          closest = conflictedRows[cur];
      }
      decided++;
      while (!conflictedRows.empty()) {
        int row = conflictedRows.back();
        conflictedRows.pop_back();
        if (row != closest) {
          for (unsigned int curPref = 0; curPref < prefSize; curPref++) {
            int newpref = pMat.at(static_cast<std::size_t>(row)).at(curPref) - 1;
            if ((newpref > 0) && (decided != rneeded))
              pMat.at(static_cast<std::size_t>(row)).at(curPref) = newpref;
            else
              pMat.at(static_cast<std::size_t>(row)).at(curPref) = 0;
          }
        }
      }
    } else if (conflictedRows.size() == 1) {
      decided++;
    }
    curCol++;
    if (curCol >= numOfTargets) curCol = 0;
  }
  Assignment a(static_cast<std::size_t>(numOfRobots), -1);
  for (int i = 0; i < numOfRobots; ++i)
    for (int j = 0; j < numOfTargets; ++j)
      if (pMat[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] == 1) {
        a[static_cast<std::size_t>(i)] = j;
        break;
      }
  return a;
}

CostMatrix float_costs(CostMatrix c) {  // the listing keeps distances as floats
  for (int i = 0; i < c.rows(); ++i)
    for (int j = 0; j < c.cols(); ++j) c.at(i, j) = static_cast<float>(c.at(i, j));
  return c;
}

TEST(ColumnDecidedThesis, MatchesTheListingTranscribed) {
  Rng rng(7);
  for (int t = 0; t < 1500; ++t) {
    const int max_size = t < 1000 ? 8 : 13;  // > 10 targets exercises the key-order quirk
    const CostMatrix c = float_costs(random_instance(rng, 1, max_size).costs);
    const Assignment expect = appendix_h_literal(c);
    ASSERT_FALSE(expect.empty()) << "the transcription did not terminate";
    ASSERT_EQ(column_decided_thesis(c), expect) << "instance " << t;
  }
}

TEST(ColumnDecidedThesis, EqualsGreedyWhenRobotsDoNotOutnumberTargets) {
  Rng rng(11);
  int checked = 0;
  for (int t = 0; t < 2000; ++t) {
    const auto in = random_instance(rng);
    if (in.n > in.m) continue;
    const Assignment a = column_decided_thesis(in.costs);
    EXPECT_TRUE(is_valid(a, in.n, in.m)) << validity_problem(a, in.n, in.m);
    EXPECT_EQ(a, greedy_assignment(in.costs)) << "instance " << t;
    ++checked;
  }
  EXPECT_GE(checked, 1000);
}

// Four robots, three targets. Column 0: only robot 0 ranks t0 first (decided 1). Column 1:
// robots 1 and 2 both rank t1 first; robot 2 is nearer, robot 1 shifts down and its 1 moves to
// t0, a column already counted (decided 2). Column 2: robot 3 alone (decided 3 = needed): the
// loop ends with robots 0 and 1 both holding t0.
TEST(ColumnDecidedThesis, ReproducesTwoRobotsOnOneTarget) {
  const CostMatrix c = CostMatrix::from_rows({{1.0, 5.0, 9.0},    // robot 0
                                              {3.0, 2.0, 9.0},    // robot 1
                                              {5.0, 1.0, 9.0},    // robot 2
                                              {9.0, 9.0, 1.0}});  // robot 3
  const Assignment a = column_decided_thesis(c);
  EXPECT_EQ(a, (Assignment{0, 0, 1, 2}));
  EXPECT_FALSE(is_valid(a, 4, 3));
  EXPECT_EQ(validity_problem(a, 4, 3), "target 0 given to robots 0 and 1");
  const Assignment fixed = column_decided_corrected(c);
  EXPECT_TRUE(is_valid(fixed, 4, 3));
  EXPECT_EQ(fixed, (Assignment{0, -1, 1, 2}));
}

// The same flaw with grid cells and the thesis's tie-break, the way the testbed meets it:
// robots at (0,0), (0,3), (0,5), (9,9); targets at (0,1), (0,4), (9,8). Robots 1 and 2 tie
// for t1 up to the tie-break; whichever loses falls back to t0, already counted for robot 0.
TEST(ColumnDecidedThesis, ReproducesTheFlawOnAGrid) {
  CostMatrix c = distance_costs({{0, 0}, {0, 3}, {0, 5}, {9, 9}}, {{0, 1}, {0, 4}, {9, 8}});
  Rng rng(1);
  add_tiebreak(c, rng);
  const Assignment a = column_decided_thesis(c);
  EXPECT_FALSE(is_valid(a, 4, 3)) << "got " << a[0] << a[1] << a[2] << a[3];
  EXPECT_EQ(std::count(a.begin(), a.end(), 0), 2);  // robot 0 and a loser share t0
}

// The registry adapter reports the live column visits in Solution::iterations: the count the
// episode used to replay from the matrix after the fact.
TEST(ColumnDecided, SolutionReportsTheColumnVisits) {
  const CostMatrix two = CostMatrix::from_rows(
      {{1.0, 5.0, 9.0}, {3.0, 2.0, 9.0}, {5.0, 1.0, 9.0}, {9.0, 9.0, 1.0}});
  const Solution s = ColumnDecidedAllocator(false).solve(two);
  EXPECT_EQ(s.iterations, 3);  // columns 0, 1, 2: decided reaches 3 in the first pass
  EXPECT_EQ(s.rounds, 0);
  CostMatrix grid = distance_costs({{0, 0}, {0, 3}, {0, 5}, {9, 9}}, {{0, 1}, {0, 4}, {9, 8}});
  Rng rng(1);
  add_tiebreak(grid, rng);
  for (bool corrected : {false, true}) {
    long long visits = 0;
    const Assignment a = corrected ? column_decided_corrected(grid, &visits)
                                   : column_decided_thesis(grid, &visits);
    const Solution live = ColumnDecidedAllocator(corrected).solve(grid);
    EXPECT_EQ(live.assignment, a) << "corrected " << corrected;
    EXPECT_GT(visits, 0);
    EXPECT_EQ(live.iterations, visits) << "corrected " << corrected;
  }
}

TEST(ColumnDecidedThesis, OftenInvalidWhenRobotsOutnumberTargets) {
  Rng rng(13);
  int invalid = 0, cases = 0;
  for (int t = 0; t < 2000; ++t) {
    const auto in = random_instance(rng);
    if (in.n <= in.m) continue;
    ++cases;
    if (!is_valid(column_decided_thesis(in.costs), in.n, in.m)) ++invalid;
  }
  EXPECT_GT(invalid, 0);
  EXPECT_LT(invalid, cases);
}

TEST(ColumnDecidedCorrected, AlwaysValidAndEqualToGreedy) {
  Rng rng(17);
  for (int t = 0; t < 1500; ++t) {
    const auto in = random_instance(rng);
    const Assignment a = column_decided_corrected(in.costs);
    ASSERT_TRUE(is_valid(a, in.n, in.m)) << validity_problem(a, in.n, in.m);
    EXPECT_EQ(a, greedy_assignment(in.costs)) << "instance " << t;
  }
}

TEST(ColumnDecided, EmptyProblems) {
  EXPECT_EQ(column_decided_thesis(CostMatrix(0, 3)), Assignment{});
  EXPECT_EQ(column_decided_thesis(CostMatrix(2, 0)), (Assignment{-1, -1}));
  EXPECT_EQ(column_decided_corrected(CostMatrix(2, 0)), (Assignment{-1, -1}));
}

}  // namespace
}  // namespace garcia::alloc
