// An open allocator plugin library (dlopen), checked against plugin_api.h. Closed (dlclose) by
// the destructor; keep it alive (shared_ptr) while anything made from it is in use.
#pragma once

#include <string>

#include "agents/allocators/allocator.h"
#include "agents/allocators/plugin_api.h"

namespace garcia::alloc {

class PluginLibrary {
 public:
  // Opens `path`, finds GARCIA_ALLOC_PLUGIN_ENTRY and checks the descriptor. Throws
  // std::runtime_error saying what is wrong (cannot open, no entry point, ABI mismatch,
  // missing name or solve function, bad name).
  explicit PluginLibrary(const std::string& path);
  ~PluginLibrary();  // dlclose
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }   // as given
  std::string name() const { return plugin_->name; }  // the plugin's registry name
  std::string description() const;                    // "" if the plugin gave none
  // Calls the plugin's solve(); throws std::runtime_error with the plugin's message on
  // failure, or if it returns an out-of-range target.
  Assignment solve(const CostMatrix& costs, const Params& params) const;

 private:
  std::string path_;                             // the file
  void* handle_ = nullptr;                       // from dlopen
  const garcia_alloc_plugin* plugin_ = nullptr;  // its descriptor
};

}  // namespace garcia::alloc
