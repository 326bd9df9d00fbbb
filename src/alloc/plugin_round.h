// One robot's instance of a round (distributed) plugin (round_plugin_api.h), a DistributedAllocator
// like the built-in auction or coupled selection. Its plugin instance lives in a worker process
// of its own, created (with the parameters) by the constructor. Every output is checked:
// vector length, NaN/inf, BID targets, assignment entries, own target, host pointers. A crash,
// hang or bad output throws std::runtime_error naming the plugin and the problem.
#pragma once

#include <memory>
#include <string>

#include "alloc/allocator.h"

namespace garcia::alloc {

class PluginProcess;  // plugin_process.h

class PluginRoundRobot : public DistributedAllocator {
 public:
  // Starts the worker and calls create() with `params`. Throws std::invalid_argument when
  // create() refuses them (with the plugin's message), std::runtime_error on a crash or hang.
  PluginRoundRobot(const std::string& path, std::string who, const Params& params,
                   double timeout_s);
  ~PluginRoundRobot() override;  // the worker calls destroy() and exits
  WireFormat wire() const override { return wire_; }
  // Throws std::invalid_argument for self_row outside [0, robots) or non-finite costs.
  std::vector<double> begin(int robots, int self_row, std::span<const double> own_costs) override;
  // Throws std::invalid_argument unless `received` holds one vector of the wire format's
  // length per robot (before calling the plugin).
  Step advance(int round, const std::vector<std::vector<double>>& received) override;

 private:
  // Checks a vector the plugin wrote (len entries claimed, buffer with guards); returns it.
  std::vector<double> checked_vector(const std::vector<double>& buf, int len, const char* fn) const;
  [[noreturn]] void refuse(const std::string& problem, const char* fn) const;

  std::string who_;                          // for messages
  WireFormat wire_ = WireFormat::kXPref;     // the plugin's
  std::unique_ptr<PluginProcess> proc_;      // the worker holding the instance
  int robots_ = 0, self_ = 0, targets_ = 0;  // from begin()
  int len_ = 0;                              // vector length: targets (XPREF) or 2 (BID)
  bool begun_ = false;                       // begin() succeeded
};

}  // namespace garcia::alloc
