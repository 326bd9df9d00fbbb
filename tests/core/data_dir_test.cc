// Where the data is found (src/core/data_dir.*), seen from a test program: it runs inside its
// own build tree, so without $GARCIA_MODELS_DIR it reads the source tree the build tree's
// marker names; $GARCIA_MODELS_DIR comes first; a marker naming another build tree (a copied
// build tree) is not followed. The installed case is tests/install/.
#include "core/data_dir.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <stdexcept>
#include <string>

namespace garcia {
namespace {

namespace fs = std::filesystem;

// Sets or unsets GARCIA_MODELS_DIR for one scope.
class ModelsEnv {
 public:
  explicit ModelsEnv(const char* value) {
    if (const char* old = std::getenv("GARCIA_MODELS_DIR")) {
      old_ = old;
      had_ = true;
    }
    set(value);
  }
  ~ModelsEnv() { set(had_ ? old_.c_str() : nullptr); }

 private:
  static void set(const char* value) {
    if (value)
      ::setenv("GARCIA_MODELS_DIR", value, 1);
    else
      ::unsetenv("GARCIA_MODELS_DIR");
  }
  std::string old_;
  bool had_ = false;
};

TEST(DataDir, ATestProgramReadsTheSourceTreeOfItsBuildTree) {
  ModelsEnv env(nullptr);
  const DataLocation d = find_data();
  EXPECT_EQ(d.how, "build tree") << d.looked;
  EXPECT_TRUE(fs::equivalent(d.models, GARCIA_MODELS_DIR)) << d.models;
  EXPECT_TRUE(fs::equivalent(d.root, fs::path(GARCIA_MODELS_DIR).parent_path()));
  EXPECT_TRUE(fs::exists(data_file("scripts/arena_report.py")));
  EXPECT_EQ(models_dir_or_throw(), d.models);
  const std::string v = version_text();
  EXPECT_EQ(v.rfind(std::string("garcia-arena ") + garcia_version() + "\ndata: ", 0), 0u) << v;
  EXPECT_NE(v.find("(build tree)\nmodels: "), std::string::npos) << v;
}

TEST(DataDir, GarciaModelsDirComesBeforeTheBuildTree) {
  ModelsEnv env("/some/models");
  const DataLocation d = find_data();
  EXPECT_EQ(d.how, "GARCIA_MODELS_DIR");
  EXPECT_EQ(d.models, "/some/models");
  EXPECT_EQ(d.root, "");
  EXPECT_EQ(data_file("scripts/arena_report.py"), "");
  EXPECT_NE(version_text().find("models: /some/models (GARCIA_MODELS_DIR)"), std::string::npos);
}

TEST(DataDir, TheMarkerSaysWhichBuildTreeItBelongsTo) {
  // The marker at the top of this build tree names this build tree and the source tree.
  const fs::path build = GARCIA_BINARY_DIR;
  std::ifstream in(build / "garcia-arena-build-tree.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\nbuild=" + build.string() + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nsource=" + fs::path(GARCIA_MODELS_DIR).parent_path().string() + "\n"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace garcia
