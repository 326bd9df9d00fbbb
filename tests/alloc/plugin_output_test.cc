// What the plugin loader does with a plugin that breaks the solve() contract (plugin_api.h):
// each bad output is refused with a std::runtime_error naming the plugin; duplicates pass
// through (judging validity is the caller's job, as for the built-in listing allocators).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "alloc/cost_matrix.h"
#include "alloc/plugin_loader.h"
#include "alloc/registry.h"

namespace garcia::alloc {
namespace {

const CostMatrix kCosts = CostMatrix::from_rows({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});

// The message of the std::runtime_error solve() throws, or "" if it returned.
std::string solve_error(const char* path) {
  AllocatorRegistry reg;
  EXPECT_EQ(reg.load_plugin(path), "bad-output");
  try {
    reg.make("bad-output")->solve(kCosts);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string load_error(const char* path) {
  try {
    PluginLibrary lib(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(PluginOutput, OutOfRangeTargetIsRefusedNamingThePlugin) {
  const std::string e = solve_error(GARCIA_BAD_OUT_OF_RANGE_PLUGIN);
  EXPECT_TRUE(has(e, "allocator plugin 'bad-output'")) << e;
  EXPECT_TRUE(has(e, GARCIA_BAD_OUT_OF_RANGE_PLUGIN)) << e;
  EXPECT_TRUE(has(e, "gave robot 0 target 3, outside -1..2")) << e;
}

TEST(PluginOutput, TargetBelowMinusOneIsRefused) {
  const std::string e = solve_error(GARCIA_BAD_BELOW_MINUS_ONE_PLUGIN);
  EXPECT_TRUE(has(e, "gave robot 2 target -2, outside -1..2")) << e;
}

TEST(PluginOutput, UnwrittenEntryIsRefused) {
  const std::string e = solve_error(GARCIA_BAD_UNWRITTEN_PLUGIN);
  EXPECT_TRUE(has(e, "allocator plugin 'bad-output'")) << e;
  EXPECT_TRUE(has(e, "left robot 2's assignment entry unwritten")) << e;
}

TEST(PluginOutput, WritePastTheRowsIsCaught) {
  const std::string e = solve_error(GARCIA_BAD_OVERRUN_PLUGIN);
  EXPECT_TRUE(has(e, "wrote past the 3 assignment entries")) << e;
}

TEST(PluginOutput, ACrashInSolveIsAnErrorNamingThePluginAndTheSignal) {
  const std::string e = solve_error(GARCIA_BAD_CRASH_PLUGIN);
  EXPECT_TRUE(has(e, "allocator plugin 'bad-output' (" GARCIA_BAD_CRASH_PLUGIN ")")) << e;
  EXPECT_TRUE(has(e, "crashed (signal 11, SIGSEGV) in solve()")) << e;
}

TEST(PluginOutput, DuplicatesPassThroughUnjudged) {
  AllocatorRegistry reg;
  reg.load_plugin(GARCIA_BAD_DUPLICATES_PLUGIN);
  EXPECT_EQ(reg.make("bad-output")->solve(kCosts).assignment, (Assignment{0, 0, 0}));
}

TEST(PluginOutput, NullSolveOrDescriptorIsRefusedAtLoad) {
  const std::string s = load_error(GARCIA_BAD_NULL_SOLVE_PLUGIN);
  EXPECT_TRUE(has(s, "its solve function is NULL")) << s;
  EXPECT_TRUE(has(s, GARCIA_BAD_NULL_SOLVE_PLUGIN)) << s;
  const std::string d = load_error(GARCIA_BAD_NULL_DESCRIPTOR_PLUGIN);
  EXPECT_TRUE(has(d, "returned NULL")) << d;
}

TEST(PluginOutput, OutputProblemJudgesEntriesOnly) {
  EXPECT_EQ(output_problem({0, -1, 2}, 3), "");
  EXPECT_EQ(output_problem({1, 1, 1}, 3), "");
  EXPECT_EQ(output_problem({}, 0), "");
  EXPECT_NE(output_problem({0, 3}, 3), "");
  EXPECT_NE(output_problem({-1, 0}, 0), "");  // no targets: only -1 is in range
}

}  // namespace
}  // namespace garcia::alloc
