// The documentation against what it documents: scenarios/README.md names every shipped
// scenario and spec; docs/allocators.md gives the plugin ABI versions the headers define;
// docs/sweeps.md names every field of the sweep schema, and each of its example specs parses
// and expands (every axis value known). No network.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "alloc/plugin_api.h"
#include "alloc/round_plugin_api.h"
#include "episode/catalog.h"
#include "episode/sweep_spec.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string doc(const std::string& relative) {
  return testing::read_file((testing::source_dir() / relative).string());
}

TEST(DocsConsistency, TheScenariosReadmeNamesEveryShippedFile) {
  const std::string readme = doc("scenarios/README.md");
  int files = 0;
  for (const auto& e : fs::directory_iterator(testing::source_dir() / "scenarios")) {
    if (e.path().extension() != ".json") continue;
    ++files;
    EXPECT_NE(readme.find("`" + e.path().filename().string() + "`"), std::string::npos)
        << "scenarios/README.md does not list " << e.path().filename();
  }
  EXPECT_GE(files, 10);
}

// "### Centralized (`plugin_api.h`, ABI version N)" and the table's "(N)" for both headers.
TEST(DocsConsistency, TheAllocatorDocsGiveTheHeadersAbiVersions) {
  const std::string text = doc("docs/allocators.md");
  const std::string central = std::to_string(GARCIA_ALLOC_PLUGIN_ABI);
  const std::string round = std::to_string(GARCIA_ROUND_PLUGIN_ABI);
  EXPECT_NE(text.find("### Centralized (`plugin_api.h`, ABI version " + central + ")"),
            std::string::npos);
  EXPECT_NE(text.find("### Distributed (`round_plugin_api.h`, ABI version " + round + ")"),
            std::string::npos);
  EXPECT_NE(text.find("`GARCIA_ALLOC_PLUGIN_ABI` (" + central + ")"), std::string::npos);
  EXPECT_NE(text.find("`GARCIA_ROUND_PLUGIN_ABI` (" + round + ")"), std::string::npos);
  // Every "ABI <n>" the page names is one of the two versions (not a kind's nickname).
  const std::regex abi("ABI (version )?([0-9]+)");
  for (std::sregex_iterator it(text.begin(), text.end(), abi), end; it != end; ++it) {
    const std::string n = (*it)[2].str();
    EXPECT_TRUE(n == central || n == round) << "docs/allocators.md: " << (*it)[0];
  }
}

TEST(DocsConsistency, TheSweepDocsNameEveryFieldAndTheirExamplesRun) {
  const std::string text = doc("docs/sweeps.md");
  const json schema = json::parse(doc("schemas/sweep.schema.json"));
  for (const auto& [key, value] : schema["properties"].items()) {
    EXPECT_NE(text.find("`" + key + "`"), std::string::npos) << "docs/sweeps.md lacks " << key;
  }
  const Catalog catalog = builtin_catalog(default_models_dir());
  const std::regex block("```json\\n([\\s\\S]*?)```");
  int examples = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), block), end; it != end; ++it) {
    const json j = json::parse((*it)[1].str());
    SCOPED_TRACE(j.dump());
    // The examples' spec lives in scenarios/ (their base is a file there).
    SweepSpec spec;
    ASSERT_NO_THROW(spec = parse_sweep_spec(j, (testing::source_dir() / "scenarios").string()));
    ++examples;
    if (!spec.allocator_plugins.empty()) continue;  // names a library a user builds
    std::vector<SweepEpisode> eps;
    ASSERT_NO_THROW(eps = expand_sweep(spec, catalog));
    EXPECT_GE(eps.size(), 6u);
  }
  EXPECT_GE(examples, 4);
}

}  // namespace
}  // namespace garcia::episode
