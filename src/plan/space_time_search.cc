#include "plan/space_time_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <queue>
#include <unordered_set>

#include "maps/compass.h"

namespace garcia::plan {

namespace {

constexpr int kRealYaw = kHeadings;  // heading of the start state when between compass points
constexpr int kUnreached = std::numeric_limits<int>::max();
constexpr double kPi = std::numbers::pi;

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

// Slots a pivot of k eighths of a turn (1..4) takes.
std::array<int, 5> pivot_slots(const MotionTiming& timing) {
  std::array<int, 5> out{0, 0, 0, 0, 0};
  for (int k = 1; k <= 4; ++k) {
    out[static_cast<size_t>(k)] = std::max(1, timing.slots(timing.pivot_seconds(k * kPi / 4)));
  }
  return out;
}

// Slots from every (cell, heading) to the target with the same drives and pivots but nobody
// else on the map (Dijkstra run backwards): the exact time-to-go of the robot alone, so a lower
// bound with the others there; the search then only explores around the conflicts.
std::vector<int> slots_to(const MoveRules& rules, const MotionTiming& timing, Cell target,
                          const std::array<int, 5>& pivot) {
  std::vector<int> d(static_cast<size_t>(rules.cells()) * kHeadings, kUnreached);
  using Entry = std::pair<int, int>;  // slots, cell * 8 + heading
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (int h = 0; h < kHeadings; ++h) {
    d[static_cast<size_t>(rules.index(target) * kHeadings + h)] = 0;
    open.push({0, rules.index(target) * kHeadings + h});
  }
  auto relax = [&](int state, int slots) {
    if (slots < d[static_cast<size_t>(state)]) {
      d[static_cast<size_t>(state)] = slots;
      open.push({slots, state});
    }
  };
  while (!open.empty()) {
    const auto [du, s] = open.top();
    open.pop();
    if (du > d[static_cast<size_t>(s)]) continue;
    const int u = s / kHeadings, h = s % kHeadings;
    for (int h2 = 0; h2 < kHeadings; ++h2) {  // came by pivoting from h2 to h
      const int k = std::abs(((h - h2) % kHeadings + kHeadings + 4) % kHeadings - 4);
      if (k != 0) relax(u * kHeadings + h2, du + pivot[static_cast<size_t>(k)]);
    }
    const int dr = maps::kMoveDRow[static_cast<size_t>(h)], dc = maps::kMoveDCol[static_cast<size_t>(h)];
    Cell v = rules.cell(u);
    for (int n = 1; n <= kMaxRun; ++n) {  // came by driving n cells in heading h
      v = {v.row - dr, v.col - dc};
      if (!rules.inside(v) || !rules.can_move(v, h)) break;
      relax(rules.index(v) * kHeadings + h, du + timing.run(n, h % 2 == 1).slots);
    }
  }
  return d;
}

double pivot_angle(int from, int to, double start_yaw) {
  return from == kRealYaw ? maps::wrap_angle(heading_yaw(to) - start_yaw) : pivot_between(from, to);
}

// The compass heading (0..7) the robot starts facing, or kRealYaw when it faces between them.
int start_heading(double start_yaw) {
  int h0 = kRealYaw;
  for (int h = 0; h < kHeadings; ++h) {
    if (std::abs(maps::wrap_angle(heading_yaw(h) - start_yaw)) < 1e-9) h0 = h;
  }
  return h0;
}

// Slots of the pivot from heading `from` (or the real start yaw) to compass heading `to`.
int pivot_cost_slots(int from, int to, const std::array<int, 5>& pivot, const MotionTiming& timing,
                     double start_yaw) {
  if (from == kRealYaw) {
    return std::max(1, timing.slots(timing.pivot_seconds(pivot_angle(from, to, start_yaw))));
  }
  return pivot[static_cast<size_t>(
      std::abs(((to - from) % kHeadings + kHeadings + 4) % kHeadings - 4))];
}

// True when a run of `len` cells heading `h` from `from`, started at slot `t`, keeps clear of
// every reservation: each cell it crosses for its span, and on a diagonal the two side cells.
bool run_is_clear(const MoveRules& rules, const ReservationTable& table, const RunSpan& span,
                  Cell from, int h, int len, int t) {
  const int dr = maps::kMoveDRow[static_cast<size_t>(h)], dc = maps::kMoveDCol[static_cast<size_t>(h)];
  const bool diagonal = h % 2 == 1;
  bool ok = true;
  for (int j = 0; j <= len && ok; ++j) {
    const Cell c{from.row + j * dr, from.col + j * dc};
    const auto [b, e] = span.cell[static_cast<size_t>(j)];
    ok = table.free(rules.index(c), t + b, t + e);
    if (ok && diagonal && j < len) {
      const auto [sb, se] = span.side[static_cast<size_t>(j)];
      ok = table.free(rules.index({c.row + dr, c.col}), t + sb, t + se) &&
           table.free(rules.index({c.row, c.col + dc}), t + sb, t + se);
    }
  }
  return ok;
}

// The timed actions along a found chain of search nodes (start first): a move per run, a
// pivot per heading change, consecutive waits as one.
std::vector<TimedAction> actions_of(const std::vector<Node>& chain, const MoveRules& rules,
                                    const MotionTiming& timing, double start_yaw) {
  std::vector<TimedAction> actions;
  for (size_t i = 1; i < chain.size(); ++i) {
    const Node& a = chain[i - 1];
    const Node& b = chain[i];
    TimedAction act;
    act.from = rules.cell(a.cell);
    act.heading = b.h;
    act.begin = a.t;
    act.end = b.t;
    if (a.cell != b.cell) {
      const Cell to = rules.cell(b.cell);
      act.kind = TimedAction::Kind::kMove;
      act.cells = std::max(std::abs(to.row - act.from.row), std::abs(to.col - act.from.col));
      act.value = act.cells * step_metres(b.h, rules.square());
      act.seconds = timing.move_seconds(act.value);
    } else if (a.h != b.h) {
      act.kind = TimedAction::Kind::kPivot;
      act.value = pivot_angle(a.h, b.h, start_yaw);
      act.seconds = timing.pivot_seconds(act.value);
    } else {
      act.kind = TimedAction::Kind::kWait;
      if (!actions.empty() && actions.back().kind == TimedAction::Kind::kWait) {
        actions.back().end = b.t;  // one wait, however many slots
        actions.back().seconds = (b.t - actions.back().begin) * timing.slot_s();
        continue;
      }
      act.seconds = (b.t - a.t) * timing.slot_s();
    }
    actions.push_back(act);
  }
  return actions;
}

}  // namespace

SpaceTimeResult space_time_search(const SpaceTimeQuery& q) {
  const MoveRules& rules = *q.rules;
  const ReservationTable& table = *q.table;
  const MotionTiming& timing = *q.timing;
  SpaceTimeResult res;
  const int start = rules.index(q.start), goal = rules.index(q.target);
  const std::array<int, 5> pivot = pivot_slots(timing);
  const std::vector<int> to_go = slots_to(rules, timing, q.target, pivot);
  const int h0 = start_heading(q.start_yaw);
  auto pivot_cost = [&](int from, int to) {  // slots of the pivot between two headings
    return pivot_cost_slots(from, to, pivot, timing, q.start_yaw);
  };
  int start_to_go = kUnreached;  // from the real yaw: the best first pivot
  for (int h = 0; h < kHeadings; ++h) {
    const int g = to_go[static_cast<size_t>(start * kHeadings + h)];
    if (g == kUnreached) continue;
    start_to_go = std::min(start_to_go, (h0 == kRealYaw ? pivot_cost(h0, h) : 0) + g);
  }
  if (start_to_go == kUnreached) {
    res.why = "every route is blocked";
    return res;
  }
  // The robot cannot arrive before the target stays free: arrival >= free_after, so
  // f = max(t + to-go, free_after) is still a lower bound, and ties going to the latest slot
  // make the search wait instead of trying every way to pass the time.
  const int free_after = table.free_after(goal);
  if (free_after == ReservationTable::kForever) {
    res.why = "another robot stays on the target";
    return res;
  }
  auto estimate = [&](int cell, int h) {
    if (h == kRealYaw) return start_to_go;
    return to_go[static_cast<size_t>(cell * kHeadings + h)];
  };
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
    open.push({std::max(t + estimate(cell, h), free_after), t, static_cast<int>(nodes.size()) - 1});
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
      const int s = pivot_cost(n.h, h);
      if (table.free(n.cell, n.t, n.t + s)) push(top.node, n.cell, h, n.t + s);
    }
    if (n.h == kRealYaw) continue;  // face a compass point before driving
    const int dr = maps::kMoveDRow[static_cast<size_t>(n.h)], dc = maps::kMoveDCol[static_cast<size_t>(n.h)];
    const bool diagonal = n.h % 2 == 1;
    Cell prev = rules.cell(n.cell);
    for (int len = 1; len <= kMaxRun; ++len) {  // straight ahead, 1..kMaxRun cells
      if (!rules.can_move(prev, n.h)) break;
      prev = {prev.row + dr, prev.col + dc};
      const RunSpan& span = timing.run(len, diagonal);
      if (n.t + span.slots > q.horizon) break;
      if (run_is_clear(rules, table, span, rules.cell(n.cell), n.h, len, n.t)) {
        push(top.node, rules.index(prev), n.h, n.t + span.slots);
      }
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
  res.actions = actions_of(chain, rules, timing, q.start_yaw);
  res.found = true;
  res.arrival = chain.back().t;
  return res;
}

}  // namespace garcia::plan
