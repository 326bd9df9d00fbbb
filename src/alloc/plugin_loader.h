// An allocator plugin library (plugin_api.h: centralized solve; round_plugin_api.h:
// distributed rounds; each entry point versioned on its own; a library may export either or both). Its code never runs in
// this process: the library is loaded and checked in a worker process (plugin_process.h), and
// every allocator made from it runs its calls in a worker of its own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "alloc/allocator.h"

namespace garcia::alloc {

class PluginProcess;  // a worker (plugin_process.h)

// What a library exports, as checked in a worker.
struct PluginDescription {
  std::string name;                      // registry name (both entries share it)
  std::string description;               // "" if the plugin gave none
  bool solver = false;                   // exports a usable centralized descriptor
  bool round = false;                    // exports a usable round descriptor
  WireFormat wire = WireFormat::kXPref;  // round plugin: how its vectors travel
};

// Starts a worker, has it load `path` and checks both descriptors. Throws std::runtime_error
// saying what is wrong (cannot open, no entry point, ABI mismatch, NULL descriptor, missing
// name or function, unknown wire format, two names, a crash or hang while loading).
std::unique_ptr<PluginProcess> open_plugin(const std::string& path, double timeout_s,
                                           PluginDescription* out);

class PluginLibrary {
 public:
  explicit PluginLibrary(const std::string& path);  // open_plugin(), then the worker exits

  const std::string& path() const { return path_; }  // as given
  const PluginDescription& description() const { return desc_; }
  const std::string& name() const { return desc_.name; }
  std::string who() const { return "allocator plugin '" + desc_.name + "' (" + path_ + ")"; }
  // A centralized solver: the centralized solve(), or (round only) every robot's instance run through
  // run_rounds(). Bad parameters are reported by the first solve().
  std::unique_ptr<Allocator> make_solver(const Params& params) const;
  // One robot's round instance; throws std::invalid_argument for a centralized-only library, bad
  // host parameters, or when the plugin's create() refuses the parameters.
  std::unique_ptr<DistributedAllocator> make_round(const Params& params) const;

 private:
  std::string path_;        // the file
  PluginDescription desc_;  // what it exports
};

// Host parameters, not passed to the plugin: plugin_timeout_s=<seconds> (each call's wall-clock
// limit, default kDefaultPluginTimeoutS). Removes them from *params and returns the limit;
// throws std::invalid_argument for a value that is not a number in (0, 86400].
double take_host_params(Params* params);

// Why a plugin's assignment is unusable ("" when it is not): an entry left unwritten or a
// target outside -1..cols-1. Duplicates are not a problem here.
std::string output_problem(const std::vector<int>& assignment, int cols);

}  // namespace garcia::alloc
