#include "core/data_dir.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

// Set by src/core/CMakeLists.txt: relative paths of the install layout and the marker's name.
#ifndef GARCIA_VERSION
#define GARCIA_VERSION "unknown"
#endif
#ifndef GARCIA_BIN_TO_DATA
#define GARCIA_BIN_TO_DATA "../share/garcia-arena"
#endif
#ifndef GARCIA_MODULE_TO_DATA
#define GARCIA_MODULE_TO_DATA "../../../../share/garcia-arena"
#endif
#ifndef GARCIA_BUILD_MARKER
#define GARCIA_BUILD_MARKER "garcia-arena-build-tree.txt"
#endif

namespace garcia {
namespace {

namespace fs = std::filesystem;

// A data root is usable when its models directory holds the robot model.
bool has_models(const fs::path& models) {
  std::error_code ec;
  return fs::is_regular_file(models / "garcia.xml", ec);
}

// The running program (/proc/self/exe), "" if unreadable.
fs::path program_path() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? fs::path(std::string(buf, static_cast<std::size_t>(n))) : fs::path();
}

// The shared object holding this code when it is not the program (the Python module), else "".
fs::path library_path(const fs::path& program) {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&has_models), &info) == 0 || info.dli_fname == nullptr)
    return {};
  std::error_code ec;
  const fs::path lib = fs::weakly_canonical(info.dli_fname, ec);
  if (ec || !lib.is_absolute() || lib == program) return {};
  return lib;
}

// The source tree named by the marker of the build tree holding `dir`, if `dir` is inside the
// build tree the marker describes (a copied build tree does not count).
fs::path build_tree_source(fs::path dir, std::string* looked) {
  std::error_code ec;
  for (; !dir.empty(); dir = dir.parent_path()) {
    const fs::path marker = dir / GARCIA_BUILD_MARKER;
    if (fs::is_regular_file(marker, ec)) {
      std::ifstream in(marker);
      std::string line, build, source;
      while (std::getline(in, line)) {
        if (line.rfind("build=", 0) == 0) build = line.substr(6);
        if (line.rfind("source=", 0) == 0) source = line.substr(7);
      }
      if (!build.empty() && fs::equivalent(build, dir, ec) && !source.empty()) return source;
      *looked += ", " + marker.string() + " (of another build tree: " + build + ")";
      return {};
    }
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace

DataLocation find_data() {
  DataLocation d;
  // The file holding this code: the Python module when loaded into an interpreter (whose own
  // location says nothing), else the program itself.
  const fs::path program = program_path();
  const fs::path library = library_path(program);
  const fs::path object = library.empty() ? program : library;
  const char* rel = library.empty() ? GARCIA_BIN_TO_DATA : GARCIA_MODULE_TO_DATA;
  std::error_code ec;
  // 1. Installed beside it.
  if (!object.empty()) {
    const fs::path root = (object.parent_path() / rel).lexically_normal();
    d.looked = (root / "models").string();
    if (has_models(root / "models")) {
      d.root = fs::weakly_canonical(root, ec).string();
      d.models = d.root + "/models";
      d.how = "installed";
      return d;
    }
  }
  // 2. The user's models directory.
  if (const char* env = std::getenv("GARCIA_MODELS_DIR"); env != nullptr && *env != '\0') {
    d.models = env;
    d.how = "GARCIA_MODELS_DIR";
    return d;
  }
  d.looked += std::string(d.looked.empty() ? "" : ", ") + "$GARCIA_MODELS_DIR (unset)";
  // 3. The source tree of the build tree it runs in.
  if (!object.empty()) {
    const fs::path source = build_tree_source(object.parent_path(), &d.looked);
    if (!source.empty() && has_models(source / "models")) {
      d.root = source.string();
      d.models = (source / "models").string();
      d.how = "build tree";
    }
  }
  return d;
}

std::string models_dir_or_throw() {
  const DataLocation d = find_data();
  if (!d.models.empty()) return d.models;
  throw std::runtime_error(
      "garcia-arena's data (the robot model garcia.xml and the arenas) was not found; looked in " +
      d.looked +
      ". Install garcia-arena (cmake --install, or the .deb) so that share/garcia-arena sits "
      "beside bin/, or set GARCIA_MODELS_DIR to a models directory");
}

std::string data_file(const std::string& relative) {
  const DataLocation d = find_data();
  return d.root.empty() ? std::string() : d.root + "/" + relative;
}

const char* garcia_version() { return GARCIA_VERSION; }

std::string version_text() {
  const DataLocation d = find_data();
  std::string s = std::string("garcia-arena ") + GARCIA_VERSION + "\n";
  if (d.models.empty()) return s + "data: none found (looked in " + d.looked + ")";
  if (!d.root.empty()) s += "data: " + d.root + " (" + d.how + ")\n";
  return s + "models: " + d.models + (d.root.empty() ? " (" + d.how + ")" : "");
}

}  // namespace garcia
