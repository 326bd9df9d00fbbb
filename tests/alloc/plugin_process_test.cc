// The worker process seen from the host: exit statuses become readable reasons, and a worker
// that breaks the channel's order exits (the host reports how) instead of guessing.
#include "alloc/plugin_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <stdexcept>
#include <string>

namespace garcia::alloc {
namespace {

TEST(PluginProcess, ExitStatusesAreNamed) {
  EXPECT_EQ(describe_exit(W_EXITCODE(0, SIGSEGV)), "crashed (signal 11, SIGSEGV)");
  EXPECT_EQ(describe_exit(W_EXITCODE(0, SIGABRT)), "crashed (signal 6, SIGABRT)");
  EXPECT_EQ(describe_exit(W_EXITCODE(3, 0)), "exited with status 3");
}

TEST(PluginProcess, ARequestOutOfOrderEndsTheWorkerWithAReason) {
  PluginProcess p("allocator plugin 'none'", 5.0);
  channel::Writer w;
  w.u8(channel::kSolve);  // nothing loaded yet
  try {
    p.call("solve()", w);
    FAIL() << "the worker answered a request it cannot serve";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "allocator plugin 'none' exited with status 2 in solve()");
  }
  EXPECT_THROW(p.call("solve()", w), std::runtime_error);  // gone for good
}

TEST(PluginProcess, LoadingANonLibraryIsReportedNotFatal) {
  PluginProcess p("allocator plugin 'x'", 5.0);
  channel::Writer w;
  w.u8(channel::kLoad);
  w.str("/nonexistent/plugin.so");
  channel::Reader r = p.call("loading", w);
  EXPECT_EQ(r.u8(), 0);  // not opened
  EXPECT_NE(r.str().find("nonexistent"), std::string::npos);
}

}  // namespace
}  // namespace garcia::alloc
