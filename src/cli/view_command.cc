// `arena view DIR`: writes DIR/replay.html, the self-contained replay page of an episode
// directory (src/view/replay_page.h, docs/replay.md). `arena export DIR --mcap FILE`: the same
// episode as an MCAP recording for robotics viewers (src/view/mcap_export.h).
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "mcap/compression.h"
#include "view/mcap_export.h"
#include "view/replay_page.h"

namespace garcia::cli {

namespace {

struct ViewArgs {
  std::string dir;  // episode directory
  std::string out;  // page path; "" = DIR/replay.html
};

struct ExportArgs {
  std::string dir;                  // episode directory
  std::string mcap;                 // MCAP file to write
  std::string compression = "zstd";  // zstd or none
};

void view(const ViewArgs& a) {
  try {
    const std::string path = view::write_replay_page(a.dir, a.out);
    std::printf("wrote %s\n", path.c_str());
  } catch (const std::exception& e) {
    throw CommandError(1, std::string("view: ") + e.what());
  }
}

void export_mcap(const ExportArgs& a) {
  view::McapExportOptions o;
  if (!mcap::parse_compression(a.compression, &o.compression)) {
    throw CommandError(1, "export: --compression must be zstd or none, not '" + a.compression + "'");
  }
  try {
    const view::McapExportReport r = view::write_episode_mcap(a.dir, a.mcap, o);
    std::printf("wrote %s: %llu messages on %zu channels in %u chunks (%s)\n", a.mcap.c_str(),
                static_cast<unsigned long long>(r.messages), r.per_topic.size(), r.chunks,
                a.compression.c_str());
  } catch (const std::exception& e) {
    throw CommandError(1, std::string("export: ") + e.what());
  }
}

}  // namespace

void write_run_views(const std::string& dir, bool page, const std::string& mcap_path,
                     const std::string& compression) {
  if (page) view(ViewArgs{dir, ""});
  if (!mcap_path.empty()) export_mcap(ExportArgs{dir, mcap_path, compression});
}

CLI::App* add_view_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write DIR/replay.html: one self-contained page (open it from disk in any browser) that "
      "replays an episode: the arena top-down with robots, trails and targets over time, the "
      "protocol's messages on a timeline of the same clock, each robot's phase and target; "
      "docs/replay.md");
  auto a = std::make_shared<ViewArgs>();
  cmd->add_option("dir", a->dir, "Result directory of `arena run` (result.json, trajectories.csv, "
                                 "messages.jsonl)")
      ->required();
  cmd->add_option("--out", a->out, "Where to write the page; default DIR/replay.html");
  cmd->callback([a] { view(*a); });
  return cmd;
}

CLI::App* add_export_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write an episode directory as an MCAP recording (json messages, jsonschema schemas): "
      "per-robot poses (foxglove.PoseInFrame), the scene (foxglove.SceneUpdate), every tapped "
      "protocol message, log and mission events; for Foxglove, Lichtblick and MCAP tools");
  auto a = std::make_shared<ExportArgs>();
  cmd->add_option("dir", a->dir, "Result directory of `arena run`")->required();
  cmd->add_option("--mcap", a->mcap, "MCAP file to write")->required();
  cmd->add_option("--compression", a->compression, "Chunk compression: zstd or none")
      ->capture_default_str();
  cmd->callback([a] { export_mcap(*a); });
  return cmd;
}

}  // namespace garcia::cli
