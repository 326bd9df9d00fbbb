#include "episode/paths_image.h"

#include <numbers>

#include "episode/arena_occupancy.h"
#include "episode/mission_marks.h"
#include "episode/planner_choice.h"
#include "episode/scenario_json.h"
#include "episode/scene_spec.h"
#include "physics/mujoco_ptr.h"
#include "physics/scene_builder.h"
#include "render/png_io.h"
#include "render/top_down_renderer.h"

namespace garcia::episode {

render::PathScene make_path_scene(const Scenario& s, const maps::GridSpec& grid,
                                  const std::vector<TrajectorySample>& samples,
                                  const maps::OccupancyMap* occupancy,
                                  const MissionOut* mission) {
  render::PathScene scene;
  scene.grid = grid;
  if (occupancy != nullptr && occupancy->rows == grid.rows && occupancy->cols == grid.cols) {
    for (int r = 0; r < grid.rows; ++r) {
      for (int c = 0; c < grid.cols; ++c) {
        if (occupancy->blocked({r, c})) scene.blocked.push_back({r, c});
      }
    }
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    scene.targets.push_back({s.targets[j].row, s.targets[j].col, "t" + std::to_string(j)});
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    render::RobotTrack t;
    t.name = "r" + std::to_string(i) + " " + robot_address(s.network, static_cast<int>(i));
    scene.robots.push_back(std::move(t));
  }
  for (const TrajectorySample& p : samples) {
    if (p.robot < 0 || static_cast<std::size_t>(p.robot) >= scene.robots.size()) continue;
    scene.robots[static_cast<std::size_t>(p.robot)].samples.push_back({p.t, p.x, p.y, p.yaw});
  }
  // What ran: name, allocator, planner ("auto" as the map resolves it), team x targets, seed.
  const std::string planner =
      occupancy != nullptr
          ? choose_planner(s.planner, *occupancy, static_cast<int>(s.robots.size()))
          : s.planner;
  scene.title = s.name + " - " + s.allocator.name + ", " + planner + ", " +
                std::to_string(s.robots.size()) + " robots x " + std::to_string(s.targets.size()) +
                " targets, seed " + std::to_string(s.seed);
  if (mission != nullptr) apply_mission_marks(&scene, s, *mission);
  return scene;
}

namespace {

// The scenario's scene at the start cells: the model the renderer draws.
Scene compose(const Scenario& s, const std::string& models_dir) {
  return build_scene(scene_spec_of(s, models_dir));
}

// Each track moves its robot's chassis body (the model's name for robots[i].body).
render::PathScene with_bodies(render::PathScene ps, const Scene& scene) {
  for (std::size_t i = 0; i < ps.robots.size() && i < scene.robots.size(); ++i) {
    const char* name = mj_id2name(scene.model.get(), mjOBJ_BODY, scene.robots[i].body);
    if (name != nullptr) ps.robots[i].body = name;
  }
  return ps;
}

render::RenderOptions render_options(const Scenario& s, const PathsImageOptions& o) {
  render::RenderOptions ro;
  ro.size = {o.width > 0 ? o.width : s.outputs.image_width,
             o.height > 0 ? o.height : s.outputs.image_height};
  return ro;
}

}  // namespace

render::RenderedFrame write_paths_png(const Scenario& s,
                                      const std::vector<TrajectorySample>& samples,
                                      const std::string& png_path, const PathsImageOptions& o,
                                      const MissionOut* mission) {
  Scene scene = compose(s, o.models_dir);
  MjDataPtr data(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), data.get());
  render::TopDownRenderer renderer(scene.model.get(), render_options(s, o));
  const auto map = arena_occupancy(s.arena, o.models_dir);
  render::RenderedFrame f = renderer.render(
      with_bodies(make_path_scene(s, scene.grid, samples, map.get(), mission), scene), data.get());
  render::write_png(png_path, f.image);
  return f;
}

render::FrameSequenceReport write_frames(const Scenario& s,
                                         const std::vector<TrajectorySample>& samples,
                                         const render::FrameSequenceOptions& frames,
                                         const PathsImageOptions& o, const MissionOut* mission) {
  Scene scene = compose(s, o.models_dir);
  MjDataPtr data(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), data.get());
  render::TopDownRenderer renderer(scene.model.get(), render_options(s, o));
  const auto map = arena_occupancy(s.arena, o.models_dir);
  return render::render_frame_sequence(
      renderer, with_bodies(make_path_scene(s, scene.grid, samples, map.get(), mission), scene),
      data.get(), frames);
}

}  // namespace garcia::episode
