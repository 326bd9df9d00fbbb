// Tests of src/episode/radio_spec.*, the radio's declared fields (scenario_fields.h) and the
// radio options of overrides.*: the scenario's radio block (models, presets with fields over
// them, the host's cell), its errors naming the field, and a perfect radio that leaves the
// written scenario as it was.
#include "episode/radio_spec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "episode/default_scenario.h"
#include "episode/overrides.h"
#include "episode/scenario_json.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

json with_radio(const json& radio) {
  json j = to_json(default_scenario());
  j["radio"] = radio;
  return j;
}

std::string error_of(const json& j) {
  try {
    check_against(parse_scenario(j), testing::small_catalog({"column-decided"}));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RadioSpec, PerfectIsTheDefaultAndIsNotWritten) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.radio.model, "perfect");
  EXPECT_FALSE(net::radio_active(s.radio.config));
  EXPECT_FALSE(to_json(s).contains("radio")) << "a perfect radio's scenario reads as before";
  EXPECT_FALSE(to_json(parse_scenario(with_radio({{"model", "perfect"}}))).contains("radio"));
}

TEST(RadioSpec, DiscWithRangeWallsAndHostCell) {
  const Scenario s = parse_scenario(with_radio(
      {{"model", "disc"}, {"range_m", 1.3}, {"walls", true}, {"host_cell", {{"row", 4}, {"col", 3}}}}));
  EXPECT_EQ(s.radio.config.model, net::RadioModel::kDisc);
  EXPECT_EQ(s.radio.config.range_m, 1.3);
  EXPECT_TRUE(s.radio.config.walls);
  ASSERT_TRUE(s.radio.host_cell);
  EXPECT_EQ(*s.radio.host_cell, (Cell{4, 3}));
  // Written out whole and read back the same.
  const json out = to_json(s);
  ASSERT_TRUE(out.contains("radio"));
  EXPECT_EQ(out["radio"]["model"], "disc");
  const Scenario back = parse_scenario(out);
  EXPECT_EQ(to_json(back), out);
}

TEST(RadioSpec, APresetSetsEveryFieldAndFieldsBesideItOverride) {
  const Scenario s = parse_scenario(with_radio({{"model", "wifi"}, {"range_m", 20}}));
  EXPECT_EQ(s.radio.model, "wifi");
  EXPECT_EQ(s.radio.config.model, net::RadioModel::kLogDistance);
  EXPECT_EQ(s.radio.config.range_m, 20) << "overridden";
  EXPECT_EQ(s.radio.config.capacity_bps, 54e6) << "the preset's";
  EXPECT_EQ(to_json(parse_scenario(to_json(s))), to_json(s));
  const Scenario r = parse_scenario(with_radio({{"model", "range-and-bearing"}}));
  EXPECT_EQ(r.radio.config.range_m, 3);
  EXPECT_TRUE(r.radio.config.walls);
}

TEST(RadioSpec, ErrorsNameTheField) {
  EXPECT_NE(error_of(with_radio({{"model", "smoke-signals"}})).find("radio.model"),
            std::string::npos);
  EXPECT_NE(error_of(with_radio({{"model", "disc"}})).find("range_m"), std::string::npos)
      << "a disc without a range";
  EXPECT_NE(error_of(with_radio({{"model", "disc"}, {"range_m", -2}})).find("range_m"),
            std::string::npos);
  EXPECT_NE(error_of(with_radio({{"drop_prob", 2}})).find("drop_prob"), std::string::npos);
  EXPECT_NE(error_of(with_radio({{"rnage_m", 2}})).find("rnage_m"), std::string::npos);
  EXPECT_NE(error_of(with_radio({{"range_m", "far"}})).find("range_m"), std::string::npos);
  EXPECT_NE(error_of(with_radio({{"model", "disc"}, {"range_m", 2},
                                 {"host_cell", {{"row", 40}, {"col", 1}}}}))
                .find("radio.host_cell"),
            std::string::npos)
      << "outside the 10 x 8 map";
}

TEST(RadioSpec, CommandLineOptionsSetTheBlock) {
  ScenarioOverrides o;
  o.radio = "disc";
  o.radio_range = 2.5;
  o.radio_walls = true;
  o.radio_capacity = 1e5;
  o.radio_drop = 0.1;
  const Scenario s =
      apply_overrides(default_scenario(), o, testing::small_catalog({"column-decided"}));
  EXPECT_EQ(s.radio.config.model, net::RadioModel::kDisc);
  EXPECT_EQ(s.radio.config.range_m, 2.5);
  EXPECT_TRUE(s.radio.config.walls);
  EXPECT_EQ(s.radio.config.capacity_bps, 1e5);
  EXPECT_EQ(s.radio.config.drop_prob, 0.1);
  ScenarioOverrides bad;
  bad.radio = "tin-cans";
  try {
    apply_overrides(default_scenario(), bad, testing::small_catalog({"column-decided"}));
    FAIL() << "an unknown model was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--radio"), std::string::npos) << e.what();
  }
  ScenarioOverrides no_range;
  no_range.radio = "disc";
  EXPECT_THROW(
      apply_overrides(default_scenario(), no_range, testing::small_catalog({"column-decided"})),
      std::invalid_argument);
}

}  // namespace
}  // namespace garcia::episode
