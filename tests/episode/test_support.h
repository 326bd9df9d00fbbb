// Shared helpers of the episode tests: a MuJoCo warning recorder, temporary directories,
// schema validation through tests/episode/validate_json.py, and running the arena binary.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "episode/catalog.h"
#include "episode/scenario_json.h"

namespace garcia::episode::testing {

inline std::atomic<int> g_mujoco_warnings{0};  // MuJoCo warnings seen by this test program

// Installs a mju_user_warning handler that records every warning; tests assert none came.
inline void install_warning_recorder() {
  mju_user_warning = [](const char* msg) {
    ++g_mujoco_warnings;
    std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
  };
}

// A catalog without the models directory: the thesis map (10 x 8 of 0.5 m), the two planners
// and the given allocator names.
inline Catalog small_catalog(std::vector<std::string> allocators) {
  Catalog c;
  c.arenas.push_back({"thesis-10x8", maps::GridSpec{}});
  c.allocators = std::move(allocators);
  c.planners = {"thesis-grid", "direct"};
  return c;
}

// A fixture that fails the test when MuJoCo warned while it ran.
class NoMujocoWarnings : public ::testing::Test {
 protected:
  void SetUp() override {
    install_warning_recorder();
    warnings_before_ = g_mujoco_warnings.load();
  }
  void TearDown() override {
    EXPECT_EQ(g_mujoco_warnings.load(), warnings_before_) << "MuJoCo warned";
  }
  int warnings_before_ = 0;  // warnings seen before the test
};

// A fresh directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("garcia-episode-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string str() const { return path_.string(); }                             // the directory
  std::string file(const std::string& n) const { return (path_ / n).string(); }  // a file in it

 private:
  std::filesystem::path path_;  // the directory
};

// The project's source directory (GARCIA_MODELS_DIR is <source>/models).
inline std::filesystem::path source_dir() {
  return std::filesystem::path(GARCIA_MODELS_DIR).parent_path();
}

// Runs `command` through the shell; returns its exit status and fills `output` (stdout+stderr).
inline int run_command(const std::string& command, std::string* output) {
  const std::string full = command + " 2>&1";
  FILE* p = ::popen(full.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  std::string out;
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  if (output != nullptr) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#ifdef GARCIA_BINARY_DIR
// The arena binary of this build (the tests that run it define GARCIA_BINARY_DIR).
inline std::string arena_binary() { return std::string(GARCIA_BINARY_DIR) + "/arena"; }
#endif

// Validates a JSON file against schemas/<schema> with python3-jsonschema; "" when valid, else
// the validator's output.
inline std::string schema_errors(const std::string& schema, const std::string& document) {
  const auto src = source_dir();
  std::string out;
  const int rc =
      run_command("python3 '" + (src / "tests/episode/validate_json.py").string() + "' '" +
                      (src / "schemas").string() + "' '" + schema + "' '" + document + "'",
                  &out);
  return rc == 0 ? std::string() : ("exit " + std::to_string(rc) + ": " + out);
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A shipped scenario (scenarios/NAME) on ports udp, udp + 1, writing into `dir`, no image.
inline Scenario shipped_scenario(const std::string& name, int udp, const std::string& dir) {
  Scenario s = load_scenario_file((source_dir() / "scenarios" / name).string());
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  s.outputs.image = false;
  return s;
}

}  // namespace garcia::episode::testing
