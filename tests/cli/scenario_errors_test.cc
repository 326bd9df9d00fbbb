// What `arena run` says about a scenario it cannot use, through the binary
// (src/episode/records_json.cc, unknown_fields.cc, episode.cc): an unreadable file names the
// system's reason, a directory says it is one, a misspelled field is named as unknown (with the
// field it is closest to) for every object of a scenario, and a run without a decision prints
// no chosen cost. Ports 33200-33299.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

json good() {
  return json::parse(R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}],
                         "targets": [{"row": 5, "col": 1}, {"row": 6, "col": 4}],
                         "time_limit_s": 60, "outputs": {"image": false}})");
}

// `arena run FILE` with its output; returns the exit status.
int run_file(const std::string& file, std::string* out, const std::string& prefix = "") {
  return testing::run_command(prefix + "'" + arena_binary() + "' run '" + file + "' --quiet", out);
}

TEST(ScenarioErrors, AnUnreadableFileSaysWhy) {
  TempDir tmp("scenario-unreadable");
  const std::string file = tmp.file("locked.json");
  std::ofstream(file) << good().dump();
  ASSERT_EQ(::chmod(file.c_str(), 0), 0);
  // Root reads any file: run the binary as nobody then (every directory on the way to it and
  // the build is searchable by others; the file itself is mode 000).
  const std::string as = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  ASSERT_EQ(::chmod(tmp.str().c_str(), 0755), 0);
  std::string out;
  EXPECT_EQ(run_file(file, &out, as), 1) << out;
  EXPECT_NE(out.find("scenario: cannot open '" + file + "': Permission denied"), std::string::npos)
      << out;
  // And a missing one names its reason too.
  EXPECT_EQ(run_file(tmp.file("missing.json"), &out), 1) << out;
  EXPECT_NE(out.find("cannot open '" + tmp.file("missing.json") + "': No such file or directory"),
            std::string::npos)
      << out;
}

TEST(ScenarioErrors, ADirectorySaysItIsOne) {
  TempDir tmp("scenario-dir");
  std::string out;
  EXPECT_EQ(run_file(tmp.str(), &out), 1) << out;
  EXPECT_NE(out.find("scenario: '" + tmp.str() + "' is a directory; give a JSON file"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("basic_filebuf"), std::string::npos) << out;
  // The same for a sweep spec.
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' sweep '" + tmp.str() + "'", &out), 1) << out;
  EXPECT_NE(out.find("sweep spec: '" + tmp.str() + "' is a directory"), std::string::npos) << out;
}

// A misspelled field in each kind of object is named as unknown, with the known one it is
// closest to, even where the field it misspells is required ("col" below).
TEST(ScenarioErrors, AMisspelledFieldIsNamedInEveryObject) {
  TempDir tmp("scenario-typo");
  struct Case {
    const char* pointer;  // where the typo goes (a JSON pointer to a new key)
    json value;
    const char* expect;   // the start of the message after "scenario: "
  };
  const Case cases[] = {
      {"/targets/1/colum", 4, "targets[1].colum: unknown field (did you mean 'col'?"},
      {"/robots/0/facign", "N", "robots[0].facign: unknown field (did you mean 'facing'?"},
      {"/time_limt_s", 30, "time_limt_s: unknown field (did you mean 'time_limit_s'?"},
      {"/allocator", json{{"nmae", "greedy"}}, "allocator.nmae: unknown field (did you mean 'name'?"},
      {"/clock", json{{"mod", "lockstep"}}, "clock.mod: unknown field (did you mean 'mode'?"},
      {"/network", json{{"udp_prot", 33210}}, "network.udp_prot: unknown field (did you mean 'udp_port'?"},
      {"/outputs/imag", true, "outputs.imag: unknown field (did you mean 'image'?"},
      {"/physics", json{{"tile", "auto"}}, "physics.tile: unknown field (did you mean 'tiles'?"},
      {"/mission", json{{"replna", "on-idle"}}, "mission.replna: unknown field (did you mean 'replan'?"},
      {"/events", json::array({{{"at", 1}, {"kind", "fail"}, {"robot", 0}}}),
       "events[0].at: unknown field (did you mean 'at_s'?"},
      {"/colour", "red", "colour: unknown field (allowed here: name, arena, robots"},
  };
  for (const Case& c : cases) {
    json j = good();
    if (std::string(c.pointer) == "/targets/1/colum") j["targets"][1].erase("col");
    j[json::json_pointer(c.pointer)] = c.value;
    const std::string file = tmp.file("typo.json");
    std::ofstream(file) << j.dump(2);
    std::string out;
    EXPECT_EQ(run_file(file, &out), 1) << out;
    EXPECT_NE(out.find(std::string("scenario: ") + c.expect), std::string::npos)
        << c.pointer << ": " << out;
    EXPECT_EQ(out.find("missing field"), std::string::npos) << c.pointer << ": " << out;
  }
}

// A run where no robot decides (a plugin that answers out of range) has no chosen cost: the
// summary says n/a instead of "cost 0.00 m (optimal 6.54 m)".
TEST(ScenarioErrors, ANoDecisionSummaryPrintsNoCost) {
  TempDir tmp("scenario-no-decision");
  std::string out;
  const int rc = testing::run_command(
      "cd '" + tmp.str() + "' && '" + arena_binary() + "' --log-level warn run --quiet --no-image " +
          "--allocator-plugin '" + GARCIA_BAD_OUT_OF_RANGE_PLUGIN +
          "' --udp-port 33250 --tcp-port 33251 --time-limit 60",
      &out);
  EXPECT_EQ(rc, 6) << out;
  EXPECT_NE(out.find("no_decision: "), std::string::npos) << out;
  EXPECT_NE(out.find("cost n/a (no decision) (optimal "), std::string::npos) << out;
  EXPECT_EQ(out.find("cost 0.00 m"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
