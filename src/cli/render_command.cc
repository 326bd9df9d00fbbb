// `arena render DIR`: redraw paths.png from a result directory (result.json + trajectories.csv);
// --frames also writes a PNG sequence (DIR/frames/) and, when ffmpeg is installed, an MP4.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "episode/mission_marks.h"
#include "episode/paths_image.h"
#include "episode/records_json.h"
#include "episode/scenario_json.h"
#include "episode/trajectory_csv.h"
#include "render/mp4_encoder.h"
#include "render/render_size.h"

namespace garcia::cli {

namespace fs = std::filesystem;

namespace {

struct RenderArgs {
  std::string dir;                  // result directory
  bool frames = false;              // also a frame sequence
  std::optional<std::string> size;  // WxH
  double fps = 10;                  // frames per simulated second
  std::optional<std::string> out;   // paths.png path override
};

void render_dir(const RenderArgs& a) {
  const fs::path dir = a.dir;
  const fs::path result_path = dir / "result.json";
  const nlohmann::json result = episode::read_json_file(
      result_path.string(), "render", "; give the --out directory of an `arena run`");
  if (!result.is_object() || !result.contains("scenario")) {
    throw std::runtime_error("render: " + result_path.string() + " has no \"scenario\" field");
  }
  const episode::Scenario s = episode::parse_scenario(result["scenario"]);
  const auto samples = episode::read_trajectories_csv((dir / "trajectories.csv").string());
  episode::PathsImageOptions o;
  if (a.size) {
    const render::ImageSize size = render::parse_image_size(*a.size);
    o.width = size.width;
    o.height = size.height;
  }
  // The mission's verdicts (served times, cancels, failures); absent in an older result.json.
  const std::optional<episode::MissionOut> mission = episode::read_mission_marks(result);
  const episode::MissionOut* marks = mission ? &*mission : nullptr;
  const std::string png = a.out ? *a.out : (dir / "paths.png").string();
  episode::write_paths_png(s, samples, png, o, marks);
  std::printf("wrote %s\n", png.c_str());
  if (a.frames) {
    render::FrameSequenceOptions f;
    f.dir = (dir / "frames").string();
    f.fps = a.fps;
    if (render::find_program("ffmpeg")) f.mp4 = (dir / "episode.mp4").string();
    const render::FrameSequenceReport r = episode::write_frames(s, samples, f, o, marks);
    std::printf("wrote %d frames (%.1f..%.1f s) into %s/\n", r.frames, r.start, r.end,
                f.dir.c_str());
    if (r.mp4_written) {
      std::printf("wrote %s\n", f.mp4.c_str());
    } else {
      std::printf("no MP4: %s\n",
                  f.mp4.empty() ? "ffmpeg is not installed" : "ffmpeg failed (see its log)");
    }
  }
}

}  // namespace

CLI::App* add_render_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Redraw paths.png (top-down arena, grid, numbered targets as the mission section judged "
      "them, each robot's path in its own colour with start/end markers and a legend) from a "
      "result directory; OSMesa, no display");
  auto a = std::make_shared<RenderArgs>();
  cmd->add_option("dir", a->dir, "Result directory of `arena run` (result.json, trajectories.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--frames", a->frames,
                "Also write a PNG frame sequence into DIR/frames/ and DIR/episode.mp4 when ffmpeg "
                "is installed");
  cmd->add_option("--size", a->size, "Picture size WxH; default: the scenario's outputs, 800x960");
  cmd->add_option("--fps", a->fps, "Frames per simulated second for --frames")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", a->out, "Where to write the picture; default DIR/paths.png");
  cmd->callback([a] { render_dir(*a); });
  return cmd;
}

}  // namespace garcia::cli
