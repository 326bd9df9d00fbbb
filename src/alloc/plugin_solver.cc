#include "alloc/plugin_solver.h"

#include <stdexcept>

#include "alloc/plugin_loader.h"
#include "alloc/plugin_process.h"
#include "alloc/plugin_worker.h"

namespace garcia::alloc {

PluginSolver::PluginSolver(std::string path, std::string who, Params params, double timeout_s)
    : path_(std::move(path)),
      who_(std::move(who)),
      params_(std::move(params)),
      timeout_s_(timeout_s) {}

PluginSolver::~PluginSolver() = default;

Solution PluginSolver::solve(const CostMatrix& costs) {
  costs.check_finite();
  if (!proc_) {
    PluginDescription d;
    proc_ = open_plugin(path_, timeout_s_, &d);
    if (!d.solver) throw std::runtime_error(who_ + " no longer exports a solve() entry point");
  }
  channel::Writer req;
  req.u8(channel::kSolve);
  std::vector<std::string> keys, values;
  for (const auto& [k, v] : params_) {
    keys.push_back(k);
    values.push_back(v);
  }
  req.strs(keys);
  req.strs(values);
  req.i32(costs.rows());
  req.i32(costs.cols());
  req.f64s(costs.data().data(), costs.data().size());
  channel::Reader in = proc_->call("solve()", req);
  const auto rows = static_cast<std::size_t>(costs.rows());
  std::vector<int> out;
  int rc = 0;
  std::string err;
  try {
    rc = in.i32();
    err = in.str();
    out = in.i32s();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(who_ + " answered solve() with garbage (its worker): " + e.what());
  }
  if (rc != 0) throw std::runtime_error(who_ + " failed: " + (err.empty() ? "no message" : err));
  if (out.size() != rows + kGuardEntries)
    throw std::runtime_error(who_ + " answered solve() with a wrong-sized buffer (its worker)");
  for (std::size_t g = rows; g < out.size(); ++g)
    if (out[g] != kGuardInt)
      throw std::runtime_error(who_ + " wrote past the " + std::to_string(rows) +
                               " assignment entries it was given (one per robot) in solve()");
  out.resize(rows);
  const std::string problem = output_problem(out, costs.cols());
  if (!problem.empty()) throw std::runtime_error(who_ + " " + problem + " in solve()");
  Solution s;
  s.assignment = out;
  return s;
}

}  // namespace garcia::alloc
