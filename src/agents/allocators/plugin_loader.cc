#include "agents/allocators/plugin_loader.h"

#include <dlfcn.h>

#include <cstring>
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
  std::vector<int> out(static_cast<std::size_t>(costs.rows()), -2);
  char err[512] = {0};
  const int rc =
      plugin_->solve(costs.data().data(), costs.rows(), costs.cols(), keys.data(), values.data(),
                     static_cast<int>(keys.size()), out.data(), err, sizeof err);
  err[sizeof err - 1] = '\0';
  if (rc != 0)
    throw std::runtime_error("allocator plugin " + name() +
                             " failed: " + (err[0] ? err : "no message"));
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] < -1 || out[i] >= costs.cols())
      throw std::runtime_error("allocator plugin " + name() + " gave robot " + std::to_string(i) +
                               " target " + std::to_string(out[i]) + ", outside -1.." +
                               std::to_string(costs.cols() - 1));
  return out;
}

}  // namespace garcia::alloc
