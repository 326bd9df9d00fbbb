// An open allocator plugin library (dlopen), checked against plugin_api.h. Closed (dlclose) by
// the destructor; keep it alive (shared_ptr) while anything made from it is in use.
#pragma once

#include <string>
#include <vector>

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
  // Calls the plugin's solve() and checks what it wrote. Throws std::runtime_error naming the
  // plugin (name and path) when solve() returns non-zero (with its message), leaves an entry
  // unwritten, writes past its rows entries, or gives a target outside -1..cols-1. Two robots
  // on one target is passed through (validity is the caller's to judge, as for built-ins).
  Assignment solve(const CostMatrix& costs, const Params& params) const;

 private:
  std::string path_;                             // the file
  void* handle_ = nullptr;                       // from dlopen
  const garcia_alloc_plugin* plugin_ = nullptr;  // its descriptor
};

// Why a plugin's output is unusable ("" when it is not): an entry left at INT_MIN (unwritten)
// or a target outside -1..cols-1. Duplicates are not a problem here.
std::string output_problem(const std::vector<int>& assignment, int cols);

}  // namespace garcia::alloc
