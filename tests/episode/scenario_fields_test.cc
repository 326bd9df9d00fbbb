// Tests of src/episode/scenario_fields.h and field_catalog.*: the one declaration of the
// scenario's fields is the one the schema, the JSON, the options and their help agree with.
#include "episode/scenario_fields.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "episode/default_scenario.h"
#include "episode/field_catalog.h"
#include "episode/overrides.h"
#include "episode/scenario_json.h"
#include "plan/planner.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

// Every property path of a JSON schema object, recursively: "a.b", array entries "a[].b", the
// object alternative of a oneOf ("allocator": a name or {name, ...}).
void schema_paths(const json& node, const std::string& prefix, std::set<std::string>* out) {
  if (node.contains("oneOf")) {
    for (const json& alt : node["oneOf"]) schema_paths(alt, prefix, out);
  }
  if (node.contains("items")) schema_paths(node["items"], prefix + "[]", out);
  if (!node.contains("properties")) return;
  for (const auto& [key, value] : node["properties"].items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    out->insert(path);
    schema_paths(value, path, out);
  }
}

TEST(ScenarioFields, TheSchemaListsExactlyTheDeclaredFields) {
  std::ifstream f(testing::source_dir() / "schemas" / "scenario.schema.json");
  ASSERT_TRUE(f) << "schemas/scenario.schema.json";
  std::set<std::string> schema;
  schema_paths(json::parse(f), "", &schema);
  std::set<std::string> declared;
  for (const FieldInfo& field : list_fields(default_scenario())) declared.insert(field.path);
  for (const std::string& p : declared) {
    EXPECT_TRUE(schema.count(p)) << p << " is declared (scenario_fields.h) but not in the schema";
  }
  for (const std::string& p : schema) {
    EXPECT_TRUE(declared.count(p)) << p << " is in the schema but not declared";
  }
  EXPECT_TRUE(declared.count("events[].p"));  // every kind's fields, recursively
  EXPECT_TRUE(declared.count("targets[].service_s"));
  EXPECT_TRUE(declared.count("allocator.params"));
}

TEST(ScenarioFields, EveryFieldHasHelpAndEveryOptionAField) {
  const std::vector<FieldInfo> all = list_fields(default_scenario());
  for (const FieldInfo& f : all) EXPECT_FALSE(f.help.empty()) << f.path;
  EXPECT_EQ(field_at(all, "network.host").choices,
            (std::vector<std::string>{"built-in", "external"}));
  EXPECT_EQ(field_at(all, "network.udp_port").value, 8025);
  EXPECT_EQ(field_at(all, "clock.mode").value, "lockstep");
  ScenarioOverrides o;
  int options = 0;
  auto check = [&](const char* option, const char* path, const auto&, const char*) {
    EXPECT_NO_THROW(field_at(all, path)) << option << " names no field " << path;
    ++options;
  };
  field_options(o, check);
  EXPECT_EQ(options, 28);
  EXPECT_THROW(field_at(all, "network.udp_prot"), std::logic_error);
}

TEST(ScenarioFields, HelpNamesComeFromTheRegistries) {
  const std::string planners = expand_registries("one of {planners}", "");
  for (const std::string& name : plan::planner_names()) {
    EXPECT_NE(planners.find(name), std::string::npos) << name << ": " << planners;
  }
  EXPECT_EQ(planners.find("{planners}"), std::string::npos);
  const std::string arenas =
      expand_registries("{arenas}", (testing::source_dir() / "models").string());
  EXPECT_NE(arenas.find("thesis-10x8"), std::string::npos) << arenas;
  EXPECT_NE(expand_registries("{allocators}", "").find("column-decided"), std::string::npos);
}

// Every field away from its default, through to_json and back: nothing is lost or renamed.
TEST(ScenarioFields, EveryFieldRoundTrips) {
  Scenario s = default_scenario();
  s.name = "all";
  s.arena = "open-20x20";
  s.robots[1].facing = "SW";
  s.timing = {{0, 1.5}, {2, 0}, {0, 0}, {3, 4}};
  s.allocator = {"optimal", {{"beta", 0.5}}, "lib.so", "path"};
  s.planner = "astar";
  s.seed = 12345678901234ull;
  s.clock = {ClockMode::kRealtime, 3.5};
  s.physics = {"2x2", 3};
  s.network = {9001, 9002, "127.0.0.3", "127.0.0.20", "127.0.0.255", 0.1,
               HostKind::kExternal, "", "127.0.0.0/8", 3};
  s.time_limit_s = 77;
  s.reach_radius_m = 0.2;
  s.outputs = {"o", false, false, false, 640, 480, 0.1};
  s.mission = {Replan::kOnIdle, 0.3, 12};
  s.radio.model = "log-distance";
  s.radio.config = {
      net::RadioModel::kLogDistance, 9, 0.2, true, 0.3, 1e5, 10, 30, 2, 3, 4, -80, false};
  s.radio.host_cell = Cell{2, 3};
  s.events = {{1, EventKind::kFail, 0, -1, 0, 0},  {2, EventKind::kRecover, 0, -1, 0, 0},
              {3, EventKind::kStall, 1, -1, 2, 0}, {4, EventKind::kCancel, -1, 2, 0, 0},
              {5, EventKind::kLoss, -1, -1, 1, 0.5}};
  const json j = to_json(s);
  EXPECT_EQ(j["events"][3], (json{{"at_s", 4.0}, {"kind", "cancel"}, {"target", 2}}));
  EXPECT_EQ(j["targets"][0], (json{{"row", 1}, {"col", 2}, {"service_s", 1.5}}));
  EXPECT_EQ(j["physics"], (json{{"tiles", "2x2"}, {"threads", 3}}));
  EXPECT_EQ(j["radio"]["host_cell"], (json{{"row", 2}, {"col", 3}}));
  EXPECT_EQ(j["radio"]["per_byte"], false);
  const Scenario back = parse_scenario(j);
  EXPECT_EQ(to_json(back).dump(), j.dump());
  // At their defaults, the optional blocks are left out, as before.
  const json d = to_json(default_scenario());
  EXPECT_FALSE(d.contains("physics"));
  EXPECT_FALSE(d.contains("mission"));
  EXPECT_FALSE(d.contains("events"));
  EXPECT_FALSE(d.contains("radio"));
  EXPECT_FALSE(d["targets"][0].contains("appear_s"));
}

}  // namespace
}  // namespace garcia::episode
