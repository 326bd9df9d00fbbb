#include "physics/contact_monitor.h"

#include <utility>

namespace garcia {

ContactMonitor::ContactMonitor(const mjModel* m, const std::vector<RobotIds>& robots, double gap_s,
                               double fall_drop)
    : m_(m),
      robots_(robots),
      gap_(from_seconds(gap_s)),
      fall_drop_(fall_drop),
      geom_robot_(m->ngeom, -1),
      fallen_(robots.size(), false) {
  for (size_t i = 0; i < robots.size(); ++i) {
    for (int g = robots[i].geom_begin; g < robots[i].geom_end; ++g) {
      geom_robot_[g] = static_cast<int>(i);
    }
  }
}

ContactMonitor::ContactMonitor(std::vector<std::string> names, double gap_s, double fall_drop)
    : m_(nullptr),
      gap_(from_seconds(gap_s)),
      fall_drop_(fall_drop),
      fallen_(names.size(), false),
      start_z_known_(names.size(), false) {
  for (std::string& n : names) {
    RobotIds r;
    r.name = std::move(n);
    robots_.push_back(std::move(r));
  }
  start_z_.assign(robots_.size(), 0.0);
}

void ContactMonitor::record(const mjModel* m, int a, int b, int gb, SimNanos now) {
  const int key = b >= 0 ? b : -1 - gb;
  auto [it, fresh] = last_seen_.emplace(std::make_pair(a, key), now);
  if (fresh || now - it->second > gap_) {
    CollisionEvent e;
    e.time = now;
    e.robot = a;
    e.other_robot = b;
    e.robot_name = robots_[static_cast<size_t>(a)].name;
    if (b >= 0) {
      e.other = robots_[static_cast<size_t>(b)].name;
    } else {
      const char* n = mj_id2name(m, mjOBJ_GEOM, gb);
      e.other = n != nullptr ? n : "geom " + std::to_string(gb);
    }
    collisions_.push_back(std::move(e));
  }
  it->second = now;
}

void ContactMonitor::scan_tile(const mjModel* m, const mjData* d, SimNanos now,
                               const std::vector<int>& geom_robot, const std::vector<char>& owned) {
  scan_contacts(m, d, now, geom_robot, &owned);
}

void ContactMonitor::scan_contacts(const mjModel* m, const mjData* d, SimNanos now,
                                   const std::vector<int>& geom_robot,
                                   const std::vector<char>* owned) {
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int a = geom_robot[con.geom1], b = geom_robot[con.geom2];
    int gb = con.geom2;
    if (a < 0 && b < 0) continue;
    if (a < 0 || (b >= 0 && b < a)) {
      std::swap(a, b);
      gb = con.geom1;
    }
    if (a == b) continue;
    // A tile reports a contact one of whose robots it owns (a ghost's is its owner's to see).
    if (owned != nullptr && !(*owned)[static_cast<size_t>(a)] &&
        (b < 0 || !(*owned)[static_cast<size_t>(b)])) {
      continue;
    }
    if (b < 0 && (m->geom_conaffinity[gb] & 2) != 0) continue;  // the ground
    record(m, a, b, gb, now);
  }
}

void ContactMonitor::observe_height(int robot, double z, SimNanos now) {
  const auto i = static_cast<size_t>(robot);
  if (!start_z_known_[i]) {
    start_z_known_[i] = true;
    start_z_[i] = z;
  }
  if (!fallen_[i] && z < start_z_[i] - fall_drop_) {
    fallen_[i] = true;
    falls_.push_back(FallEvent{now, robot, robots_[i].name});
  }
}

void ContactMonitor::scan(const mjData* d, SimNanos now) {
  if (start_z_.empty()) {
    for (const RobotIds& r : robots_) start_z_.push_back(d->xpos[3 * r.body + 2]);
  }
  scan_contacts(m_, d, now, geom_robot_, nullptr);
  for (size_t i = 0; i < robots_.size(); ++i) {
    if (fallen_[i]) continue;
    if (d->xpos[3 * robots_[i].body + 2] < start_z_[i] - fall_drop_) {
      fallen_[i] = true;
      falls_.push_back(FallEvent{now, static_cast<int>(i), robots_[i].name});
    }
  }
}

}  // namespace garcia
