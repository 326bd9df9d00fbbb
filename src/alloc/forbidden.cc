#include "alloc/forbidden.h"

#include <cmath>
#include <deque>
#include <stdexcept>
#include <vector>

#include "alloc/index.h"

namespace garcia::alloc {

namespace {

// The bipartite graph of finite pairs, oriented so that `left` is the smaller side (robots when
// robots <= targets, else targets): every left node needs a partner.
struct Graph {
  const CostMatrix& c;
  bool left_is_robots;
  int left, right;
  bool edge(int l, int r) const {
    return std::isfinite(left_is_robots ? c.at(l, r) : c.at(r, l));
  }
};

// Tries to match `start` by a breadth-first alternating search; on failure fills `reached_left`
// and `reached_right` with the nodes reached (a Hall violator: all of reached_right is matched,
// into reached_left).
bool augment_from(const Graph& g, int start, std::vector<int>& mate_l, std::vector<int>& mate_r,
                  std::vector<int>* reached_left, std::vector<int>* reached_right) {
  std::vector<int> parent_r(at(g.right), -2);  // right node -> left node it was reached from
  std::deque<int> queue{start};
  std::vector<char> seen_l(at(g.left), 0);
  seen_l[at(start)] = 1;
  while (!queue.empty()) {
    const int l = queue.front();
    queue.pop_front();
    for (int r = 0; r < g.right; ++r) {
      if (parent_r[at(r)] != -2 || !g.edge(l, r)) continue;
      parent_r[at(r)] = l;
      if (mate_r[at(r)] < 0) {  // free: flip the path back to start
        for (int cur = r; cur >= 0;) {
          const int pl = parent_r[at(cur)];
          const int next = mate_l[at(pl)];
          mate_l[at(pl)] = cur;
          mate_r[at(cur)] = pl;
          cur = pl == start ? -1 : next;
        }
        return true;
      }
      const int ml = mate_r[at(r)];
      if (!seen_l[at(ml)]) {
        seen_l[at(ml)] = 1;
        queue.push_back(ml);
      }
    }
  }
  for (int l = 0; l < g.left; ++l)
    if (seen_l[at(l)]) reached_left->push_back(l);
  for (int r = 0; r < g.right; ++r)
    if (parent_r[at(r)] != -2) reached_right->push_back(r);
  return false;
}

// "robots 0, 2 and 5" (at most 8 listed, then "and N more").
std::string name_list(const std::vector<int>& ids, const char* one, const char* many) {
  std::string s = ids.size() == 1 ? one : many;
  const std::size_t shown = std::min<std::size_t>(ids.size(), 8);
  for (std::size_t k = 0; k < shown; ++k) {
    s += k == 0 ? " " : (k + 1 == ids.size() ? " and " : ", ");
    s += std::to_string(ids[k]);
  }
  if (shown < ids.size()) s += " and " + std::to_string(ids.size() - shown) + " more";
  return s;
}

}  // namespace

void check_no_nan_or_minus_inf(const CostMatrix& costs) {
  for (int i = 0; i < costs.rows(); ++i)
    for (int j = 0; j < costs.cols(); ++j) {
      const double v = costs.at(i, j);
      if (std::isnan(v) || v == -INFINITY)
        throw std::invalid_argument("cost of robot " + std::to_string(i) + " to target " +
                                    std::to_string(j) + " is " + (std::isnan(v) ? "NaN" : "-inf") +
                                    ": costs are numbers, or inf for a forbidden pair");
    }
}

bool has_forbidden_pairs(const CostMatrix& costs) {
  for (double v : costs.data())
    if (v == INFINITY) return true;
  return false;
}

std::string infeasibility(const CostMatrix& costs) {
  const bool robots_left = costs.rows() <= costs.cols();
  const Graph g{costs, robots_left, robots_left ? costs.rows() : costs.cols(),
                robots_left ? costs.cols() : costs.rows()};
  std::vector<int> mate_l(at(g.left), -1), mate_r(at(g.right), -1);
  for (int l = 0; l < g.left; ++l) {
    std::vector<int> z, nz;
    if (augment_from(g, l, mate_l, mate_r, &z, &nz)) continue;
    const char* lone = robots_left ? "robot" : "target";
    const char* lmany = robots_left ? "robots" : "targets";
    const char* rone = robots_left ? "target" : "robot";
    const char* rmany = robots_left ? "targets" : "robots";
    std::string why = "cost matrix is infeasible: ";
    if (nz.empty()) {
      why += name_list(z, lone, lmany) + (robots_left ? " has no finite cost to any target"
                                                      : " has no robot with a finite cost");
    } else {
      why += name_list(z, lone, lmany) + (robots_left ? " have finite costs only to "
                                                      : " have finite costs only from ") +
             name_list(nz, rone, rmany) + " (" + std::to_string(nz.size()) + " for " +
             std::to_string(z.size()) + ")";
    }
    return why + "; inf marks a forbidden pair, and every " + lone + " needs a " + rone +
           " when there are at least as many " + rmany;
  }
  return "";
}

std::string forbidden_pair_given(const CostMatrix& costs, const Assignment& a) {
  for (int i = 0; i < static_cast<int>(a.size()) && i < costs.rows(); ++i) {
    const int j = a[at(i)];
    if (j >= 0 && j < costs.cols() && costs.at(i, j) == INFINITY)
      return "robot " + std::to_string(i) + " was given target " + std::to_string(j) +
             ", a forbidden pair (cost inf)";
  }
  return "";
}

}  // namespace garcia::alloc
