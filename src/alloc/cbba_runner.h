// CBBA played synchronously over a communication graph, every agent in one process: each
// round every agent builds its bundle, broadcasts, and takes in what it hears from its
// neighbours in that round's graph (which may change from round to round), until nothing has
// changed for a quiet window (the network diameter by default). The paper's own setting.
#pragma once

#include <functional>
#include <vector>

#include "alloc/cbba_score.h"

namespace garcia::alloc {

// hears[i][k] != 0: agent i receives agent k's broadcasts (the diagonal is ignored).
using Adjacency = std::vector<std::vector<char>>;
// The graph of round r (0, 1, ...); a static graph returns the same one every round.
using GraphAt = std::function<Adjacency(int round)>;

Adjacency full_graph(int n);  // everyone hears everyone: diameter 1
Adjacency line_graph(int n);  // i hears i-1 and i+1: diameter n-1
Adjacency ring_graph(int n);  // the line closed, 0 and n-1 neighbours: diameter n/2
// Hops news takes from agent k to agent i, for every pair (-1: never, 0 on the diagonal).
std::vector<std::vector<int>> hop_distances(const Adjacency& hears);
// The longest of those over pairs that are connected (0 for one agent), and whether every
// pair is connected.
int graph_diameter(const Adjacency& hears);
bool is_connected(const Adjacency& hears);

// What a run ended with and what it cost.
struct CbbaRun {
  std::vector<std::vector<int>> paths;    // per agent, its tasks in driving order (p_i)
  std::vector<std::vector<int>> winners;  // per agent, its z_i (every agent's view)
  double score = 0;                        // sum of the agents' path scores
  bool converged = false;     // stopped after quiet_rounds without change (not max_rounds)
  bool agreed = false;        // every agent holds the same winners
  bool conflict_free = false; // no task is in two agents' bundles
  int rounds = 0;             // rounds run, the quiet window included
  int settled_round = 0;      // the last round that changed anything (1-based; 0: none did)
  long long broadcasts = 0;   // messages sent (one per agent per round)
  long long messages = 0;     // messages received: one per (sender, receiver in range) pair
  long long bytes = 0;        // their encoded size (encode_cbba_message), summed
};

// Runs the agents 0..n-1 (row i of `robot_task` is agent i) until quiet or max_rounds.
// `task_task` may be 0 x 0 for bundles of one. Defaults: quiet_rounds = the diameter of round
// 0's graph (at least 1); max_rounds = 2 (m + 1) n + quiet_rounds (the paper's bound for a
// score with diminishing marginal gain is m x diameter rounds). Round r's messages carry time
// r + 1. Throws std::invalid_argument on bad sizes, bad costs or a graph of the wrong size.
CbbaRun run_cbba(const CostMatrix& robot_task, const CostMatrix& task_task, CbbaConfig config,
                 const GraphAt& graph);

}  // namespace garcia::alloc
