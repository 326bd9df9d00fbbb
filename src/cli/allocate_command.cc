// `arena allocate`: runs one allocator on a cost matrix from a CSV file, without physics or
// sockets, and prints the result as one JSON object. Distributed allocators are played by the
// in-process round runner (every robot's instance, vectors rounded as on the wire).
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/allocators/allocate_once.h"
#include "agents/allocators/cost_csv.h"
#include "agents/allocators/params.h"
#include "agents/allocators/registry.h"
#include "cli/commands.h"

namespace garcia::cli {
namespace {

struct AllocateOptions {
  std::string allocator;             // registry name
  std::string costs;                 // CSV file
  std::uint64_t seed = 1;            // tie-break RNG seed
  bool no_tiebreak = false;          // use the costs as given
  std::vector<std::string> plugins;  // shared libraries to load first
  std::vector<std::string> params;   // key=value
  bool list = false;                 // print the allocators instead
};

void run_allocate(const AllocateOptions& o) {
  alloc::AllocatorRegistry reg;
  for (const std::string& p : o.plugins) {
    try {
      reg.load_plugin(p);
    } catch (const std::runtime_error& e) {
      throw CommandError(2, e.what());
    }
  }
  if (o.list) {
    for (const alloc::AllocatorInfo& i : reg.list())
      std::printf("%-26s %s [%s%s]\n", i.name.c_str(), i.description.c_str(),
                  alloc::kind_of(i).c_str(),
                  i.source == "built-in" ? "" : ("; " + i.source).c_str());
    return;
  }
  if (o.allocator.empty() || o.costs.empty())
    throw CommandError(2, "--allocator and --costs are required (see --list for the names)");
  alloc::AllocateRequest request;
  request.allocator = o.allocator;
  if (o.no_tiebreak)
    request.tiebreak_seed.reset();
  else
    request.tiebreak_seed = o.seed;
  try {
    for (const std::string& kv : o.params) alloc::parse_param_assignment(kv, request.params);
    request.costs = alloc::read_cost_csv(o.costs);
  } catch (const std::invalid_argument& e) {
    throw CommandError(2, e.what());
  } catch (const std::runtime_error& e) {
    throw CommandError(2, e.what());
  }
  nlohmann::ordered_json j;
  try {
    j = alloc::allocate_once(reg, request);
  } catch (const std::exception& e) {  // unknown name, bad params, a plugin's refused output
    throw CommandError(2, e.what());
  }
  std::printf("%s\n", j.dump().c_str());
}

}  // namespace

CLI::App* add_allocate_command(CLI::App& app) {
  auto o = std::make_shared<AllocateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "allocate",
      "Run one allocator on a cost matrix (CSV: one row per robot, one column per target) and "
      "print JSON {allocator, assignment, valid, cost, solve_ms, ...}");
  cmd->add_option("--allocator", o->allocator, "allocator name (see --list)");
  cmd->add_option("--costs", o->costs, "CSV file of costs (distances), rows = robots");
  cmd->add_option("--seed", o->seed,
                  "seed of the tie-break (a random amount below 0.01 added "
                  "to every cost, as the thesis does)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-tiebreak", o->no_tiebreak, "use the costs exactly as given");
  cmd->add_option("--allocator-plugin", o->plugins,
                  "shared library exporting garcia_alloc_plugin_entry() and/or "
                  "garcia_round_plugin_entry() (repeatable)");
  cmd->add_option("--param", o->params, "allocator parameter key=value (repeatable)");
  cmd->add_flag("--list", o->list, "list the allocators (with plugins loaded) and exit");
  cmd->callback([o] { run_allocate(*o); });
  return cmd;
}

}  // namespace garcia::cli
