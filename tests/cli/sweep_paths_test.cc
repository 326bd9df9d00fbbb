// Tests of `arena sweep` through the binary (src/episode/sweep_spec.cc, sweep_summary.cc,
// src/cli/sweep_command.cc, sweep_report.cc): every path of a spec is taken from the spec's
// directory whatever the current directory (base, allocator_plugins, a base's plugin, out),
// --out from the current one; an episode that exits without a result is "failed" in its row, in
// aggregate.csv and in the table alike; `sweep --help` names every axis of the spec.
// Ports 33000-33199 (episode k of a sweep uses base + 2k and base + 2k + 1).
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

// Two robots and two targets on the thesis map, no image: a quick base.
json quick_base() {
  return json::parse(R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}],
                         "targets": [{"row": 5, "col": 1}, {"row": 6, "col": 4}],
                         "time_limit_s": 60, "outputs": {"image": false}})");
}

// The lines of a CSV file, header first.
std::vector<std::string> lines_of(const std::string& path) {
  std::istringstream in(testing::read_file(path));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The value of column `name` in every data row of a CSV file (no newline inside a field).
std::vector<std::string> column(const std::string& path, const std::string& name) {
  const std::vector<std::string> lines = lines_of(path);
  auto split = [](const std::string& l) {  // RFC 4180: a quoted field may hold commas
    std::vector<std::string> f(1);
    bool quoted = false;
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (quoted && l[i] == '"' && i + 1 < l.size() && l[i + 1] == '"') {
        f.back() += '"';
        ++i;
      } else if (l[i] == '"') {
        quoted = !quoted;
      } else if (l[i] == ',' && !quoted) {
        f.emplace_back();
      } else {
        f.back() += l[i];
      }
    }
    return f;
  };
  std::vector<std::string> out;
  if (lines.empty()) return out;
  const std::vector<std::string> head = split(lines[0]);
  const auto at = std::find(head.begin(), head.end(), name) - head.begin();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i]);
    out.push_back(static_cast<std::size_t>(at) < f.size() ? f[static_cast<std::size_t>(at)] : "");
  }
  return out;
}

// The trial's sweep: a plugin named relative to the spec, the spec run from another
// directory. Before, each episode looked for the plugin in its own directory and 3 of 6 failed
// "cannot open shared object file", and `out` was taken from the current directory.
TEST(SweepPaths, PluginsBaseAndOutAreTakenFromTheSpecsDirectory) {
  TempDir tmp("sweep-paths");
  const fs::path specs = fs::path(tmp.str()) / "specs";
  fs::create_directories(specs / "bases");
  fs::copy_file(GARCIA_EXAMPLE_PLUGIN, specs / "nearest.so");
  // A base file whose own plugin is relative to it (one directory down from the spec).
  json base = quick_base();
  base["allocator"] = {{"name", "nearest-first"}, {"plugin", "../nearest.so"}};
  std::ofstream((specs / "bases/base.json").string()) << base.dump(2);
  const json spec = {{"base", "bases/base.json"},
                     {"allocators", {"hungarian"}},
                     {"allocator_plugins", {"nearest.so"}},
                     {"seeds", {1, 2}},
                     {"out", "sw"},
                     {"base_port", 33000}};
  std::ofstream((specs / "spec.json").string()) << spec.dump(2);
  fs::create_directories(tmp.file("elsewhere"));
  std::string out;
  // From a directory that is neither the spec's nor its parent, the spec named relatively.
  ASSERT_EQ(testing::run_command("cd '" + tmp.file("elsewhere") + "' && '" + arena_binary() +
                                     "' sweep ../specs/spec.json --quiet -j 2",
                                 &out),
            0)
      << out;
  EXPECT_NE(out.find("sweep: 4 episodes, 4 completed cleanly"), std::string::npos) << out;
  const std::string summary = (specs / "sw/summary.csv").string();
  ASSERT_TRUE(fs::exists(summary)) << "out is relative to the spec: " << out;
  EXPECT_FALSE(fs::exists(tmp.file("elsewhere/sw")));
  EXPECT_EQ(column(summary, "allocator"),
            (std::vector<std::string>{"hungarian", "hungarian", "nearest-first", "nearest-first"}));
  for (const std::string& o : column(summary, "outcome")) EXPECT_EQ(o, "completed");
  // Every episode's scenario names the plugin by an absolute path.
  for (const auto& e : fs::directory_iterator(specs / "sw")) {
    if (!e.is_directory()) continue;
    const json s = json::parse(testing::read_file((e.path() / "scenario.json").string()));
    const std::string plugin = s["allocator"]["plugin"];
    if (s["allocator"]["name"] == "nearest-first") {
      EXPECT_TRUE(fs::path(plugin).is_absolute()) << plugin;
      EXPECT_TRUE(fs::exists(plugin)) << plugin;
    }
  }

  // No allocators axis: the base's own plugin runs; --out is relative to the current directory.
  const json spec2 = {{"base", "bases/base.json"}, {"seeds", {3}}, {"base_port", 33020}};
  std::ofstream((specs / "spec2.json").string()) << spec2.dump(2);
  ASSERT_EQ(testing::run_command("cd '" + tmp.file("elsewhere") + "' && '" + arena_binary() +
                                     "' sweep ../specs/spec2.json --quiet --out here",
                                 &out),
            0)
      << out;
  ASSERT_TRUE(fs::exists(tmp.file("elsewhere/here/summary.csv"))) << out;
  EXPECT_EQ(column(tmp.file("elsewhere/here/summary.csv"), "allocator"),
            std::vector<std::string>{"nearest-first"});
  EXPECT_EQ(column(tmp.file("elsewhere/here/summary.csv"), "outcome"),
            std::vector<std::string>{"completed"});
}

// Holds UDP port `port` on every address without SO_REUSEADDR, so an episode on it cannot bind.
class PortHolder {
 public:
  explicit PortHolder(int port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    ok_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~PortHolder() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return ok_; }

 private:
  int fd_ = -1;     // the socket
  bool ok_ = false;  // bound
};

// An episode whose process exits 5 before it runs (its UDP port is taken: "could not run")
// wrote no result: its row, aggregate.csv and the table all say "failed" (before: rows
// "failed", table "crashed").
TEST(SweepPaths, AnEpisodeThatExitsWithoutAResultIsFailedEverywhere) {
  TempDir tmp("sweep-failed");
  const json spec = {{"base", quick_base()},
                     {"allocators", {"hungarian"}},
                     {"seeds", {1, 2}},
                     {"out", "sw"},
                     {"base_port", 33040}};
  std::ofstream(tmp.file("spec.json")) << spec.dump(2);
  const PortHolder hold(33040);  // episode 0's UDP port
  ASSERT_TRUE(hold.ok());
  std::string out;
  EXPECT_EQ(testing::run_command(
                "'" + arena_binary() + "' sweep '" + tmp.file("spec.json") + "' --quiet -j 1", &out),
            5)
      << out;
  const std::string summary = tmp.file("sw/summary.csv");
  EXPECT_EQ(column(summary, "outcome"), (std::vector<std::string>{"failed", "completed"}));
  EXPECT_EQ(column(summary, "exit_code"), (std::vector<std::string>{"5", "0"}));
  EXPECT_NE(column(summary, "reason")[0].find("cannot bind UDP"), std::string::npos)
      << column(summary, "reason")[0];
  const std::string agg = tmp.file("sw/aggregate.csv");
  EXPECT_EQ(column(agg, "failed"), std::vector<std::string>{"1"});
  EXPECT_EQ(column(agg, "crashed"), std::vector<std::string>{"0"});
  EXPECT_EQ(column(agg, "failure_outcomes"), std::vector<std::string>{"failed 1"});
  // The table: a failed and a crashed column, 1 and 0.
  std::istringstream table(out);
  std::string head, row;
  for (std::string l; std::getline(table, l);) {
    if (l.rfind("group", 0) == 0) {
      head = l;
      std::getline(table, row);
    }
  }
  std::istringstream hs(head), rs(row);
  std::vector<std::string> hcols, rcols;
  for (std::string w; hs >> w;) hcols.push_back(w);
  for (std::string w; rs >> w;) rcols.push_back(w);
  ASSERT_EQ(hcols.size(), rcols.size()) << head << "\n" << row;
  for (std::size_t i = 0; i < hcols.size(); ++i) {
    if (hcols[i] == "failed") EXPECT_EQ(rcols[i], "1") << head << "\n" << row;
    if (hcols[i] == "crashed") EXPECT_EQ(rcols[i], "0") << head << "\n" << row;
  }
  EXPECT_NE(head.find(" failed "), std::string::npos) << head;
  EXPECT_NE(out.find("1 without an outcome (1 failed, 0 crashed)"), std::string::npos) << out;
  EXPECT_NE(out.find("1 failed: exited without a result"), std::string::npos) << out;
}

// `sweep --help` names every field of the spec's schema that is an axis, and the paths rule.
TEST(SweepPaths, HelpNamesEveryAxisAndThePathRule) {
  std::string out;
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' sweep --help", &out), 0) << out;
  const json schema = json::parse(
      testing::read_file((testing::source_dir() / "schemas/sweep.schema.json").string()));
  int axes = 0;
  for (const auto& [key, value] : schema["properties"].items()) {
    if (key == "jobs" || key == "base_port" || key == "slurm") continue;  // options, not axes
    EXPECT_NE(out.find(key), std::string::npos) << "sweep --help does not name " << key;
    ++axes;
  }
  EXPECT_GE(axes, 11);
  EXPECT_NE(out.find("relative to the spec file"), std::string::npos) << out;
  EXPECT_NE(out.find("relative to the current directory"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
