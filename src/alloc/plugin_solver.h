// A centralized allocator from a centralized plugin (plugin_api.h): each solve() runs the plugin's
// solve() in this solver's own worker process (started at the first solve) and checks what it
// wrote. A crash, hang or bad output throws std::runtime_error naming the plugin.
#pragma once

#include <memory>
#include <string>

#include "alloc/allocator.h"

namespace garcia::alloc {

class PluginProcess;  // plugin_process.h

class PluginSolver : public Allocator {
 public:
  // `who` names the plugin in messages; `params` go to the plugin as given.
  PluginSolver(std::string path, std::string who, Params params, double timeout_s);
  ~PluginSolver() override;
  // Throws std::runtime_error when solve() returns non-zero (with its message), crashes,
  // hangs past the limit, leaves an entry unwritten, writes past its rows entries, or gives a
  // target outside -1..cols-1. Two robots on one target pass (the caller judges validity).
  Solution solve(const CostMatrix& costs) override;

 private:
  std::string path_, who_;               // the library, its name for messages
  Params params_;                        // for the plugin
  double timeout_s_;                     // per call
  std::unique_ptr<PluginProcess> proc_;  // started by the first solve()
};

}  // namespace garcia::alloc
