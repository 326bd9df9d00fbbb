// `arena report DIR`: report.html (self-contained), PNG plots and report-data.json for a sweep
// directory (summary.csv) or an episode directory (result.json). The plots are drawn by
// scripts/arena_report.py with Debian's python3-matplotlib, run as a child process with the
// first interpreter that can import it (python3 on PATH, then /usr/bin/python3).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/data_dir.h"
#include "episode/catalog.h"
#include "episode/records_json.h"
#include "episode/slurm_client.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

struct ReportArgs {
  std::string dir;     // sweep or episode directory
  std::string python;  // interpreter; "" = python3, then /usr/bin/python3
};

std::string report_script() {
  if (const char* env = std::getenv("GARCIA_REPORT_SCRIPT"); env != nullptr && *env != '\0') {
    return env;
  }
  return data_file("scripts/arena_report.py");
}

std::string find_python(const std::string& wanted) {
  std::vector<std::string> candidates;
  if (!wanted.empty()) {
    candidates.push_back(wanted);
  } else {
    candidates = {"python3", "/usr/bin/python3"};  // Debian's python3-matplotlib: the latter
  }
  for (const std::string& p : candidates) {
    const auto r = episode::run_program({p, "-c", "import matplotlib, numpy; print(1)"});
    if (r.exit_code == 0 && r.out == "1\n") return p;
  }
  return "";
}

// The grid of an episode directory's arena as "rows cols square_m x0 y0", for the script's
// distance plot (it turns target cells into world points); "" for a sweep directory or when
// the arena is unknown here (the report then says why the plot is missing).
std::string episode_grid(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path result = fs::path(dir) / "result.json";
  if (fs::exists(fs::path(dir) / "summary.csv") || !fs::exists(result)) return "";
  try {
    const nlohmann::json j = episode::read_json_file(result.string(), "report");
    const std::string arena = j.at("scenario").at("arena").get<std::string>();
    const auto info = episode::builtin_catalog(default_models_dir()).find_arena(arena);
    if (!info) return "";
    const maps::GridSpec& g = info->grid;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%d %d %.17g %.17g %.17g", g.rows, g.cols, g.square,
                  g.origin_x, g.origin_y);
    return buf;
  } catch (const std::exception&) {
    return "";  // the script reads result.json itself and names what is wrong with it
  }
}

void report(const ReportArgs& a) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(a.dir, ec)) {
    throw CommandError(1, "report: " + a.dir +
                              " is not a directory; give a sweep directory "
                              "(with summary.csv) or an episode directory (with result.json)");
  }
  const std::string script = report_script();
  if (script.empty() || !fs::exists(script, ec)) {
    throw CommandError(1, "report: the report script " +
                              (script.empty() ? "scripts/arena_report.py" : script) +
                              " is missing (garcia-arena's data: " + find_data().looked +
                              "); install garcia-arena or set GARCIA_REPORT_SCRIPT to "
                              "scripts/arena_report.py of the source tree");
  }
  const std::string py = find_python(a.python);
  if (py.empty()) {
    throw CommandError(1, "report: no python3 with matplotlib and numpy found" +
                              (a.python.empty() ? std::string() : " (tried " + a.python + ")") +
                              "; install them: apt-get install python3-matplotlib python3-numpy");
  }
  std::vector<std::string> argv = {py, script, a.dir};
  if (const std::string grid = episode_grid(a.dir); !grid.empty()) {
    argv.insert(argv.end(), {"--grid", grid});
  }
  const auto r = episode::run_program(argv);
  std::fputs(r.out.c_str(), stdout);
  if (r.exit_code != 0) {
    std::string why = r.err;
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    if (why.empty()) why = "the report script failed (exit " + std::to_string(r.exit_code) + ")";
    if (why.rfind("arena report: ", 0) == 0) why = why.substr(14);
    throw CommandError(1, "report: " + why);
  }
}

}  // namespace

CLI::App* add_report_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write report.html (self-contained: plots embedded, opens from disk), one PNG per plot "
      "and report-data.json (the numbers behind every plot) into DIR. A sweep directory "
      "(summary.csv): each metric (robots reached %, cost gap, decision time, messages, "
      "collisions, metres driven, time to reach) against each varied axis, one line per "
      "allocator (per planner when one allocator was swept) with 95% confidence intervals, "
      "and a table per condition counting failures by outcome. An episode directory "
      "(result.json): its outcome, a table per robot, paths.png and the distance to target over "
      "time. Needs python3-matplotlib. Exit status: 0 written, 1 bad directory or no matplotlib");
  auto a = std::make_shared<ReportArgs>();
  cmd->add_option("dir", a->dir, "sweep or episode directory")->required();
  cmd->add_option("--python", a->python,
                  "Python interpreter with matplotlib (default: python3, then /usr/bin/python3)");
  cmd->callback([a] { report(*a); });
  return cmd;
}

}  // namespace garcia::cli
