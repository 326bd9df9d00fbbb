// Ground-truth events: collisions (robot-robot, robot-wall/obstacle contacts) and falls.
// A collision is recorded once per contact episode: a pair that touches again after being
// apart for at least `gap` seconds is a new collision. Ground contacts (geoms whose
// conaffinity has bit 2, i.e. floors and table tops) are not collisions. A fall is a robot
// whose body dropped more than `fall_drop` below its start height (off the table).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/sim_time.h"
#include "physics/scene_builder.h"

namespace garcia {

struct CollisionEvent {
  SimNanos time = 0;       // sim time of first contact of the episode
  int robot = -1;          // robot index (the lower one for robot-robot)
  int other_robot = -1;    // the other robot's index, or -1 for a wall/obstacle
  std::string robot_name;  // e.g. "r0"
  std::string other;       // the other robot's name, or the geom name ("wall_north")
};

struct FallEvent {
  SimNanos time = 0;       // sim time the drop was noticed
  int robot = -1;          // robot index
  std::string robot_name;  // e.g. "r3"
};

class ContactMonitor {
 public:
  ContactMonitor(const mjModel* m, const std::vector<RobotIds>& robots, double gap_s = 0.1,
                 double fall_drop = 0.05);
  // A tiled world's monitor: robots by name only; it reports through scan_tile and
  // observe_height, not scan.
  ContactMonitor(std::vector<std::string> names, double gap_s, double fall_drop);
  void scan(const mjData* d, SimNanos now);  // after each physics step: contacts and heights
  // One tile's contacts: `geom_robot` maps the tile model's geoms to robot indices (-1: not a
  // robot), `owned` says which robots the tile steps; a contact none of whose robots the tile
  // owns is another tile's to report. A pair seen by two tiles at once is one event.
  void scan_tile(const mjModel* m, const mjData* d, SimNanos now,
                 const std::vector<int>& geom_robot, const std::vector<char>& owned);
  void observe_height(int robot, double z, SimNanos now);  // a fall, from the owner's data
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }  // so far
  const std::vector<FallEvent>& falls() const { return falls_; }                 // so far
  bool fallen(int robot) const { return fallen_[static_cast<size_t>(robot)]; }   // has it fallen

 private:
  // The contacts of d (geoms mapped to robots by geom_robot), those with a robot in `owned`
  // only when it is given.
  void scan_contacts(const mjModel* m, const mjData* d, SimNanos now,
                     const std::vector<int>& geom_robot, const std::vector<char>* owned);
  // Records a contact of robot a with robot b (b >= 0) or static geom gb of model m.
  void record(const mjModel* m, int a, int b, int gb, SimNanos now);

  const mjModel* m_;                                   // the model (not owned; null tiled)
  std::vector<RobotIds> robots_;                       // ids per robot (names only, tiled)
  SimNanos gap_;                                       // episode separation
  double fall_drop_;                                   // metres below start height = fallen
  std::vector<int> geom_robot_;                        // geom -> robot index, or -1
  std::vector<double> start_z_;                        // per robot body height at the first scan
  std::vector<bool> fallen_;                           // per robot
  std::vector<bool> start_z_known_;                    // per robot, tiled: start_z_ is set
  std::map<std::pair<int, int>, SimNanos> last_seen_;  // (robot, other key) -> last contact
  std::vector<CollisionEvent> collisions_;             // recorded episodes
  std::vector<FallEvent> falls_;                       // recorded falls
};

}  // namespace garcia
