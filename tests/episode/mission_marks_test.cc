// Tests of src/episode/mission_marks.*: a mission's verdicts (served times and servers, cancels,
// failures and recoveries) land on the path scene, result.json's mission section reads back
// into them (bad fields named), and paths.png of a small mission shows the served target's
// label in its server's colour (real OSMesa rendering).
#include "episode/mission_marks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "episode/arena_occupancy.h"
#include "episode/default_scenario.h"
#include "episode/paths_image.h"
#include "episode/result_json.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

// The default scenario as a mission: t3 appears at 20 s, t2 is cancelled at 4 s, robot 1 fails
// at 3 s and recovers at 6 s.
Scenario mission_scenario() {
  Scenario s = default_scenario();  // 3 robots on row 9, 4 targets
  s.mission.replan = Replan::kOnIdle;
  s.timing.assign(s.targets.size(), TargetTiming{});
  s.timing[3].appear_s = 20.0;
  s.events = {
      {3.0, EventKind::kFail, 1}, {4.0, EventKind::kCancel, -1, 2}, {6.0, EventKind::kRecover, 1}};
  return s;
}

// t0 served by robot 0 at 12.5 s, t1 by robot 2 at 30 s, t2 and t3 never; robot 1 failed at
// 3.01 s (the first tick at or after the event).
MissionOut mission_result(const Scenario& s) {
  MissionOut m;
  m.targets.resize(s.targets.size());
  for (std::size_t j = 0; j < m.targets.size(); ++j) m.targets[j].index = static_cast<int>(j);
  m.targets[0].served_s = 12.5;
  m.targets[0].served_by = 0;
  m.targets[1].served_s = 30.0;
  m.targets[1].served_by = 2;
  m.robots.resize(s.robots.size());
  for (std::size_t i = 0; i < m.robots.size(); ++i) m.robots[i].index = static_cast<int>(i);
  m.robots[1].failed_s = 3.01;
  return m;
}

TEST(MissionMarks, TheVerdictsLandOnTheScene) {
  const Scenario s = mission_scenario();
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  const MissionOut m = mission_result(s);
  const render::PathScene scene = make_path_scene(s, grid, {}, nullptr, &m);
  ASSERT_EQ(scene.targets.size(), 4u);
  for (const render::TargetMark& t : scene.targets) EXPECT_TRUE(t.judged);
  EXPECT_EQ(scene.targets[0].served_s, 12.5);
  EXPECT_EQ(scene.targets[0].served_by, 0);
  EXPECT_EQ(scene.targets[1].served_by, 2);
  EXPECT_FALSE(scene.targets[2].served_s);
  EXPECT_EQ(scene.targets[2].cancelled_s, 4.0);
  EXPECT_FALSE(scene.targets[3].cancelled_s);
  EXPECT_EQ(scene.targets[3].appear_s, 20.0);
  ASSERT_EQ(scene.robots[1].failures.size(), 1u);
  EXPECT_EQ(scene.robots[1].failures[0].at_s, 3.01) << "the mission's own failure time";
  EXPECT_EQ(scene.robots[1].failures[0].recovered_s, 6.0);
  EXPECT_TRUE(scene.robots[0].failures.empty());
  // Without verdicts the targets stay plain.
  const render::PathScene plain = make_path_scene(s, grid, {}, nullptr, nullptr);
  for (const render::TargetMark& t : plain.targets) EXPECT_FALSE(t.judged);
}

TEST(MissionMarks, ACancelAfterTheServiceLeavesTheTargetServed) {
  Scenario s = mission_scenario();
  s.events = {{40.0, EventKind::kCancel, -1, 0}};  // t0 was served at 12.5 s
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  const MissionOut m = mission_result(s);
  const render::PathScene scene = make_path_scene(s, grid, {}, nullptr, &m);
  EXPECT_FALSE(scene.targets[0].cancelled_s);
  EXPECT_EQ(scene.targets[0].served_s, 12.5);
}

TEST(MissionMarks, AOneShotRunUnderAnExternalHostKeepsPlainTargets) {
  Scenario s = default_scenario();
  s.network.host = HostKind::kExternal;  // its TAR replaced the targets the tracker judged
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  const MissionOut m = mission_result(s);
  const render::PathScene scene = make_path_scene(s, grid, {}, nullptr, &m);
  for (const render::TargetMark& t : scene.targets) EXPECT_FALSE(t.judged);
  // A mission under an external host keeps the scenario's targets: its verdicts are drawn.
  s.mission.replan = Replan::kOnIdle;
  EXPECT_TRUE(make_path_scene(s, grid, {}, nullptr, &m).targets[0].judged);
}

TEST(MissionMarks, ResultJsonReadsBackIntoTheVerdicts) {
  const Scenario s = mission_scenario();
  EpisodeResult r;
  r.scenario = s;
  r.mission = mission_result(s);
  const std::optional<MissionOut> back = read_mission_marks(to_json(r));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->targets.size(), 4u);
  EXPECT_EQ(back->targets[0].served_s, 12.5);
  EXPECT_EQ(back->targets[1].served_by, 2);
  EXPECT_FALSE(back->targets[2].served_s);
  ASSERT_EQ(back->robots.size(), 3u);
  EXPECT_EQ(back->robots[1].failed_s, 3.01);
  EXPECT_FALSE(back->robots[0].failed_s);
  EXPECT_FALSE(read_mission_marks(json{{"scenario", json::object()}}))
      << "a result written before missions has no verdicts";
}

TEST(MissionMarks, BadMissionFieldsAreNamed) {
  auto message = [](const json& j) {
    try {
      read_mission_marks(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const json ok_robot = {{"failed_s", nullptr}};
  json j = {
      {"mission", {{"targets", json::array({{{"served_s", "soon"}}})}, {"robots", json::array()}}}};
  EXPECT_NE(message(j).find("mission.targets[0].served_s must be a number or null, not a string"),
            std::string::npos)
      << message(j);
  j = {{"mission",
        {{"targets", json::array({{{"served_s", nullptr}}, {{"served_s", 4.0}}})},
         {"robots", json::array({ok_robot})}}}};
  EXPECT_NE(
      message(j).find("mission.targets[1].served_by must be a robot index (a whole number from 0)"),
      std::string::npos)
      << message(j);
  j = {{"mission", {{"targets", json::array()}, {"robots", json::array({{{"failed_s", true}}})}}}};
  EXPECT_NE(message(j).find("mission.robots[0].failed_s"), std::string::npos) << message(j);
  j = {{"mission", {{"robots", json::array()}}}};
  EXPECT_NE(message(j).find("mission.targets must be an array"), std::string::npos) << message(j);
}

TEST(MissionMarks, PathsPngShowsTheServedLabelInTheServersColour) {
  testing::install_warning_recorder();
  TempDir tmp("mission-marks");
  const Scenario s = mission_scenario();
  const maps::GridSpec grid = arena_grid(s.arena, default_models_dir());
  // Robot 0 drives from its start to t0's cell, robot 2 to t1's; robot 1 moves a little North
  // and stops (it failed).
  std::vector<TrajectorySample> samples;
  auto drive = [&](int robot, Cell from, Cell to, double t0, double t1) {
    for (int k = 0; k <= 40; ++k) {
      const double f = k / 40.0;
      const double x = grid.cell_center_x(from.col) +
                       f * (grid.cell_center_x(to.col) - grid.cell_center_x(from.col));
      const double y = grid.cell_center_y(from.row) +
                       f * (grid.cell_center_y(to.row) - grid.cell_center_y(from.row));
      samples.push_back({t0 + f * (t1 - t0), robot, x, y, M_PI / 2, x, y, M_PI / 2});
    }
  };
  drive(0, s.robots[0].cell, s.targets[0], 0.0, 12.5);
  drive(1, s.robots[1].cell, {8, s.robots[1].cell.col}, 0.0, 3.01);
  drive(2, s.robots[2].cell, s.targets[1], 0.0, 30.0);
  const MissionOut m = mission_result(s);
  const render::RenderedFrame f = write_paths_png(s, samples, tmp.file("paths.png"), {}, &m);
  ASSERT_EQ(f.targets.size(), 4u);
  EXPECT_EQ(f.targets[0].look, render::TargetLook::kServed);
  EXPECT_EQ(f.targets[2].look, render::TargetLook::kCancelled);
  EXPECT_EQ(f.targets[3].look, render::TargetLook::kOpen);
  for (int j : {0, 1}) {
    const render::PixelRect& sw = f.targets[static_cast<std::size_t>(j)].swatch;
    ASSERT_GT(sw.width, 0) << "target " << j;
    const int server = m.targets[static_cast<std::size_t>(j)].served_by.value();
    EXPECT_EQ(f.image.at(sw.x + sw.width / 2, sw.y + sw.height / 2), render::palette_color(server))
        << "target " << j << "'s swatch";
  }
  EXPECT_EQ(testing::g_mujoco_warnings.load(), 0);
}

}  // namespace
}  // namespace garcia::episode
