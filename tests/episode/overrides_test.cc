// Tests of src/episode/overrides.* and network_check.*: the policy `arena run` options used to
// apply in the CLI (random placement, clock/host rules, the /24, broadcast and allow-hosts
// checks) as plain functions, and the network fields of the scenario (parse, write back).
#include "episode/overrides.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/network_check.h"
#include "episode/scenario_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

Catalog test_catalog() {
  return testing::small_catalog({"column-decided", "greedy"});
}

// The message of the std::invalid_argument apply_overrides throws for `o`, or "" if none.
std::string error_of(const ScenarioOverrides& o, Scenario s = default_scenario()) {
  try {
    apply_overrides(std::move(s), o, test_catalog());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void expect_error(const ScenarioOverrides& o, const std::string& message) {
  const std::string e = error_of(o);
  EXPECT_NE(e.find(message), std::string::npos) << "got: '" << e << "'";
}

TEST(Overrides, NoneLeavesTheScenario) {
  const Scenario s = apply_overrides(default_scenario(), {}, test_catalog());
  EXPECT_EQ(to_json(s), to_json(default_scenario()));
}

TEST(Overrides, FieldsReplaceTheScenarios) {
  ScenarioOverrides o;
  o.allocator = "greedy";
  o.planner = "direct";
  o.seed = 9;
  o.out = "elsewhere";
  o.time_limit = 12;
  o.loss = 0.25;
  o.udp_port = 9000;
  o.tcp_port = 9001;
  o.no_image = true;
  Scenario base = default_scenario();
  base.allocator.params = {{"beta", 0.5}};
  const Scenario s = apply_overrides(base, o, test_catalog());
  EXPECT_EQ(s.allocator.name, "greedy");
  EXPECT_TRUE(s.allocator.params.empty());  // another allocator's params do not carry over
  EXPECT_EQ(s.planner, "direct");
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.outputs.dir, "elsewhere");
  EXPECT_DOUBLE_EQ(s.time_limit_s, 12);
  EXPECT_DOUBLE_EQ(s.network.loss, 0.25);
  EXPECT_EQ(s.network.udp_port, 9000);
  EXPECT_EQ(s.network.tcp_port, 9001);
  EXPECT_FALSE(s.outputs.image);
}

TEST(Overrides, RtfMeansRealtimeUnlessClockSays) {
  ScenarioOverrides o;
  o.rtf = 4;
  Scenario s = apply_overrides(default_scenario(), o, test_catalog());
  EXPECT_EQ(s.clock.mode, ClockMode::kRealtime);
  EXPECT_DOUBLE_EQ(s.clock.rtf, 4);
  o.clock = ClockMode::kLockstep;
  s = apply_overrides(default_scenario(), o, test_catalog());
  EXPECT_EQ(s.clock.mode, ClockMode::kLockstep);
}

TEST(Overrides, RandomPlacementFollowsTheSeed) {
  ScenarioOverrides o;
  o.robots = 6;
  o.targets = 9;
  o.seed = 3;
  const Scenario a = apply_overrides(default_scenario(), o, test_catalog());
  const Scenario b = apply_overrides(default_scenario(), o, test_catalog());
  ASSERT_EQ(a.robots.size(), 6u);
  ASSERT_EQ(a.targets.size(), 9u);
  EXPECT_EQ(to_json(a), to_json(b));
  o.seed = 4;
  EXPECT_NE(to_json(apply_overrides(default_scenario(), o, test_catalog())), to_json(a));
  o.robots = 80;  // 80 cells, 9 targets
  EXPECT_FALSE(error_of(o).empty());
  Scenario unknown = default_scenario();
  unknown.arena = "moon";
  o.robots = 2;
  EXPECT_NE(error_of(o, unknown).find("arena: unknown arena 'moon'"), std::string::npos);
}

TEST(Overrides, ExternalHostIsRealtimeAndRefusesLockstep) {
  ScenarioOverrides o;
  o.host = HostKind::kExternal;
  o.expected_robots = 4;
  const Scenario s = apply_overrides(default_scenario(), o, test_catalog());
  EXPECT_EQ(s.network.host, HostKind::kExternal);
  EXPECT_EQ(s.clock.mode, ClockMode::kRealtime);
  EXPECT_EQ(s.network.expected_robots, 4);
  o.clock = ClockMode::kLockstep;
  expect_error(o, "--host external needs --clock realtime: the lockstep clock cannot wait");
  ScenarioOverrides builtin;
  builtin.expected_robots = 4;
  expect_error(builtin, "--expected-robots is for --host external");
}

TEST(Overrides, BindSetsTheRobotAddresses) {
  ScenarioOverrides o;
  o.host = HostKind::kExternal;
  o.bind = "10.77.0.20-10.77.0.29";
  o.broadcast = "10.77.0.255";
  const Scenario s = apply_overrides(default_scenario(), o, test_catalog());
  EXPECT_EQ(s.network.bind, "10.77.0.20-10.77.0.29");
  EXPECT_EQ(s.network.robot_base, "10.77.0.20");
  EXPECT_EQ(robot_address(s.network, 2), "10.77.0.22");
}

TEST(Overrides, BadAddressesAreRefusedWithTodaysMessages) {
  ScenarioOverrides o;
  o.bind = "10.77.0.300-10.77.0.310";
  expect_error(o, "--bind address '10.77.0.300' is not a dotted IPv4 address");
  o = {};
  o.robots = 3;
  o.bind = "10.77.0.10-10.77.0.11";
  o.broadcast = "10.77.0.255";
  expect_error(o, "--bind 10.77.0.10-10.77.0.11 gives 2 address(es) but 3 robots need one each");
  o = {};
  o.host = HostKind::kExternal;
  o.robots = 4;
  o.bind = "10.77.0.253-10.77.1.20";
  o.broadcast = "10.77.255.255";
  expect_error(o, "cross a /24 boundary; pick a range inside one /24");
  o = {};
  o.host = HostKind::kExternal;
  o.bind = "10.77.0.10-10.77.0.19";
  o.broadcast = "10.78.0.255";
  expect_error(o, "--broadcast: --broadcast 10.78.0.255 does not reach 10.77.0.10");
  o = {};
  o.bind = "10.77.0.10-10.77.0.19";
  o.broadcast = "10.77.0.255";
  expect_error(o, "does not reach 127.0.0.2");
  expect_error(o, "(the built-in host binds --host-address)");
  o = {};
  o.allow_hosts = "10.77.0.1/24";
  expect_error(o, "did you mean 10.77.0.0/24?");
  o.allow_hosts = "10.77.0.0/24";
  expect_error(o, "--allow-hosts 10.77.0.0/24 leaves out the built-in host (127.0.0.2)");
  o.allow_hosts = "127.0.0.0/24";
  EXPECT_EQ(error_of(o), "");
}

// A program calling run_episode directly gets the same refusals as `arena run`, before any
// socket is opened, instead of an episode that only times out.
TEST(NetworkCheck, RunEpisodeRefusesAnInconsistentNetwork) {
  Scenario s = default_scenario();
  s.network.broadcast = "10.255.255.255";
  EXPECT_THROW(check_network(s), std::invalid_argument);
  try {
    run_episode(s, testing::test_options());
    ADD_FAILURE() << "run_episode ran an episode whose broadcast reaches no robot";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not reach 127.0.0.10"), std::string::npos)
        << e.what();
  }
  s = default_scenario();
  s.network.allow_hosts = "10.0.0.0/8";
  EXPECT_THROW(run_episode(s, testing::test_options()), std::invalid_argument);
  s = default_scenario();
  s.network.host = HostKind::kExternal;  // with the default lockstep clock
  try {
    run_episode(s, testing::test_options());
    ADD_FAILURE() << "run_episode ran an external host with the lockstep clock";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clock.mode: an external host needs the realtime"),
              std::string::npos)
        << e.what();
  }
  s = default_scenario();
  s.network.bind = "10.77.0.10-10.77.0.19";
  s.network.broadcast = "10.77.0.255";
  s.network.host = HostKind::kExternal;
  s.clock.mode = ClockMode::kRealtime;
  try {
    check_network(s);  // robot_base still 127.0.0.10
    ADD_FAILURE() << "robot_base disagrees with bind";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("network.robot_base 127.0.0.10 is not the first"),
              std::string::npos)
        << e.what();
  }
}

TEST(NetworkCheck, HostOptionsComeFromTheScenario) {
  NetworkSpec n;
  HostOptions h = host_options(n);
  EXPECT_FALSE(h.external);
  EXPECT_TRUE(h.allow_control.allow_all());
  n.host = HostKind::kExternal;
  n.expected_robots = 3;
  n.allow_hosts = "10.77.0.0/24";
  h = host_options(n);
  EXPECT_TRUE(h.external);
  EXPECT_EQ(h.expected_robots, 3);
  EXPECT_TRUE(h.allow_control.allows("10.77.0.5"));
  EXPECT_FALSE(h.allow_control.allows("127.0.0.2"));
}

// The network fields of a scenario file: strict, errors name the field, written back.
TEST(ScenarioNetworkFields, ParsedStrictlyAndWrittenBack) {
  json j = json::parse(R"({"robots": [{"row": 9, "col": 0}], "targets": [{"row": 1, "col": 0}],
      "network": {"host": "external", "bind": "10.77.0.20-10.77.0.29",
                  "broadcast": "10.77.0.255", "allow_hosts": "10.77.0.0/24",
                  "expected_robots": 2}})");
  const Scenario s = parse_scenario(j);
  EXPECT_EQ(s.network.host, HostKind::kExternal);
  EXPECT_EQ(s.clock.mode, ClockMode::kRealtime);  // an external host without clock.mode
  EXPECT_EQ(s.network.bind, "10.77.0.20-10.77.0.29");
  EXPECT_EQ(s.network.robot_base, "10.77.0.20");
  EXPECT_EQ(s.network.allow_hosts, "10.77.0.0/24");
  EXPECT_EQ(s.network.expected_robots, 2);
  EXPECT_NO_THROW(check_network(s));
  const json back = to_json(s)["network"];
  EXPECT_EQ(back["host"], "external");
  EXPECT_EQ(back["bind"], "10.77.0.20-10.77.0.29");
  EXPECT_EQ(back["allow_hosts"], "10.77.0.0/24");
  EXPECT_EQ(back["expected_robots"], 2);
  EXPECT_EQ(to_json(parse_scenario(to_json(s))), to_json(s));  // round trip
  const json defaults = to_json(default_scenario())["network"];
  EXPECT_EQ(defaults["host"], "built-in");
  EXPECT_EQ(defaults["bind"], "");
  EXPECT_EQ(defaults["allow_hosts"], "");
  EXPECT_EQ(defaults["expected_robots"], 0);

  auto error_of_network = [](const json& network) {
    json k =
        json::parse(R"({"robots": [{"row": 9, "col": 0}], "targets": [{"row": 1, "col": 0}]})");
    k["network"] = network;
    try {
      parse_scenario(k);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of_network({{"host", "outside"}}).find("network.host: 'outside' is not a host"),
            std::string::npos);
  EXPECT_NE(error_of_network({{"host", 1}}).find("network.host"), std::string::npos);
  EXPECT_NE(error_of_network({{"bind", "10.77.0.300"}}).find("network.bind"), std::string::npos);
  EXPECT_NE(error_of_network({{"expected_robots", -1}}).find("network.expected_robots"),
            std::string::npos);
  EXPECT_NE(error_of_network({{"allow_host", "x"}}).find("allow_host"), std::string::npos);
}

}  // namespace
}  // namespace garcia::episode

namespace garcia::episode {
namespace {

// A TAR longer than the protocol's 512-byte buffer travels in TARC parts, so a scenario with
// many targets is accepted; only a count the protocol cannot name (keys t0..t9999) is refused
// up front, with the limit and the way out.
TEST(NetworkCheck, ManyTargetsAreAcceptedAndOnlyUnnameableCountsAreRefused) {
  Scenario s = default_scenario();
  s.targets.clear();
  for (int i = 0; i < 100; ++i) s.targets.push_back(Cell{10 + i / 10, 10 + i % 10});  // 2 digits
  EXPECT_NO_THROW(check_network(s));  // 100 targets: 571 bytes as one TAR, sent as parts
  s.targets.assign(10000, Cell{1, 1});
  EXPECT_NO_THROW(check_network(s));
  s.targets.push_back(Cell{1, 2});
  try {
    check_network(s);
    FAIL() << "10001 targets were accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("targets: 10001 targets, over the 10000"), std::string::npos) << m;
    EXPECT_NE(m.find("use at most 10000"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace garcia::episode
