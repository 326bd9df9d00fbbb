// `arena bench alloc`: allocator solve times on square problems of two families, spatial
// (Euclidean distances between robots and targets uniform in a square: the instances robots
// produce) and uniform (i.i.d. costs), at n = 10, 100, 1000 by default, with rounds and
// messages of the distributed ones; then hungarian side by side with
// scipy.optimize.linear_sum_assignment on the same matrices (n = 1000 and 2000 by default):
// per matrix, best of k runs of ours, then best of k in a python3 child on that matrix
// (written to a temporary file), matrix after matrix, with the load average beside them.
// Then the route allocators on n robots x m tasks (10 x 50 and 100 x 300 by default), CPU
// time, both objectives. Last CBBA's rounds, messages and bytes against team size and
// network diameter (bench_cbba.cc).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "alloc/hungarian.h"
#include "alloc/hungarian_scan.h"
#include "alloc/registry.h"
#include "cli/bench_cbba.h"
#include "cli/commands.h"
#include "core/rng.h"

namespace garcia::cli {
namespace {

struct BenchAllocOptions {
  std::vector<int> sizes = {10, 100, 1000};                    // n for every allocator
  std::vector<std::string> families = {"spatial", "uniform"};  // cost families
  int reps = 5;                                                // matrices per size
  std::uint64_t seed = 1;                                      // matrix RNG seed
  double side = 100.0;  // spatial: points in [0, side)^2; uniform: costs in [0, side)
  std::vector<int> scipy_sizes = {1000, 2000};  // sizes compared with scipy (0: none)
  int best_of = 3;                              // runs per matrix in the comparison
  std::string python;                           // interpreter; "" = python3, then /usr/bin/python3
  int coupled_max_n = 100;                      // coupled selection only up to this n
  std::vector<std::string> route_sizes = {"10x50", "100x300"};  // robots x tasks ("": none)
  int cbba_max_n = 100;                      // cbba (every robot's agent) only up to this n
  std::vector<int> cbba_teams = {5, 10, 20};  // team sizes of the CBBA rounds/bytes table
};

// Euclidean distances between n robots and n targets uniform in [0, side)^2.
alloc::CostMatrix spatial_costs(int n, double side, Rng& rng) {
  std::vector<double> p(static_cast<std::size_t>(4 * n));
  for (double& v : p) v = rng.uniform(0.0, side);
  alloc::CostMatrix c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double dx =
          p[static_cast<std::size_t>(2 * i)] - p[static_cast<std::size_t>(2 * (n + j))];
      const double dy =
          p[static_cast<std::size_t>(2 * i + 1)] - p[static_cast<std::size_t>(2 * (n + j) + 1)];
      c.at(i, j) = std::sqrt(dx * dx + dy * dy);
    }
  return c;
}

alloc::CostMatrix uniform_costs(int n, double side, Rng& rng) {  // i.i.d. in [0, side)
  alloc::CostMatrix c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.at(i, j) = rng.uniform(0.0, side);
  return c;
}

// The bench's matrices of one family and size: the same for every allocator and for scipy.
std::vector<alloc::CostMatrix> matrices(const BenchAllocOptions& o, const std::string& family,
                                        int n) {
  const std::uint64_t tag = family == "spatial" ? 1 : 2;
  Rng rng(hash_tuple({o.seed, static_cast<std::uint64_t>(n), tag}));
  std::vector<alloc::CostMatrix> mats;
  for (int r = 0; r < o.reps; ++r)
    mats.push_back(family == "spatial" ? spatial_costs(n, o.side, rng)
                                       : uniform_costs(n, o.side, rng));
  return mats;
}

double cpu_ms() {  // this process's CPU time: fairer than wall time on a busy machine
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

std::string load_average() {  // "1-min 5-min 15-min", or "?" where /proc is missing
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c)) return "?";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f/%.2f/%.2f", a, b, c);
  return buf;
}

// Times linear_sum_assignment `k` times on the n x n float64 matrix of a raw file; prints
// JSON with the best wall and CPU times and the optimum's cost.
constexpr const char* kScipyScript = R"PY(
import json, sys, time
import numpy as np
from scipy.optimize import linear_sum_assignment
path, n, k = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
c = np.ascontiguousarray(np.fromfile(path, dtype=np.float64).reshape(n, n))
ms, cpu = [], []
for _ in range(k):
    t0, p0 = time.perf_counter(), time.process_time()
    r, col = linear_sum_assignment(c)
    cpu.append((time.process_time() - p0) * 1000.0)
    ms.append((time.perf_counter() - t0) * 1000.0)
print(json.dumps({"scipy": __import__("scipy").__version__, "ms": min(ms), "cpu_ms": min(cpu),
                  "cost": float(c[r, col].sum())}))
)PY";

std::string run_capture(const std::string& cmd) {
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return "";
  std::string out;
  char buf[4096];
  while (std::size_t k = std::fread(buf, 1, sizeof buf, f)) out.append(buf, k);
  pclose(f);
  return out;
}

std::string quote(const std::string& s) {  // single-quoted for /bin/sh
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string find_python(const std::string& wanted) {
  std::vector<std::string> candidates;
  if (!wanted.empty())
    candidates.push_back(wanted);
  else
    candidates = {"python3", "/usr/bin/python3"};  // Debian's python3-scipy lives with the latter
  for (const std::string& p : candidates)
    if (run_capture(quote(p) + " -c 'import scipy.optimize; print(1)' 2>/dev/null") == "1\n")
      return p;
  return "";
}

// Robots then tasks at random points; travel robot->task and task->task is the distance.
alloc::RouteProblem random_points_routes(int n, int m, double side, Rng& rng) {
  std::vector<double> p(static_cast<std::size_t>(2 * (n + m)));
  for (double& v : p) v = rng.uniform(0.0, side);
  auto dist = [&p](int a, int b) {
    return std::hypot(
        p[static_cast<std::size_t>(2 * a)] - p[static_cast<std::size_t>(2 * b)],
        p[static_cast<std::size_t>(2 * a + 1)] - p[static_cast<std::size_t>(2 * b + 1)]);
  };
  alloc::RouteProblem rp{alloc::CostMatrix(n, m), alloc::CostMatrix(m, m)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) rp.robot_task.at(i, j) = dist(i, n + j);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) rp.task_task.at(a, b) = dist(n + a, n + b);
  return rp;
}

// "NxM" -> {N, M}; throws CommandError otherwise.
std::pair<int, int> parse_route_size(const std::string& text) {
  const std::size_t x = text.find('x');
  try {
    std::size_t used = 0;
    if (x != std::string::npos) {
      const int n = std::stoi(text.substr(0, x), &used);
      if (used == x) {
        const std::string rest = text.substr(x + 1);
        const int m = std::stoi(rest, &used);
        if (used == rest.size() && n >= 1 && m >= 0) return {n, m};
      }
    }
  } catch (const std::exception&) {  // not numbers: the message below
  }
  throw CommandError(2, "--route-sizes: '" + text + "' is not ROBOTSxTASKS (e.g. 10x50)");
}

// One line per route allocator and size: CPU and wall medians, both objectives, rounds and
// messages.
void run_route_bench(const BenchAllocOptions& o, const alloc::AllocatorRegistry& reg) {
  for (const std::string& size : o.route_sizes) {
    if (size.empty()) continue;
    const auto [n, m] = parse_route_size(size);
    Rng rng(hash_tuple({o.seed, static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(m)}));
    std::vector<alloc::RouteProblem> problems;
    for (int r = 0; r < o.reps; ++r) problems.push_back(random_points_routes(n, m, o.side, rng));
    for (const std::string name : {"ssi-auction", "greedy-online"}) {
      auto solver = reg.make_routes(name);
      std::vector<double> ms, cpu;
      double sum = 0, span = 0;
      long long rounds = 0, messages = 0;
      int valid = 0;
      for (const alloc::RouteProblem& p : problems) {
        const double c0 = cpu_ms();
        const auto t0 = std::chrono::steady_clock::now();
        const alloc::RouteSolution s = solver->solve(p);
        cpu.push_back(cpu_ms() - c0);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        sum += alloc::routes_cost(p, s.routes, alloc::RouteObjective::kSum);
        span += alloc::routes_cost(p, s.routes, alloc::RouteObjective::kMakespan);
        rounds += s.rounds;
        messages += s.messages;
        valid += alloc::route_problem_of(s.routes, n, m).empty();
      }
      std::printf(
          "routes=%s robots=%d tasks=%d reps=%d median_ms=%.3f median_cpu_ms=%.3f "
          "mean_sum=%.2f mean_makespan=%.2f mean_rounds=%.1f mean_messages=%.0f valid=%d/%d\n",
          name.c_str(), n, m, o.reps, median(ms), median(cpu), sum / o.reps, span / o.reps,
          static_cast<double>(rounds) / o.reps, static_cast<double>(messages) / o.reps, valid,
          o.reps);
      std::fflush(stdout);
    }
  }
}

// Every allocator on the family's matrices of size n: one line each.
void bench_allocators(const BenchAllocOptions& o, const std::string& family, int n) {
  alloc::AllocatorRegistry reg;
  const std::vector<std::string> names = {
      "hungarian",        "auction", "greedy", "column-decided", "column-decided-corrected",
      "coupled-selection", "cbba"};
  const std::vector<alloc::CostMatrix> mats = matrices(o, family, n);
  for (const std::string& name : names) {
    if (name == "coupled-selection" && n > o.coupled_max_n) continue;
    if (name == "cbba" && n > o.cbba_max_n) continue;
    auto solver = reg.make(name);
    std::vector<double> ms, cpu;
    double cost = 0;
    long long rounds = 0, messages = 0;
    int valid = 0;
    for (const alloc::CostMatrix& c : mats) {
      const double c0 = cpu_ms(), t0 = wall_ms();
      const alloc::Solution s = solver->solve(c);
      cpu.push_back(cpu_ms() - c0);
      ms.push_back(wall_ms() - t0);
      cost += alloc::total_cost(c, s.assignment);
      rounds += s.rounds;
      messages += s.messages;
      valid += alloc::is_valid(s.assignment, n, n);
    }
    std::printf(
        "alloc=%s family=%s n=%d reps=%d median_ms=%.3f median_cpu_ms=%.3f min_ms=%.3f "
        "mean_cost=%.4f valid=%d/%d",
        name.c_str(), family.c_str(), n, o.reps, median(ms), median(cpu),
        *std::min_element(ms.begin(), ms.end()), cost / o.reps, valid, o.reps);
    if (reg.find(name)->distributed || rounds > 0)
      std::printf(" mean_rounds=%.1f mean_messages=%.0f", static_cast<double>(rounds) / o.reps,
                  static_cast<double>(messages) / o.reps);
    std::printf("\n");
    std::fflush(stdout);
  }
}

// Hungarian and scipy on the same matrices, interleaved matrix by matrix, best of k each.
void compare_with_scipy(const BenchAllocOptions& o, const std::string& python,
                        const std::string& family, int n) {
  const std::string load_before = load_average();
  const std::vector<alloc::CostMatrix> mats = matrices(o, family, n);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("arena_bench_alloc_" + family + "_" + std::to_string(n) + "_" + std::to_string(o.seed) +
       "_" + std::to_string(static_cast<long long>(wall_ms())) + ".f64");
  std::vector<double> ours_ms, ours_cpu, sp_ms, sp_cpu, ratio_cpu;
  std::string version = "?";
  double worst_gap = 0;
  for (const alloc::CostMatrix& c : mats) {
    double best_ms = 1e300, best_cpu = 1e300, cost = 0;
    for (int k = 0; k < o.best_of; ++k) {
      const double c0 = cpu_ms(), t0 = wall_ms();
      const alloc::Assignment a = alloc::hungarian_assignment(c);
      best_cpu = std::min(best_cpu, cpu_ms() - c0);
      best_ms = std::min(best_ms, wall_ms() - t0);
      cost = alloc::total_cost(c, a);
    }
    {
      std::ofstream out(file, std::ios::binary);
      out.write(reinterpret_cast<const char*>(c.data().data()),
                static_cast<std::streamsize>(c.data().size() * sizeof(double)));
    }
    const std::string reply =
        run_capture(quote(python) + " -c " + quote(kScipyScript) + " " + quote(file.string()) +
                    " " + std::to_string(n) + " " + std::to_string(o.best_of));
    const nlohmann::json j = nlohmann::json::parse(reply, nullptr, false);
    if (j.is_discarded() || !j.contains("ms") || !j.contains("cost")) {
      std::filesystem::remove(file);
      std::printf("scipy: the python child failed: %s\n", reply.c_str());
      return;
    }
    version = j.value("scipy", std::string("?"));
    ours_ms.push_back(best_ms);
    ours_cpu.push_back(best_cpu);
    sp_ms.push_back(j["ms"].get<double>());
    sp_cpu.push_back(j["cpu_ms"].get<double>());
    ratio_cpu.push_back(sp_cpu.back() / best_cpu);
    worst_gap = std::max(worst_gap, std::fabs(j["cost"].get<double>() - cost));
  }
  std::filesystem::remove(file);
  std::printf(
      "scipy_compare family=%s n=%d matrices=%d best_of=%d scipy=%s kernel=%s "
      "hungarian_median_ms=%.3f scipy_median_ms=%.3f speedup_wall=%.2f "
      "hungarian_median_cpu_ms=%.3f scipy_median_cpu_ms=%.3f speedup_cpu=%.2f "
      "speedup_cpu_worst_matrix=%.2f same_optimum=%s max_cost_gap=%.3g loadavg=%s..%s\n",
      family.c_str(), n, o.reps, o.best_of, version.c_str(), alloc::scan_kernel_name(),
      median(ours_ms), median(sp_ms), median(sp_ms) / median(ours_ms), median(ours_cpu),
      median(sp_cpu), median(sp_cpu) / median(ours_cpu),
      *std::min_element(ratio_cpu.begin(), ratio_cpu.end()),
      worst_gap < 1e-6 * std::max(1.0, static_cast<double>(n)) ? "yes" : "NO", worst_gap,
      load_before.c_str(), load_average().c_str());
  std::fflush(stdout);
}

void run_bench(const BenchAllocOptions& o) {
  if (o.reps < 1) throw CommandError(2, "--reps must be >= 1");
  if (o.best_of < 1) throw CommandError(2, "--best-of must be >= 1");
  for (const std::string& f : o.families)
    if (f != "spatial" && f != "uniform")
      throw CommandError(2, "--families: unknown family '" + f + "' (spatial, uniform)");
  for (int n : o.sizes)
    if (n < 1) throw CommandError(2, "--sizes must be >= 1");
  for (int n : o.scipy_sizes)
    if (n < 0) throw CommandError(2, "--scipy-n must be >= 0");
  std::printf("loadavg=%s\n", load_average().c_str());
  for (const std::string& family : o.families)
    for (int n : o.sizes) bench_allocators(o, family, n);
  std::vector<int> compared;
  for (int n : o.scipy_sizes)
    if (n > 0) compared.push_back(n);
  const std::string python = compared.empty() ? "" : find_python(o.python);
  if (!compared.empty() && python.empty()) {
    std::printf("scipy: not available (install python3-scipy or pass --python)\n");
  }
  if (!python.empty()) {
    for (const std::string& family : o.families)
      for (int n : compared) compare_with_scipy(o, python, family, n);
  }
  const alloc::AllocatorRegistry reg;
  run_route_bench(o, reg);
  run_cbba_bench(o.cbba_teams, o.reps, o.seed, o.side);
}

}  // namespace

CLI::App* add_bench_alloc_command(CLI::App& bench) {
  auto o = std::make_shared<BenchAllocOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "alloc",
      "Allocator solve times on spatial (Euclidean) and uniform random square problems, "
      "rounds and messages of distributed ones, hungarian vs scipy's linear_sum_assignment, and "
      "the "
      "route allocators on robots x tasks problems");
  cmd->add_option("--sizes", o->sizes, "problem sizes n for every allocator")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--families", o->families, "cost families: spatial, uniform")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--reps", o->reps, "matrices per size")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the matrices")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--side", o->side, "spatial: points in [0, side)^2; uniform: costs in [0, side)")
      ->capture_default_str();
  cmd->add_option("--scipy-n", o->scipy_sizes, "sizes compared with scipy (0: none)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--best-of", o->best_of, "runs per matrix, each side, in the scipy comparison")
      ->capture_default_str();
  cmd->add_option("--python", o->python, "python interpreter with scipy");
  cmd->add_option("--coupled-max-n", o->coupled_max_n,
                  "run coupled-selection (every robot's instance) only up to this n")
      ->capture_default_str();
  cmd->add_option("--route-sizes", o->route_sizes,
                  "route problems ROBOTSxTASKS for ssi-auction and greedy-online ('' : none)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--cbba-max-n", o->cbba_max_n,
                  "run cbba (every robot's agent on the full graph) only up to this n")
      ->capture_default_str();
  cmd->add_option("--cbba-teams", o->cbba_teams,
                  "team sizes of the CBBA table: rounds, messages and bytes on a full graph, "
                  "a ring and a line (0: none)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->callback([o] { run_bench(*o); });
  return cmd;
}

}  // namespace garcia::cli
