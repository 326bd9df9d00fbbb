#include "alloc/plugin_loader.h"

#include <cmath>
#include <stdexcept>

#include "alloc/params.h"
#include "alloc/plugin_api.h"
#include "alloc/plugin_process.h"
#include "alloc/plugin_round.h"
#include "alloc/plugin_solver.h"
#include "alloc/plugin_worker.h"
#include "alloc/round_plugin_api.h"
#include "alloc/round_runner.h"

namespace garcia::alloc {

namespace {

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) return false;
  }
  return true;
}

// One entry point's part of the kLoad reply: its name, description and problem ("" if none).
// Returns false if the library does not export that entry.
struct EntryView {
  bool exported = false;  // the symbol exists
  bool abi_ok = false;    // its descriptor has this program's ABI: more fields follow
  std::string name, description, problem;
};

EntryView read_entry(channel::Reader& in, const char* symbol, std::uint32_t abi, const char* kind) {
  EntryView e;
  const std::uint8_t state = in.u8();
  e.exported = state != 0;
  if (state == 0) return e;
  if (state == 1) {
    e.problem = std::string(symbol) + "() returned NULL";
    return e;
  }
  const std::uint32_t got = in.u32();
  if (got != abi) {
    e.problem = std::string("its ") + symbol + "() was built for " + kind + " ABI " +
                std::to_string(got) + ", this program speaks ABI " + std::to_string(abi) +
                " (rebuild it against this header)";
    return e;
  }
  e.abi_ok = true;
  const bool has_name = in.u8() != 0;
  e.name = in.str();
  e.description = in.str();
  if (!has_name || !valid_name(e.name))
    e.problem = "its name must be non-empty letters, digits, '-' or '_'";
  return e;
}

}  // namespace

std::unique_ptr<PluginProcess> open_plugin(const std::string& path, double timeout_s,
                                           PluginDescription* out) {
  // Without a '/', dlopen would search the library path instead of the current directory.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  auto proc = std::make_unique<PluginProcess>("allocator plugin '" + path + "'", timeout_s);
  channel::Writer req;
  req.u8(channel::kLoad);
  req.str(file);
  channel::Reader in = proc->call("loading (dlopen and the entry points)", req);
  std::string problem;
  PluginDescription d;
  try {
    if (in.u8() == 0) {
      throw std::runtime_error("cannot load allocator plugin '" + path + "': " + in.str() +
                               " (expected a shared library built as in docs/allocators.md)");
    }
    EntryView a = read_entry(in, GARCIA_ALLOC_PLUGIN_ENTRY, GARCIA_ALLOC_PLUGIN_ABI, "plugin");
    if (a.abi_ok && in.u8() == 0 && a.problem.empty()) a.problem = "its solve function is NULL";
    EntryView r =
        read_entry(in, GARCIA_ROUND_PLUGIN_ENTRY, GARCIA_ROUND_PLUGIN_ABI, "round plugin");
    if (r.abi_ok) {
      const int wire = in.i32();
      const char* fns[] = {"create", "destroy", "begin", "advance"};
      for (const char* fn : fns)
        if (in.u8() == 0 && r.problem.empty())
          r.problem = std::string("its ") + fn + " function is NULL";
      if (r.problem.empty() && wire != GARCIA_WIRE_XPREF && wire != GARCIA_WIRE_BID)
        r.problem = "its wire format " + std::to_string(wire) +
                    " is neither GARCIA_WIRE_XPREF (0) nor GARCIA_WIRE_BID (1)";
      d.wire = wire == GARCIA_WIRE_BID ? WireFormat::kBid : WireFormat::kXPref;
    }
    if (!a.exported && !r.exported) {
      problem = std::string("it does not export the C function ") + GARCIA_ALLOC_PLUGIN_ENTRY +
                "() or " + GARCIA_ROUND_PLUGIN_ENTRY + "() (declare it extern \"C\")";
    } else if (!a.problem.empty() || !r.problem.empty()) {
      problem = a.problem.empty() ? r.problem : a.problem;
    } else if (a.exported && r.exported && a.name != r.name) {
      problem = "its two entry points name '" + a.name + "' and '" + r.name +
                "'; one library's entry points must share a name";
    }
    d.solver = a.exported;
    d.round = r.exported;
    d.name = a.exported ? a.name : r.name;
    d.description = a.exported && !a.description.empty() ? a.description : r.description;
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("cannot load", 0) == 0) throw;
    problem = std::string("its worker answered garbage (") + e.what() + ")";
  }
  if (!problem.empty())
    throw std::runtime_error("allocator plugin '" + path + "' is not usable: " + problem);
  *out = d;
  proc->set_who("allocator plugin '" + d.name + "' (" + path + ")");
  return proc;
}

PluginLibrary::PluginLibrary(const std::string& path) : path_(path) {
  (void)open_plugin(path, kDefaultPluginTimeoutS, &desc_);
}

std::unique_ptr<Allocator> PluginLibrary::make_solver(const Params& params) const {
  Params p = params;
  const double timeout = take_host_params(&p);
  if (desc_.solver) return std::make_unique<PluginSolver>(path_, who(), p, timeout);
  const std::string path = path_, who_s = who();
  return std::make_unique<RoundRunnerAllocator>([path, who_s, p, timeout] {
    return std::make_unique<PluginRoundRobot>(path, who_s, p, timeout);
  });
}

std::unique_ptr<DistributedAllocator> PluginLibrary::make_round(const Params& params) const {
  if (!desc_.round)
    throw std::invalid_argument(who() + " is centralized: it exports no " +
                                GARCIA_ROUND_PLUGIN_ENTRY + "()");
  Params p = params;
  const double timeout = take_host_params(&p);
  return std::make_unique<PluginRoundRobot>(path_, who(), p, timeout);
}

double take_host_params(Params* params) {
  double timeout = kDefaultPluginTimeoutS;
  const auto it = params->find("plugin_timeout_s");
  if (it == params->end()) return timeout;
  Params mine{*it};
  params->erase(it);
  ParamReader r(mine, "allocator plugin host");
  r.get("plugin_timeout_s", &timeout, 1e-3, 86400);
  r.finish();
  return timeout;
}

std::string output_problem(const std::vector<int>& assignment, int cols) {
  for (std::size_t i = 0; i < assignment.size(); ++i) {
    if (assignment[i] == kUnwrittenInt)
      return "left robot " + std::to_string(i) + "'s assignment entry unwritten";
    if (assignment[i] < -1 || assignment[i] >= cols)
      return "gave robot " + std::to_string(i) + " target " + std::to_string(assignment[i]) +
             ", outside -1.." + std::to_string(cols - 1);
  }
  return "";
}

}  // namespace garcia::alloc
