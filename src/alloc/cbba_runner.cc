#include "alloc/cbba_runner.h"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <string>

#include "alloc/cbba_agent.h"

namespace garcia::alloc {

Adjacency full_graph(int n) {
  return Adjacency(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n), 1));
}

Adjacency line_graph(int n) {
  Adjacency g(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n), 0));
  for (std::size_t a = 0; a + 1 < g.size(); ++a) g[a][a + 1] = g[a + 1][a] = 1;
  return g;
}

Adjacency ring_graph(int n) {
  Adjacency g = line_graph(n);
  if (n > 2) g.front().back() = g.back().front() = 1;
  return g;
}

std::vector<std::vector<int>> hop_distances(const Adjacency& hears) {
  const std::size_t n = hears.size();
  std::vector<std::vector<int>> d(n, std::vector<int>(n, -1));  // d[k][i]: from k to i
  for (std::size_t k = 0; k < n; ++k) {
    std::deque<std::size_t> queue{k};
    d[k][k] = 0;
    while (!queue.empty()) {
      const std::size_t a = queue.front();
      queue.pop_front();
      for (std::size_t i = 0; i < n; ++i)
        if (d[k][i] < 0 && hears[i][a]) {  // i hears a
          d[k][i] = d[k][a] + 1;
          queue.push_back(i);
        }
    }
  }
  std::vector<std::vector<int>> out(n, std::vector<int>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k) out[i][k] = d[k][i];  // out[i][k]: k's news at i
  return out;
}

int graph_diameter(const Adjacency& hears) {
  int longest = 0;
  for (const auto& row : hop_distances(hears))
    for (int h : row) longest = std::max(longest, h);
  return longest;
}

bool is_connected(const Adjacency& hears) {
  for (const auto& row : hop_distances(hears))
    for (int h : row)
      if (h < 0) return false;
  return true;
}

namespace {

void check_graph(const Adjacency& g, std::size_t n, int round) {
  bool ok = g.size() == n;
  for (const auto& row : g) ok = ok && row.size() == n;
  if (!ok)
    throw std::invalid_argument("cbba: the graph of round " + std::to_string(round) +
                                " is not " + std::to_string(n) + " x " + std::to_string(n));
}

// Fills the result's plan and checks from the agents' final states.
void summarise(const std::vector<CbbaAgent>& agents, CbbaRun& run) {
  const int m = agents.empty() ? 0 : agents.front().tasks();
  std::vector<int> holders(static_cast<std::size_t>(m), 0);
  run.agreed = true;
  for (const CbbaAgent& a : agents) {
    run.paths.push_back(a.path());
    run.winners.push_back(a.winners());
    run.score += a.path_score();
    run.agreed = run.agreed && a.winners() == agents.front().winners();
    for (int j : a.bundle()) ++holders[static_cast<std::size_t>(j)];
  }
  run.conflict_free = std::all_of(holders.begin(), holders.end(), [](int h) { return h <= 1; });
}

}  // namespace

CbbaRun run_cbba(const CostMatrix& robot_task, const CostMatrix& task_task, CbbaConfig config,
                 const GraphAt& graph) {
  const int n = robot_task.rows(), m = robot_task.cols();
  if (n < 1) throw std::invalid_argument("cbba: no agents (the cost matrix has no rows)");
  config = resolve_cbba_config(config, robot_task, task_task);
  std::vector<CbbaAgent> agents;
  agents.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) agents.emplace_back(i, n, robot_task.row(i), task_task, config);
  const auto un = static_cast<std::size_t>(n);
  Adjacency g = graph(0);
  check_graph(g, un, 0);
  const int quiet = config.quiet_rounds > 0 ? config.quiet_rounds : std::max(1, graph_diameter(g));
  const int max_rounds =
      config.max_rounds > 0 ? config.max_rounds : 2 * (m + 1) * n + quiet;
  CbbaRun run;
  int still = 0;
  for (int r = 0; r < max_rounds; ++r) {
    if (r > 0) {
      g = graph(r);
      check_graph(g, un, r);
    }
    const double time = r + 1;
    bool changed = false;
    for (CbbaAgent& a : agents) changed |= a.build_bundle(time);
    std::vector<CbbaMessage> sent;
    std::vector<long long> size;
    for (const CbbaAgent& a : agents) {
      sent.push_back(a.message());
      size.push_back(static_cast<long long>(encode_cbba_message(sent.back()).size()));
    }
    run.broadcasts += n;
    for (std::size_t i = 0; i < un; ++i)
      for (std::size_t k = 0; k < un; ++k) {
        if (k == i || !g[i][k]) continue;
        changed |= agents[i].receive(static_cast<int>(k), sent[k], time);
        ++run.messages;
        run.bytes += size[k];
      }
    run.rounds = r + 1;
    if (changed) {
      run.settled_round = r + 1;
      still = 0;
    } else if (++still >= quiet) {
      run.converged = true;
      break;
    }
  }
  summarise(agents, run);
  return run;
}

}  // namespace garcia::alloc
