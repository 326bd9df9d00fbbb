#include "plan/space_time.h"

#include <algorithm>
#include <cmath>

#include "maps/occupancy.h"
#include "plan/planner.h"
#include "physics/motion_profile.h"

namespace garcia::plan {

namespace {

// Time at which the profile has covered `x` metres (bisection; the position is monotone).
double time_at(const MotionProfile& p, double x) {
  if (x <= 0) return 0;
  if (x >= p.distance()) return p.duration();
  double lo = 0, hi = p.duration();
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (p.position(mid) < x ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

MotionTiming::MotionTiming(double square, double speed, double accel, double slot_s)
    : square_(square), speed_(speed), accel_(accel), slot_s_(slot_s) {}

int MotionTiming::slots(double seconds) const {
  if (seconds <= 0) return 0;
  return static_cast<int>(std::ceil(seconds / slot_s_ - 1e-9));
}

double MotionTiming::move_seconds(double metres) const {
  return MotionProfile(std::abs(metres), speed_, accel_).duration();
}

double MotionTiming::pivot_seconds(double radians) const {
  return MotionProfile(std::abs(radians) * kPivotMetresPerRadian, speed_, accel_).duration();
}

const RunSpan& MotionTiming::run(int n, bool diagonal) const {
  auto it = runs_.find({n, diagonal});
  if (it != runs_.end()) return it->second;
  const double step = (diagonal ? std::sqrt(2.0) : 1.0) * square_;
  const MotionProfile p(n * step, speed_, accel_);
  RunSpan s;
  s.slots = std::max(1, slots(p.duration()));
  auto floor_slot = [&](double t) { return static_cast<int>(std::floor(t / slot_s_ + 1e-9)); };
  auto ceil_slot = [&](double t) { return std::min(s.slots, slots(t)); };
  for (int j = 0; j <= n; ++j) {  // cell j: while the centre is within one step of its centre
    const int begin = j == 0 ? 0 : floor_slot(time_at(p, (j - 1) * step));
    const int end = j == n ? s.slots : ceil_slot(time_at(p, (j + 1) * step));
    s.cell.emplace_back(begin, std::max(end, begin + 1));
  }
  for (int j = 0; j < n; ++j) {  // side cells of step j -> j+1: while between the two centres
    const int begin = floor_slot(time_at(p, j * step));
    const int end = j == n - 1 ? s.slots : ceil_slot(time_at(p, (j + 1) * step));
    s.side.emplace_back(begin, std::max(end, begin + 1));
  }
  return runs_.emplace(std::make_pair(n, diagonal), std::move(s)).first->second;
}

std::vector<Covered> MotionTiming::covered(const TimedAction& a) const {
  if (a.kind != TimedAction::Kind::kMove) return {{a.from, a.begin, a.end}};
  const int dr = maps::kMoveDRow[static_cast<size_t>(a.heading)];
  const int dc = maps::kMoveDCol[static_cast<size_t>(a.heading)];
  const bool diagonal = a.heading % 2 == 1;
  const RunSpan& span = run(a.cells, diagonal);
  std::vector<Covered> out;
  for (int j = 0; j <= a.cells; ++j) {
    const Cell c{a.from.row + j * dr, a.from.col + j * dc};
    out.push_back({c, a.begin + span.cell[static_cast<size_t>(j)].first,
                   a.begin + span.cell[static_cast<size_t>(j)].second});
    if (diagonal && j < a.cells) {
      const auto [b, e] = span.side[static_cast<size_t>(j)];
      out.push_back({{c.row + dr, c.col}, a.begin + b, a.begin + e});
      out.push_back({{c.row, c.col + dc}, a.begin + b, a.begin + e});
    }
  }
  return out;
}

}  // namespace garcia::plan
