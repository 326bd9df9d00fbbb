// `arena list allocators` through the binary (src/cli/list_command.cc): every allocator with
// its kind, plugins given with --allocator-plugin included with their path, and a library
// that cannot be loaded refused with exit 2. No sockets.
#include <gtest/gtest.h>

#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

int list(const std::string& args, std::string* out) {
  return testing::run_command(
      "timeout 60 '" + std::string(GARCIA_BINARY_DIR) + "/arena' list allocators " + args, out);
}

// The listing's line for allocator `name` ("" if there is none).
std::string line_of(const std::string& out, const std::string& name) {
  const std::string key = "  " + name + " ";
  const std::size_t at = out.find(key);
  if (at == std::string::npos) return "";
  return out.substr(at, out.find('\n', at) - at);
}

TEST(ListCommand, AllocatorsCarryTheirKindAndPluginsTheirPath) {
  std::string out;
  ASSERT_EQ(list("--allocator-plugin '" GARCIA_EXAMPLE_ROUND_PLUGIN
                 "' --allocator-plugin '" GARCIA_EXAMPLE_PLUGIN "'",
                 &out),
            0)
      << out;
  EXPECT_NE(line_of(out, "hungarian").find("[centralized]"), std::string::npos) << out;
  EXPECT_NE(line_of(out, "auction").find("[distributed, BID rounds]"), std::string::npos) << out;
  EXPECT_NE(line_of(out, "coupled-selection").find("[distributed, XPREF rounds]"),
            std::string::npos)
      << out;
  EXPECT_NE(line_of(out, "ssi-auction").find("[routes, centralized]"), std::string::npos) << out;
  EXPECT_NE(line_of(out, "greedy-online").find("[routes, centralized]"), std::string::npos) << out;
  EXPECT_NE(line_of(out, "cbba").find("[centralized]"), std::string::npos) << out;
  EXPECT_NE(line_of(out, "nearest-bid")
                .find("[distributed, BID rounds; plugin " GARCIA_EXAMPLE_ROUND_PLUGIN "]"),
            std::string::npos)
      << out;
  EXPECT_NE(line_of(out, "nearest-first").find("[centralized; plugin " GARCIA_EXAMPLE_PLUGIN "]"),
            std::string::npos)
      << out;
}

TEST(ListCommand, AnUnloadablePluginExitsTwoSayingWhy) {
  std::string out;
  EXPECT_EQ(list("--allocator-plugin /nonexistent/plugin.so", &out), 2);
  EXPECT_NE(out.find("cannot load allocator plugin '/nonexistent/plugin.so'"), std::string::npos)
      << out;
}

}  // namespace
}  // namespace garcia::episode
