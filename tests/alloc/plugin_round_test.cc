// Round (distributed) plugins through the registry: the example plays distributed rounds like a
// built-in, and every way bad_round_plugin.cc breaks the contract (wrong ABI, NULL entry or
// function, out-of-range target, wrong vector length, NaN, crash, abort, hang) becomes an
// exception naming the plugin and the problem, with this process unharmed.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include "alloc/plugin_loader.h"
#include "alloc/registry.h"
#include "alloc/round_runner.h"

namespace garcia::alloc {
namespace {

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string load_error(const char* path) {
  try {
    PluginLibrary lib(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Loads `path`, makes robot 0 of 3 (costs {1, 2, 3}), runs begin() and round 0; returns the
// message of the std::runtime_error that ends it, or "" if the round completed.
std::string round_error(const char* path, const Params& params = {}) {
  AllocatorRegistry reg;
  EXPECT_EQ(reg.load_plugin(path), "bad-round");
  auto robot = reg.make_distributed("bad-round", params);
  try {
    const std::vector<double> v = robot->begin(3, 0, std::vector<double>{1, 2, 3});
    robot->advance(0, {v, v, v});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PluginRound, TheExampleBidsRoundsLikeABuiltIn) {
  AllocatorRegistry reg;
  ASSERT_EQ(reg.load_plugin(GARCIA_EXAMPLE_ROUND_PLUGIN), "nearest-bid");
  const AllocatorInfo* info = reg.find("nearest-bid");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->distributed);
  EXPECT_EQ(info->wire, WireFormat::kBid);
  EXPECT_EQ(info->source, GARCIA_EXAMPLE_ROUND_PLUGIN);
  // Round 0: robots 0 and 1 tie on target 0 (row 0 wins), robot 2 takes 2; round 1: robot 1
  // takes target 1.
  const CostMatrix c = CostMatrix::from_rows({{1, 2, 3}, {1, 5, 6}, {9, 9, 0}});
  const Solution s = reg.make("nearest-bid")->solve(c);
  EXPECT_EQ(s.assignment, (Assignment{0, 1, 2}));
  EXPECT_EQ(s.rounds, 2);
  EXPECT_TRUE(s.agreed);
  EXPECT_TRUE(s.converged);
  // More robots than targets: the one left over gets -1, and every robot agrees.
  const CostMatrix wide = CostMatrix::from_rows({{1, 2}, {2, 1}, {0, 5}});
  const Solution w = run_rounds(wide, [&] { return reg.make_distributed("nearest-bid"); });
  EXPECT_EQ(w.assignment, (Assignment{-1, 1, 0}));
  EXPECT_EQ(w.rounds, 1);
  EXPECT_TRUE(w.agreed);
}

TEST(PluginRound, ParametersGoToCreateWhichMayRefuseThem) {
  AllocatorRegistry reg;
  reg.load_plugin(GARCIA_EXAMPLE_ROUND_PLUGIN);
  try {
    reg.make_distributed("nearest-bid", {{"colour", "red"}});
    FAIL() << "create() refused nothing";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(has(e.what(), "allocator plugin 'nearest-bid'")) << e.what();
    EXPECT_TRUE(has(e.what(), "unknown parameter colour=red")) << e.what();
  }
  // The host's own key is taken off before the plugin sees the parameters.
  EXPECT_NO_THROW(reg.make_distributed("nearest-bid", {{"plugin_timeout_s", "5"}}));
  EXPECT_THROW(reg.make_distributed("nearest-bid", {{"plugin_timeout_s", "0"}}),
               std::invalid_argument);
  reg.load_plugin(GARCIA_ROUND_REFUSE_PARAMS_PLUGIN);
  EXPECT_THROW(reg.make_distributed("bad-round"), std::invalid_argument);
}

TEST(PluginRound, ACorrectPluginPassesTheChecks) {
  EXPECT_EQ(round_error(GARCIA_ROUND_GOOD_PLUGIN), "");
  AllocatorRegistry reg;
  reg.load_plugin(GARCIA_ROUND_GOOD_PLUGIN);
  auto robot = reg.make_distributed("bad-round");
  const std::vector<double> v = robot->begin(3, 1, std::vector<double>{4, 5, 6});
  EXPECT_EQ(v, (std::vector<double>{4, 5, 6}));
  const Step s = robot->advance(0, {v, v, v});
  EXPECT_TRUE(s.done);
  EXPECT_EQ(s.assignment, (Assignment{0, 1, 2}));
  EXPECT_EQ(s.own_target, 1);
  // Vectors of the wrong length from peers are refused before the plugin sees them.
  EXPECT_THROW(robot->advance(1, {v, v, {1.0}}), std::invalid_argument);
  EXPECT_THROW(robot->advance(1, {v, v}), std::invalid_argument);
}

TEST(PluginRound, BadDescriptorsAreRefusedAtLoad) {
  EXPECT_TRUE(has(load_error(GARCIA_ROUND_WRONG_ABI_PLUGIN), "built for round plugin ABI 2"));
  EXPECT_TRUE(has(load_error(GARCIA_ROUND_NULL_DESCRIPTOR_PLUGIN),
                  "garcia_round_plugin_entry() returned NULL"));
  const std::string n = load_error(GARCIA_ROUND_NULL_ADVANCE_PLUGIN);
  EXPECT_TRUE(has(n, "its advance function is NULL")) << n;
  EXPECT_TRUE(has(n, GARCIA_ROUND_NULL_ADVANCE_PLUGIN)) << n;
  EXPECT_TRUE(has(load_error(GARCIA_ROUND_BAD_WIRE_PLUGIN), "wire format 7"));
  const std::string c = load_error(GARCIA_ROUND_CRASH_IN_ENTRY_PLUGIN);
  EXPECT_TRUE(has(c, "crashed (signal 11, SIGSEGV) in loading")) << c;
}

TEST(PluginRound, BadOutputsAreRefusedNamingThePlugin) {
  const std::string r = round_error(GARCIA_ROUND_OUT_OF_RANGE_PLUGIN);
  EXPECT_TRUE(has(r, "allocator plugin 'bad-round' (" GARCIA_ROUND_OUT_OF_RANGE_PLUGIN ")")) << r;
  EXPECT_TRUE(has(r, "gave robot 0 target 3, outside -1..2 in advance()")) << r;
  const std::string l = round_error(GARCIA_ROUND_WRONG_LENGTH_PLUGIN);
  EXPECT_TRUE(has(l, "gave a vector of length 4; its XPREF wire format needs 3")) << l;
  const std::string n = round_error(GARCIA_ROUND_NAN_PLUGIN);
  EXPECT_TRUE(has(n, "gave vector entry 2 = nan (must be finite) in advance()")) << n;
  const std::string b = round_error(GARCIA_ROUND_BAD_BID_PLUGIN);
  EXPECT_TRUE(has(b, "bid on target 1.5")) << b;
  const std::string p = round_error(GARCIA_ROUND_REPLACED_POINTER_PLUGIN);
  EXPECT_TRUE(has(p, "replaced the step's outgoing or assignment pointer")) << p;
  const std::string o = round_error(GARCIA_ROUND_OWN_MISMATCH_PLUGIN);
  EXPECT_TRUE(has(o, "gave own_target -1 but assignment[self_row = 0] = 0")) << o;
  const std::string w = round_error(GARCIA_ROUND_OVERRUN_PLUGIN);
  EXPECT_TRUE(has(w, "wrote past the 3 assignment entries")) << w;
}

TEST(PluginRound, CrashAndAbortEndTheWorkerNotThisProcess) {
  const std::string c = round_error(GARCIA_ROUND_CRASH_PLUGIN);
  EXPECT_TRUE(has(c, "allocator plugin 'bad-round'")) << c;
  EXPECT_TRUE(has(c, "crashed (signal 11, SIGSEGV) in advance()")) << c;
  const std::string a = round_error(GARCIA_ROUND_ABORT_PLUGIN);
  EXPECT_TRUE(has(a, "crashed (signal 6, SIGABRT) in begin()")) << a;
  // After a crash the instance refuses further calls instead of touching a dead worker.
  AllocatorRegistry reg;
  reg.load_plugin(GARCIA_ROUND_CRASH_PLUGIN);
  auto robot = reg.make_distributed("bad-round");
  const std::vector<double> v = robot->begin(1, 0, std::vector<double>{1});
  EXPECT_THROW(robot->advance(0, {v}), std::runtime_error);
  try {
    robot->advance(0, {v});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(has(e.what(), "is gone (it crashed (signal 11, SIGSEGV) in advance())"))
        << e.what();
  }
}

TEST(PluginRound, AHangIsKilledAtTheTimeout) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string h = round_error(GARCIA_ROUND_HANG_PLUGIN, {{"plugin_timeout_s", "0.3"}});
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(has(h, "did not return from advance() within 0.3 s (the plugin_timeout_s limit)"))
      << h;
  EXPECT_GE(took, 0.3);
  EXPECT_LT(took, 10.0);
}

}  // namespace
}  // namespace garcia::alloc
