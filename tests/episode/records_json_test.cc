// Tests of src/episode/records_json.*: one JSON shape per record wherever it is written
// (result.json, the agent report), and one reader/writer whose errors name the file.
#include "episode/records_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "episode/result_json.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

BehaviorResult pivot() {
  BehaviorResult b;
  b.id = 7;
  b.kind = BehaviorKind::kPivot;
  b.param = 1.5;
  b.status = BehaviorStatus::kNormal;
  b.started = from_seconds(2.0);
  b.ended = from_seconds(3.25);
  return b;
}

TEST(RecordsJson, BehaviourHasOneShapeInResultAndDecision) {
  const json expect = {{"kind", "pivot"},
                       {"param", 1.5},
                       {"status", "NORMAL"},
                       {"started_s", 2.0},
                       {"ended_s", 3.25}};
  EXPECT_EQ(to_json(behaviour_out(pivot())), expect);
  agents::DecisionRecord d;
  d.behaviours = {pivot()};
  d.iterations = 8;
  const json dj = to_json(d);
  ASSERT_EQ(dj["behaviours"].size(), 1u);
  EXPECT_EQ(dj["behaviours"][0], expect);  // the agent report's shape is result.json's
  EXPECT_EQ(dj["iterations"], 8);
  EpisodeResult r;
  RobotOut ro;
  ro.behaviours = {behaviour_out(pivot())};
  r.robots = {ro};
  EXPECT_EQ(to_json(r)["robots"][0]["behaviours"][0], expect);
  BehaviorResult never = pivot();
  never.started = -1;
  EXPECT_EQ(to_json(behaviour_out(never))["started_s"], -1.0);
}

TEST(RecordsJson, CellsCollisionsFalls) {
  EXPECT_EQ(to_json(Cell{3, 4}), (json{{"row", 3}, {"col", 4}}));
  EXPECT_EQ(wire_cell_json(net::Cell{7, 5}), json::array({7, 5}));
  EXPECT_TRUE(wire_cell_json(kUnsetLocation).is_null());  // unset LOC
  EXPECT_EQ(to_json(CollisionOut{1.5, "r0", "wall_north"}),
            (json{{"time_s", 1.5}, {"a", "r0"}, {"b", "wall_north"}}));
  EXPECT_EQ(to_json(FallOut{2.0, "r1"}), (json{{"time_s", 2.0}, {"robot", "r1"}}));
}

TEST(RecordsJson, ReadAndWriteNameTheFile) {
  testing::TempDir tmp("records");
  const std::string path = tmp.file("a.json");
  write_json_file(path, json{{"x", 1}});
  EXPECT_EQ(read_json_file(path, "test"), (json{{"x", 1}}));
  try {
    read_json_file(tmp.file("missing.json"), "render", "; give the --out directory");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "render: cannot open '" + tmp.file("missing.json") +
                  "': No such file or directory; give the --out directory");
  }
  std::ofstream(tmp.file("bad.json")) << "{\"x\": ";
  try {
    read_json_file(tmp.file("bad.json"), "sweep spec");
    ADD_FAILURE() << "no error for bad JSON";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sweep spec: " + tmp.file("bad.json") +
                                              " is not valid JSON: ",
                                          0),
              0u)
        << e.what();
  }
  EXPECT_THROW(write_json_file(tmp.file("no/such/dir/a.json"), json::object()),
               std::runtime_error);
}

}  // namespace
}  // namespace garcia::episode
