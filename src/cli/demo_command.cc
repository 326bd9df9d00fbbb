// `arena demo`: a short headless physics demo. Robots spread over the arena each drive small
// squares; writes <out>/demo.json with per-robot start/final pose, path length, odometry
// error, behaviour statuses, collisions and falls, and the sim/wall time and real-time factor.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/demo_drive.h"
#include "core/log.h"
#include "physics/placements.h"
#include "physics/world.h"

namespace garcia::cli {
namespace {

struct DemoOptions {
  std::string arena = "thesis-10x8";  // name or file
  int robots = 4;                     // how many
  std::uint64_t seed = 1;             // sensor noise seed
  std::string out = "out";            // output directory
  double duration = 30;               // simulated seconds
  double side = 0.5;                  // square side, metres
};

nlohmann::json pose_json(const Pose2& p) {
  return {{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}};
}

void run_demo(const DemoOptions& o) {
  if (o.robots < 1) throw CommandError(2, "--robots must be >= 1");
  if (!(o.duration > 0)) throw CommandError(2, "--duration must be > 0 s");
  SceneSpec spec;
  spec.arena = o.arena;
  spec.robots = spread_placements(arena_grid(o.arena, default_models_dir()), o.robots);
  WorldConfig cfg;
  cfg.seed = o.seed;
  cfg.trajectory_period = 0;
  World world(build_scene(spec), cfg);
  std::vector<SquarePatrol> patrols(static_cast<size_t>(o.robots), SquarePatrol(o.side));
  std::vector<Pose2> start;
  for (int i = 0; i < o.robots; ++i) {
    start.push_back(world.true_pose(i));
    world.body(i).reset_odometry(start.back());
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const SimNanos end = from_seconds(o.duration);
  while (world.clock().now() < end) {
    for (int i = 0; i < o.robots; ++i) patrols[static_cast<size_t>(i)].update(world.body(i));
    world.tick();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const WorldStats st = world.stats();

  nlohmann::json j;
  j["arena"] = world.scene().arena_name;
  j["grid"] = {{"rows", world.grid().rows},
               {"cols", world.grid().cols},
               {"square_m", world.grid().square},
               {"origin_x", world.grid().origin_x},
               {"origin_y", world.grid().origin_y}};
  j["seed"] = o.seed;
  j["sim_time_s"] = st.sim_s;
  j["wall_time_s"] = wall;
  j["rtf"] = wall > 0 ? st.sim_s / wall : 0.0;
  j["mujoco_warnings"] = st.mujoco_warnings;
  for (int i = 0; i < o.robots; ++i) {
    const Pose2 fin = world.true_pose(i), odo = world.body(i).odometry();
    patrols[static_cast<size_t>(i)].update(world.body(i));  // collect the last results
    nlohmann::json r;
    r["name"] = world.body(i).name();
    r["start"] = pose_json(start[static_cast<size_t>(i)]);
    r["final"] = pose_json(fin);
    r["odometry"] = pose_json(odo);
    r["odometry_error_m"] = std::hypot(fin.x - odo.x, fin.y - odo.y);
    r["path_length_m"] = world.path_length(i);
    r["statuses"] = patrols[static_cast<size_t>(i)].statuses();
    j["robots"].push_back(r);
  }
  j["collisions"] = nlohmann::json::array();
  for (const auto& c : world.collisions()) {
    j["collisions"].push_back({{"time_s", to_seconds(c.time)},
                               {"robot", c.robot_name},
                               {"other", c.other},
                               {"other_is_robot", c.other_robot >= 0}});
  }
  j["falls"] = nlohmann::json::array();
  for (const auto& f : world.falls()) {
    j["falls"].push_back({{"time_s", to_seconds(f.time)}, {"robot", f.robot_name}});
  }
  std::filesystem::create_directories(o.out);
  const std::string file = (std::filesystem::path(o.out) / "demo.json").string();
  std::ofstream os(file);
  if (!os) throw CommandError(1, "cannot write " + file);
  os << j.dump(2) << "\n";
  std::printf(
      "demo: %d robots on %s, %.1f s simulated in %.2f s (rtf %.1f), %zu collisions; "
      "wrote %s\n",
      o.robots, j["arena"].get<std::string>().c_str(), st.sim_s, wall, j["rtf"].get<double>(),
      world.collisions().size(), file.c_str());
}

}  // namespace

CLI::App* add_demo_command(CLI::App& app) {
  auto opts = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "Short headless physics demo: robots drive squares; writes <out>/demo.json");
  cmd->add_option("--arena", opts->arena, "arena name (models/arenas/<name>.xml) or file")
      ->capture_default_str();
  cmd->add_option("--robots", opts->robots, "number of robots")->capture_default_str();
  cmd->add_option("--seed", opts->seed, "seed of the sensor noise")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", opts->out, "output directory")->capture_default_str();
  cmd->add_option("--duration", opts->duration, "simulated seconds")->capture_default_str();
  cmd->add_option("--side", opts->side, "side of each robot's square, metres")
      ->capture_default_str();
  cmd->callback([opts] { run_demo(*opts); });
  return cmd;
}

}  // namespace garcia::cli
