#include "agents/allocators/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace garcia::alloc {

namespace {

bool valid_name(const char* s) {
  if (s == nullptr || *s == '\0') return false;
  for (; *s; ++s) {
    const char c = *s;
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

PluginLibrary::PluginLibrary(const std::string& path) : path_(path) {
  // Without a '/', dlopen would search the library path instead of the current directory.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  dlerror();
  handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* e = dlerror();
    throw std::runtime_error("cannot load allocator plugin '" + path +
                             "': " + (e ? e : "unknown error") +
                             " (expected a shared library built as in docs/allocators.md)");
  }
  void* sym = dlsym(handle_, GARCIA_ALLOC_PLUGIN_ENTRY);
  auto entry = reinterpret_cast<garcia_alloc_plugin_entry_fn>(sym);
  std::string problem;
  if (entry == nullptr) {
    problem = std::string("it does not export the C function ") + GARCIA_ALLOC_PLUGIN_ENTRY +
              "() (declare it extern \"C\")";
  } else {
    plugin_ = entry();
    if (plugin_ == nullptr) {
      problem = std::string(GARCIA_ALLOC_PLUGIN_ENTRY) + "() returned NULL";
    } else if (plugin_->abi_version != GARCIA_ALLOC_PLUGIN_ABI) {
      problem = "it was built for plugin ABI " + std::to_string(plugin_->abi_version) +
                ", this program speaks ABI " + std::to_string(GARCIA_ALLOC_PLUGIN_ABI) +
                " (rebuild it against this plugin_api.h)";
    } else if (!valid_name(plugin_->name)) {
      problem = "its name must be non-empty letters, digits, '-' or '_'";
    } else if (plugin_->solve == nullptr) {
      problem = "its solve function is NULL";
    }
  }
  if (!problem.empty()) {
    dlclose(handle_);
    handle_ = nullptr;
    throw std::runtime_error("allocator plugin '" + path + "' is not usable: " + problem);
  }
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

std::string PluginLibrary::description() const {
  return plugin_->description ? plugin_->description : "";
}

Assignment PluginLibrary::solve(const CostMatrix& costs, const Params& params) const {
  std::vector<const char*> keys, values;
  for (const auto& [k, v] : params) {
    keys.push_back(k.c_str());
    values.push_back(v.c_str());
  }
  // The plugin gets exactly rows entries to write; sentinels show entries it left unwritten,
  // and guard entries after them show a write past the end (caught here, not as heap damage).
  constexpr int kUnwritten = std::numeric_limits<int>::min();
  constexpr int kGuard = std::numeric_limits<int>::min() + 1;
  constexpr std::size_t kGuards = 16;
  const auto rows = static_cast<std::size_t>(costs.rows());
  std::vector<int> out(rows + kGuards, kGuard);
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(rows), kUnwritten);
  char err[512] = {0};
  const int rc =
      plugin_->solve(costs.data().data(), costs.rows(), costs.cols(), keys.data(), values.data(),
                     static_cast<int>(keys.size()), out.data(), err, sizeof err);
  err[sizeof err - 1] = '\0';
  const std::string who = "allocator plugin " + name() + " (" + path_ + ")";
  if (rc != 0) throw std::runtime_error(who + " failed: " + (err[0] ? err : "no message"));
  for (std::size_t g = rows; g < out.size(); ++g)
    if (out[g] != kGuard)
      throw std::runtime_error(who + " wrote past the " + std::to_string(rows) +
                               " assignment entries it was given (one per robot)");
  out.resize(rows);
  const std::string problem = output_problem(out, costs.cols());
  if (!problem.empty()) throw std::runtime_error(who + " " + problem);
  return out;
}

std::string output_problem(const std::vector<int>& assignment, int cols) {
  constexpr int kUnwritten = std::numeric_limits<int>::min();
  for (std::size_t i = 0; i < assignment.size(); ++i) {
    if (assignment[i] == kUnwritten)
      return "left robot " + std::to_string(i) + "'s assignment entry unwritten";
    if (assignment[i] < -1 || assignment[i] >= cols)
      return "gave robot " + std::to_string(i) + " target " + std::to_string(assignment[i]) +
             ", outside -1.." + std::to_string(cols - 1);
  }
  return "";
}

}  // namespace garcia::alloc
