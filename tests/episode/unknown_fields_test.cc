// Tests of src/episode/unknown_fields.cc: the nearest known key, the error for an unknown key,
// the scenario's field table against schemas/scenario.schema.json (so the check can never
// refuse a field the schema allows, nor let one through it does not), and that every scenario
// the project writes passes it. No network.
#include "episode/unknown_fields.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "episode/default_scenario.h"
#include "episode/scenario_json.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

std::string error_of(const json& j) {
  try {
    reject_unknown_scenario_fields(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UnknownFields, NearestKeySuggestsCloseKeysOnly) {
  const std::vector<std::string> cell = {"row", "col", "appear_s", "service_s"};
  EXPECT_EQ(nearest_key("colum", cell), "col");    // the trial's typo: a prefix
  EXPECT_EQ(nearest_key("column", cell), "col");   // also a prefix
  EXPECT_EQ(nearest_key("rwo", cell), "");         // 2 edits on 3 letters: too far
  EXPECT_EQ(nearest_key("appaer_s", cell), "appear_s");
  EXPECT_EQ(nearest_key("servic_s", cell), "service_s");
  EXPECT_EQ(nearest_key("speed", cell), "");
  EXPECT_EQ(nearest_key("xyz", cell), "");
}

TEST(UnknownFields, TheErrorNamesThePathTheKeyAndWhatIsAllowed) {
  json j = json::parse(R"({"robots": [{"row": 1, "col": 1}], "targets": [{"row": 2, "colum": 1}]})");
  EXPECT_EQ(error_of(j),
            "scenario: targets[0].colum: unknown field (did you mean 'col'? allowed here: row, "
            "col, appear_s, service_s)");
  j = json::parse(R"({"robots": [{"row": 1, "col": 1}], "targets": [], "allocator": "greedy"})");
  EXPECT_EQ(error_of(j), "");  // an allocator by name only is not an object
  j["allocator"] = {{"name", "greedy"}, {"params", {{"anything", 1}}}};
  EXPECT_EQ(error_of(j), "");  // params are the allocator's own
  EXPECT_EQ(error_of(json::array()), "");  // not an object: the reader says what it should be
}

// The table's keys are exactly the schema's properties of each object.
TEST(UnknownFields, TheTableIsTheSchemas) {
  const json schema = json::parse(
      testing::read_file((testing::source_dir() / "schemas/scenario.schema.json").string()));
  const json& p = schema["properties"];
  auto keys = [](const json& props) {
    std::set<std::string> out;
    for (const auto& [k, v] : props.items()) out.insert(k);
    return out;
  };
  std::map<std::string, std::set<std::string>> want = {
      {"", keys(p)},
      {"robots[]", keys(p["robots"]["items"]["properties"])},
      {"targets[]", keys(p["targets"]["items"]["properties"])},
      {"clock", keys(p["clock"]["properties"])},
      {"physics", keys(p["physics"]["properties"])},
      {"network", keys(p["network"]["properties"])},
      {"outputs", keys(p["outputs"]["properties"])},
      {"mission", keys(p["mission"]["properties"])},
      {"radio", keys(p["radio"]["properties"])},
      {"events[]", keys(p["events"]["items"]["properties"])},
  };
  for (const json& alt : p["allocator"]["oneOf"]) {
    if (alt.contains("properties")) want["allocator"] = keys(alt["properties"]);
  }
  std::map<std::string, std::set<std::string>> have;
  for (const auto& [path, known] : scenario_field_table()) {
    have[path] = std::set<std::string>(known.begin(), known.end());
  }
  EXPECT_EQ(have, want);
}

// Every shipped scenario and the full form the project writes (to_json, with a mission and
// events) pass the check.
TEST(UnknownFields, EveryScenarioTheProjectWritesPasses) {
  Scenario s = default_scenario();
  EXPECT_EQ(error_of(to_json(s)), "");
  for (const char* name : {"robot-failure.json", "mission-12-tasks.json", "wall-path-costs.json",
                           "lossy-network.json", "realtime.json", "radio-split.json"}) {
    const std::string file = (testing::source_dir() / "scenarios" / name).string();
    EXPECT_EQ(error_of(json::parse(testing::read_file(file))), "") << name;
    EXPECT_EQ(error_of(to_json(load_scenario_file(file))), "") << name;
  }
}

}  // namespace
}  // namespace garcia::episode
