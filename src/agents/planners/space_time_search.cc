#include "agents/planners/space_time_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <queue>
#include <unordered_set>

#include "agents/compass.h"

namespace garcia::agents {

namespace {

constexpr int kRealYaw = kHeadings;  // heading of the start state when between compass points
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  int cell;    // cell index
  int t;       // slot
  int parent;  // node index, -1 for the start
  int h;       // heading 0..7, or kRealYaw
};
// Open list order: lowest f, then the latest slot, then the node created first.
struct Open {
  int f, t, node;
};
struct Later {
  bool operator()(const Open& a, const Open& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.t != b.t) return a.t < b.t;
    return a.node > b.node;
  }
};

// Metres from every cell to the target on the static rules (Dijkstra run backwards): a lower
// bound of the distance still to drive, so distance / cruise speed bounds the time from below.
std::vector<double> metres_to(const MoveRules& rules, net::Cell target) {
  std::vector<double> d(static_cast<size_t>(rules.cells()), kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  d[static_cast<size_t>(rules.index(target))] = 0;
  open.push({0, rules.index(target)});
  while (!open.empty()) {
    const auto [du, u] = open.top();
    open.pop();
    if (du > d[static_cast<size_t>(u)]) continue;
    const net::Cell cu = rules.cell(u);
    for (int k = 0; k < kHeadings; ++k) {  // v --k--> u
      const net::Cell v{cu.row - kMoveDRow[static_cast<size_t>(k)],
                        cu.col - kMoveDCol[static_cast<size_t>(k)]};
      if (!rules.inside(v) || !rules.can_move(v, k)) continue;
      const double nd = du + step_metres(k, rules.square());
      if (nd < d[static_cast<size_t>(rules.index(v))]) {
        d[static_cast<size_t>(rules.index(v))] = nd;
        open.push({nd, rules.index(v)});
      }
    }
  }
  return d;
}

double pivot_angle(int from, int to, double start_yaw) {
  return from == kRealYaw ? wrap_angle(heading_yaw(to) - start_yaw) : pivot_between(from, to);
}

}  // namespace

SpaceTimeResult space_time_search(const SpaceTimeQuery& q) {
  const MoveRules& rules = *q.rules;
  const ReservationTable& table = *q.table;
  const MotionTiming& timing = *q.timing;
  SpaceTimeResult res;
  const int start = rules.index(q.start), goal = rules.index(q.target);
  const std::vector<double> metres = metres_to(rules, q.target);
  if (!std::isfinite(metres[static_cast<size_t>(start)])) {
    res.why = "every route is blocked";
    return res;
  }
  const double per_slot = timing.speed() * timing.slot_s();  // metres per slot at most
  auto estimate = [&](int cell) {                            // slots still needed, from below
    return static_cast<int>(std::floor(metres[static_cast<size_t>(cell)] / per_slot * (1 - 1e-9)));
  };
  int h0 = kRealYaw;
  for (int h = 0; h < kHeadings; ++h) {
    if (std::abs(wrap_angle(heading_yaw(h) - q.start_yaw)) < 1e-9) h0 = h;
  }
  const auto states_per_slot = static_cast<std::uint64_t>(rules.cells()) * (kHeadings + 1);
  auto key = [&](int cell, int h, int t) {
    return static_cast<std::uint64_t>(t) * states_per_slot +
           static_cast<std::uint64_t>(cell) * (kHeadings + 1) + static_cast<std::uint64_t>(h);
  };
  std::vector<Node> nodes;
  std::unordered_set<std::uint64_t> seen;
  std::priority_queue<Open, std::vector<Open>, Later> open;
  bool overflow = false;
  auto push = [&](int parent, int cell, int h, int t) {
    if (t > q.horizon || !seen.insert(key(cell, h, t)).second) return;
    if (static_cast<int>(nodes.size()) >= kMaxSearchNodes) {
      overflow = true;
      return;
    }
    nodes.push_back({cell, t, parent, h});
    open.push({t + estimate(cell), t, static_cast<int>(nodes.size()) - 1});
  };
  push(-1, start, h0, 0);
  int found = -1;
  while (!open.empty() && !overflow) {
    const Open top = open.top();
    open.pop();
    const Node n = nodes[static_cast<size_t>(top.node)];  // a copy: push() may reallocate
    if (n.cell == goal && table.free_from(goal, n.t)) {
      found = top.node;
      break;
    }
    if (table.free(n.cell, n.t, n.t + 1)) push(top.node, n.cell, n.h, n.t + 1);  // wait
    for (int h = 0; h < kHeadings; ++h) {  // pivot to any other compass point
      if (h == n.h) continue;
      const int s =
          std::max(1, timing.slots(timing.pivot_seconds(pivot_angle(n.h, h, q.start_yaw))));
      if (table.free(n.cell, n.t, n.t + s)) push(top.node, n.cell, h, n.t + s);
    }
    if (n.h == kRealYaw) continue;  // face a compass point before driving
    const int dr = kMoveDRow[static_cast<size_t>(n.h)], dc = kMoveDCol[static_cast<size_t>(n.h)];
    const bool diagonal = n.h % 2 == 1;
    net::Cell prev = rules.cell(n.cell);
    for (int len = 1; len <= kMaxRun; ++len) {  // straight ahead, 1..kMaxRun cells
      if (!rules.can_move(prev, n.h)) break;
      prev = {prev.row + dr, prev.col + dc};
      const RunSpan& span = timing.run(len, diagonal);
      if (n.t + span.slots > q.horizon) break;
      const net::Cell from = rules.cell(n.cell);
      bool ok = true;
      for (int j = 0; j <= len && ok; ++j) {
        const net::Cell c{from.row + j * dr, from.col + j * dc};
        const auto [b, e] = span.cell[static_cast<size_t>(j)];
        ok = table.free(rules.index(c), n.t + b, n.t + e);
        if (ok && diagonal && j < len) {
          const auto [sb, se] = span.side[static_cast<size_t>(j)];
          ok = table.free(rules.index({c.row + dr, c.col}), n.t + sb, n.t + se) &&
               table.free(rules.index({c.row, c.col + dc}), n.t + sb, n.t + se);
        }
      }
      if (ok) push(top.node, rules.index(prev), n.h, n.t + span.slots);
    }
  }
  if (found < 0) {
    res.why = overflow ? "gave up after " + std::to_string(kMaxSearchNodes) + " search states"
                       : "no route clear of the other robots within " +
                             std::to_string(static_cast<int>(q.horizon * timing.slot_s())) + " s";
    return res;
  }
  std::vector<Node> chain;
  for (int i = found; i >= 0; i = nodes[static_cast<size_t>(i)].parent) {
    chain.push_back(nodes[static_cast<size_t>(i)]);
  }
  std::reverse(chain.begin(), chain.end());
  for (size_t i = 1; i < chain.size(); ++i) {
    const Node& a = chain[i - 1];
    const Node& b = chain[i];
    TimedAction act;
    act.from = rules.cell(a.cell);
    act.heading = b.h;
    act.begin = a.t;
    act.end = b.t;
    if (a.cell != b.cell) {
      const net::Cell to = rules.cell(b.cell);
      act.kind = TimedAction::Kind::kMove;
      act.cells = std::max(std::abs(to.row - act.from.row), std::abs(to.col - act.from.col));
      act.value = act.cells * step_metres(b.h, rules.square());
      act.seconds = timing.move_seconds(act.value);
    } else if (a.h != b.h) {
      act.kind = TimedAction::Kind::kPivot;
      act.value = pivot_angle(a.h, b.h, q.start_yaw);
      act.seconds = timing.pivot_seconds(act.value);
    } else {
      act.kind = TimedAction::Kind::kWait;
      if (!res.actions.empty() && res.actions.back().kind == TimedAction::Kind::kWait) {
        res.actions.back().end = b.t;  // one wait, however many slots
        res.actions.back().seconds = (b.t - res.actions.back().begin) * timing.slot_s();
        continue;
      }
      act.seconds = (b.t - a.t) * timing.slot_s();
    }
    res.actions.push_back(act);
  }
  res.found = true;
  res.arrival = chain.back().t;
  return res;
}

}  // namespace garcia::agents
