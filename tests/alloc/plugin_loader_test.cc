#include "alloc/plugin_loader.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "alloc/registry.h"

namespace garcia::alloc {
namespace {

std::string message_of(const std::string& path) {
  try {
    PluginLibrary lib(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool still_loaded(const char* path) {
  void* h = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  if (h == nullptr) return false;
  dlclose(h);
  return true;
}

// The plugin's code runs in worker processes only: this process never maps the library.
TEST(Plugin, ExampleLoadsAllocatesAndUnloadsWithoutEverEnteringThisProcess) {
  ASSERT_FALSE(still_loaded(GARCIA_EXAMPLE_PLUGIN));
  {
    AllocatorRegistry reg;
    EXPECT_EQ(reg.load_plugin(GARCIA_EXAMPLE_PLUGIN), "nearest-first");
    ASSERT_NE(reg.find("nearest-first"), nullptr);
    EXPECT_EQ(reg.find("nearest-first")->source, GARCIA_EXAMPLE_PLUGIN);
    EXPECT_FALSE(reg.find("nearest-first")->distributed);
    EXPECT_THROW(reg.make_distributed("nearest-first"), std::invalid_argument);
    const CostMatrix c = CostMatrix::from_rows({{1, 2, 3}, {1, 5, 6}, {9, 9, 0}});
    auto alloc = reg.make("nearest-first");
    EXPECT_EQ(alloc->solve(c).assignment, (Assignment{0, 1, 2}));
    auto rev = reg.make("nearest-first", {{"reverse", "1"}});
    EXPECT_EQ(rev->solve(c).assignment, (Assignment{1, 0, 2}));
    auto bad = reg.make("nearest-first", {{"colour", "red"}});
    try {
      bad->solve(c);
      FAIL() << "expected the plugin's error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("unknown parameter colour=red"), std::string::npos);
    }
    EXPECT_THROW(reg.load_plugin(GARCIA_EXAMPLE_PLUGIN), std::runtime_error);  // name clash
    EXPECT_TRUE(reg.unload_plugin("nearest-first"));
    EXPECT_EQ(reg.find("nearest-first"), nullptr);
    EXPECT_EQ(alloc->solve(c).assignment, (Assignment{0, 1, 2}));  // its worker lives on
    alloc.reset();
    rev.reset();
    bad.reset();
    EXPECT_FALSE(still_loaded(GARCIA_EXAMPLE_PLUGIN));
    EXPECT_FALSE(reg.unload_plugin("nearest-first"));
  }
}

TEST(Plugin, BadLibrariesAreRefusedClearly) {
  EXPECT_NE(message_of(GARCIA_WRONG_ABI_PLUGIN).find("built for plugin ABI 2"), std::string::npos);
  EXPECT_NE(message_of(GARCIA_NO_ENTRY_PLUGIN).find("does not export"), std::string::npos);
  EXPECT_NE(message_of("no/such/plugin.so").find("cannot load allocator plugin"),
            std::string::npos);
  const std::string junk = std::string(GARCIA_BINARY_DIR) + "/alloc_junk_plugin.so";
  std::ofstream(junk) << "not an ELF file";
  EXPECT_NE(message_of(junk).find("cannot load allocator plugin"), std::string::npos);
}

}  // namespace
}  // namespace garcia::alloc
