// `arena allocate` through the binary (src/cli/allocate_command.cc): a correct run's JSON,
// and each error's exit status and message (bad CSV with file:line:col, unknown allocator,
// missing file, missing options, bad --param). No sockets.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

using testing::arena_binary;

// Runs `arena allocate <args>`; returns the exit status, fills *out with stdout+stderr.
int allocate(const std::string& args, std::string* out) {
  return testing::run_command("timeout 60 '" + arena_binary() + "' allocate " + args, out);
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(AllocateCommand, CorrectRunPrintsTheOptimalAssignmentAsJson) {
  TempDir tmp("alloc-ok");
  const std::string csv = tmp.file("c.csv");
  // Hungarian's optimum is 0->1, 1->0, 2->2 (cost 1+2+1 = 4); greedy takes 0->0 first (cost 5).
  std::ofstream(csv) << "# robots x targets\n0.5, 1, 9\n2, 0.6, 9\n\n9, 9, 1\n";
  std::string out;
  ASSERT_EQ(allocate("--allocator hungarian --costs '" + csv + "' --no-tiebreak", &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("allocator"), "hungarian");
  EXPECT_EQ(j.at("assignment"), nlohmann::json::parse("[0, 1, 2]"));
  EXPECT_EQ(j.at("valid"), true);
  EXPECT_DOUBLE_EQ(j.at("cost").get<double>(), 0.5 + 0.6 + 1);
  EXPECT_EQ(j.at("robots"), 3);
  EXPECT_EQ(j.at("targets"), 3);
  EXPECT_EQ(j.at("tiebreak"), false);
  EXPECT_GE(j.at("solve_ms").get<double>(), 0);
  EXPECT_FALSE(j.contains("invalid_because"));

  // A matrix where greedy and the optimum differ: the output follows the allocator named.
  const std::string csv2 = tmp.file("d.csv");
  std::ofstream(csv2) << "1, 2\n2, 100\n";
  ASSERT_EQ(allocate("--allocator hungarian --costs '" + csv2 + "' --no-tiebreak", &out), 0);
  EXPECT_EQ(nlohmann::json::parse(out).at("assignment"), nlohmann::json::parse("[1, 0]"));
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(out).at("cost").get<double>(), 4);
  ASSERT_EQ(allocate("--allocator greedy --costs '" + csv2 + "' --no-tiebreak", &out), 0);
  EXPECT_EQ(nlohmann::json::parse(out).at("assignment"), nlohmann::json::parse("[0, 1]"));

  // A distributed allocator reports its rounds; the tie-break is on by default.
  ASSERT_EQ(allocate("--allocator auction --costs '" + csv + "'", &out), 0) << out;
  const auto a = nlohmann::json::parse(out);
  EXPECT_EQ(a.at("tiebreak"), true);
  EXPECT_TRUE(a.contains("rounds") && a.contains("agreed")) << out;
  EXPECT_EQ(a.at("valid"), true);
}

// scenarios/more-robots-than-targets.json as a matrix (cell distances): the listing of
// Appendix H gives robots 1 and 3 one target, and the JSON says so; hungarian leaves one out.
TEST(AllocateCommand, TheListingsSharedTargetIsReportedInvalid) {
  TempDir tmp("alloc-flaw");
  const std::string csv = tmp.file("c.csv");
  std::ofstream(csv) << "4.123106, 1.000000, 7.280110\n2.000000, 5.656854, 5.830952\n"
                        "6.082763, 9.433981, 9.219544\n3.605551, 2.236068, 5.000000\n";
  std::string out;
  ASSERT_EQ(allocate("--allocator column-decided --costs '" + csv + "' --no-tiebreak", &out), 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("assignment"), nlohmann::json::parse("[1, 0, 2, 0]"));
  EXPECT_EQ(j.at("valid"), false);
  EXPECT_EQ(j.at("invalid_because"), "target 0 given to robots 1 and 3");
  ASSERT_EQ(allocate("--allocator hungarian --costs '" + csv + "' --no-tiebreak", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("valid"), true);
  int none = 0;
  for (const auto& t : j.at("assignment")) none += t == -1;
  EXPECT_EQ(none, 1);
}

// Robots at 0 and 10 on a line, tasks at 1, 2, 9 (hand-worked in ssi_auction_test.cc): the
// auction's routes, both objectives and the exhaustive optimum's gaps.
TEST(AllocateCommand, RouteProblemsPrintRoutesObjectivesAndGaps) {
  TempDir tmp("alloc-routes");
  const std::string rt = tmp.file("rt.csv"), tt = tmp.file("tt.csv"), bad = tmp.file("b.csv");
  std::ofstream(rt) << "1, 2, 9\n9, 8, 1\n";
  std::ofstream(tt) << "0, 1, 8\n1, 0, 7\n8, 7, 0\n";
  std::ofstream(bad) << "0, 1\n1, 0\n";
  const std::string files = " --costs '" + rt + "' --task-costs '" + tt + "' --no-tiebreak";
  std::string out;
  ASSERT_EQ(allocate("--allocator ssi-auction" + files, &out), 0) << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("routes"), nlohmann::json::parse("[[0, 1], [2]]"));
  EXPECT_EQ(j.at("valid"), true);
  EXPECT_DOUBLE_EQ(j.at("cost").get<double>(), 3);
  EXPECT_DOUBLE_EQ(j.at("makespan").get<double>(), 2);
  EXPECT_DOUBLE_EQ(j.at("optimal_cost").get<double>(), 3);
  EXPECT_DOUBLE_EQ(j.at("gap").get<double>(), 0);
  EXPECT_DOUBLE_EQ(j.at("makespan_gap").get<double>(), 0);
  EXPECT_EQ(j.at("rounds"), 3);
  EXPECT_EQ(j.at("messages"), 6);
  // greedy-online without the tie-break: robot 0 wins the tie for the first task.
  ASSERT_EQ(allocate("--allocator greedy-online" + files, &out), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out).at("routes"), nlohmann::json::parse("[[0, 1], [2]]"));
  // A one-target allocator gives one task per robot; the third waits for another round.
  ASSERT_EQ(allocate("--allocator hungarian" + files, &out), 0) << out;
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("routes"), nlohmann::json::parse("[[0], [2]]"));
  EXPECT_EQ(j.at("valid"), false);
  EXPECT_EQ(j.at("invalid_because"), "task 1 is on no route");
  EXPECT_FALSE(j.contains("gap"));
  // A route allocator needs the task-to-task costs, and they must fit.
  EXPECT_EQ(allocate("--allocator ssi-auction --costs '" + rt + "'", &out), 2);
  EXPECT_TRUE(has(out, "--task-costs FILE.csv")) << out;
  EXPECT_EQ(
      allocate("--allocator ssi-auction --costs '" + rt + "' --task-costs '" + bad + "'", &out), 2);
  EXPECT_TRUE(has(out, "3 x 3 task-to-task matrix, got 2 x 2")) << out;
  EXPECT_EQ(allocate("--allocator ssi-auction" + files + " --param epsilon=1", &out), 2);
  EXPECT_TRUE(has(out, "epsilon")) << out;
}

TEST(AllocateCommand, BadCsvNamesFileLineAndColumn) {
  TempDir tmp("alloc-csv");
  const std::string csv = tmp.file("bad.csv");
  std::ofstream(csv) << "1, 2, 3\n4, x5, 6\n";
  std::string out;
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, csv + ":2:4:")) << out;
  EXPECT_TRUE(has(out, "arena: ")) << out;

  std::ofstream(csv, std::ios::trunc) << "1, 2, 3\n4, 5\n";
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, csv + ":2:")) << out;

  std::ofstream(csv, std::ios::trunc) << "# only a comment\n\n";
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, csv + ":")) << out;
  EXPECT_FALSE(has(out, "\"assignment\"")) << out;
}

// inf is a forbidden pair, as for scipy's linear_sum_assignment: hungarian gives the optimum
// over the allowed pairs; an infeasible matrix, NaN and -inf exit 2 with the reason; the
// allocators that do not take forbidden pairs say so.
TEST(AllocateCommand, InfIsAForbiddenPairNanAndMinusInfAreErrors) {
  TempDir tmp("alloc-inf");
  const std::string csv = tmp.file("inf.csv");
  // scipy's square case with positive infinities: rows 0->0, 1->2, 2->1, cost 10 + 1 + 7.
  std::ofstream(csv) << "10, inf, inf\ninf, inf, 1\ninf, 7, inf\n";
  std::string out;
  ASSERT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 0) << out;
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("assignment"), nlohmann::json::parse("[0, 2, 1]"));
  EXPECT_EQ(j.at("valid"), true);
  EXPECT_DOUBLE_EQ(j.at("cost").get<double>(), 18);
  // Rectangular, 3 robots for 2 targets: 0->0 and 2->1 (4) beat 1->0 and 2->1 (5).
  std::ofstream(csv, std::ios::trunc) << "1, inf\n2, 5\ninf, 3\n";
  ASSERT_EQ(allocate("--allocator hungarian --costs '" + csv + "' --no-tiebreak", &out), 0) << out;
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("assignment"), nlohmann::json::parse("[0, -1, 1]"));
  EXPECT_DOUBLE_EQ(j.at("cost").get<double>(), 4);

  std::ofstream(csv, std::ios::trunc) << "1, inf, 2\ninf, inf, inf\n";
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, "arena: cost matrix is infeasible: robot 1 has no finite cost to any "
                       "target"))
      << out;
  EXPECT_FALSE(has(out, "\"assignment\"")) << out;

  std::ofstream(csv, std::ios::trunc) << "1, 2\n3, inf\n";
  EXPECT_EQ(allocate("--allocator greedy --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, "allocator 'greedy' does not take forbidden pairs (a cost of inf)")) << out;

  std::ofstream(csv, std::ios::trunc) << "1, 2\n3, nan\n";
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, csv + ":2:4: 'nan' is not a cost")) << out;
  std::ofstream(csv, std::ios::trunc) << "1, -inf\n3, 4\n";
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, csv + ":1:4: '-inf' is not a cost")) << out;
}

TEST(AllocateCommand, UnknownAllocatorListsTheKnownOnes) {
  TempDir tmp("alloc-unknown");
  const std::string csv = tmp.file("c.csv");
  std::ofstream(csv) << "1,2\n3,4\n";
  std::string out;
  EXPECT_EQ(allocate("--allocator telepathy --costs '" + csv + "'", &out), 2);
  EXPECT_TRUE(has(out, "telepathy")) << out;
  EXPECT_TRUE(has(out, "hungarian")) << out;  // the known names are listed
}

TEST(AllocateCommand, MissingFileAndMissingOptionsFail) {
  std::string out;
  EXPECT_EQ(allocate("--allocator hungarian --costs /nonexistent/dir/costs.csv", &out), 2);
  EXPECT_TRUE(has(out, "/nonexistent/dir/costs.csv")) << out;
  EXPECT_EQ(allocate("--allocator hungarian", &out), 2);
  EXPECT_TRUE(has(out, "--allocator and --costs are required")) << out;
  EXPECT_NE(allocate("--allocator hungarian --costs", &out), 0);  // CLI11: value missing
}

TEST(AllocateCommand, BadParamsAndPluginsFail) {
  TempDir tmp("alloc-param");
  const std::string csv = tmp.file("c.csv");
  std::ofstream(csv) << "1,2\n3,4\n";
  std::string out;
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "' --param novalue", &out), 2);
  EXPECT_TRUE(has(out, "novalue")) << out;
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv + "' --param beta=2", &out), 2);
  EXPECT_TRUE(has(out, "beta")) << out;
  EXPECT_EQ(allocate("--allocator hungarian --costs '" + csv +
                         "' --allocator-plugin /nonexistent/plugin.so",
                     &out),
            2);
  EXPECT_TRUE(has(out, "cannot load allocator plugin")) << out;
}

TEST(AllocateCommand, ListNamesEveryBuiltIn) {
  std::string out;
  ASSERT_EQ(allocate("--list", &out), 0);
  for (const char* n : {"column-decided", "column-decided-corrected", "hungarian", "greedy",
                        "auction", "coupled-selection", "coupled-selection-thesis"})
    EXPECT_TRUE(has(out, n)) << n;
}

// A plugin whose output the loader refuses: exit 2 with the loader's message naming it, the same
// status as a plugin that cannot be loaded.
TEST(AllocateCommand, RefusedPluginOutputExitsTwoNamingThePlugin) {
  TempDir tmp("alloc-plugin");
  const std::string csv = tmp.file("c.csv");
  std::ofstream(csv) << "1,2\n3,4\n";
  std::string out;
  EXPECT_EQ(allocate("--allocator-plugin '" GARCIA_BAD_OUT_OF_RANGE_PLUGIN
                     "' --allocator bad-output --costs '" +
                         csv + "'",
                     &out),
            2);
  EXPECT_TRUE(has(out, "arena: allocator plugin 'bad-output'")) << out;
  EXPECT_TRUE(has(out, "gave robot 0 target 2, outside -1..1")) << out;
  EXPECT_FALSE(has(out, "\"assignment\"")) << out;
}

// cbba: greedy's assignment with bundles of one, its rounds and messages printed; routes with
// --task-costs and unlimited bundles; longer bundles without task costs refused, exit 2.
TEST(AllocateCommand, CbbaAssignsAndPlansRoutes) {
  TempDir tmp("alloc-cbba");
  const std::string csv = tmp.file("c.csv"), tasks = tmp.file("t.csv");
  std::ofstream(csv) << "1, 2\n2, 100\n";
  std::ofstream(tasks) << "0, 3\n3, 0\n";
  std::string out;
  ASSERT_EQ(allocate("--allocator cbba --costs '" + csv + "' --no-tiebreak", &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("assignment"), nlohmann::json::parse("[0, 1]"));  // as greedy
  EXPECT_GT(j.at("rounds").get<int>(), 0);
  EXPECT_EQ(j.at("messages").get<int>(), 2 * j.at("rounds").get<int>());
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_EQ(j.at("agreed"), true);
  ASSERT_EQ(allocate("--allocator cbba --costs '" + csv + "' --task-costs '" + tasks +
                         "' --no-tiebreak --param bundle_length=0",
                     &out),
            0)
      << out;
  const auto r = nlohmann::json::parse(out);
  EXPECT_EQ(r.at("valid"), true) << out;
  EXPECT_EQ(r.at("routes"), nlohmann::json::parse("[[0, 1], []]")) << out;  // 1 then 3 more
  EXPECT_EQ(allocate("--allocator cbba --costs '" + csv + "' --param bundle_length=2", &out), 2);
  EXPECT_TRUE(has(out, "plans routes")) << out;
  EXPECT_EQ(allocate("--allocator cbba --costs '" + csv + "' --param score=log", &out), 2);
  EXPECT_TRUE(has(out, "linear, exp")) << out;
}

}  // namespace
}  // namespace garcia::episode
