// Scene composition: one arena MJCF plus N copies of the Garcia template (models/garcia.xml),
// each with a name prefix ("r0/", "r1/", ...), composed in memory with tinyxml2 and loaded
// through an mjVFS (MuJoCo 2.2.2 has no attach/mjSpec and allows one <include>).
// Bad input (missing or invalid file, no grid, a robot outside the map, two robots in one
// cell, duplicate names) throws std::invalid_argument / std::runtime_error naming the problem.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "maps/grid.h"
#include "physics/mujoco_ptr.h"
#include "physics/robot_hardware.h"
#include "physics/wheel_motor.h"

namespace garcia {

// Where one robot starts.
struct RobotPlacement {
  std::string name;           // name prefix without '/', e.g. "r0"; empty = "r<index>"
  Cell cell;                  // start cell; the robot is put at its centre
  double yaw = maps::kYawNorth;     // start heading, radians (maps::kYawNorth = facing row 0)
  std::optional<Pose2> pose;  // if set, exact start pose instead of the cell centre (must lie
                              // inside the map; cell is then ignored)
};

// How the wheels are driven. Both run the same velocity servo with the model's gains.
enum class WheelDrive {
  kAppliedTorque,   // the World computes the servo torque (physics/wheel_motor.h): no actuators
  kMujocoActuators  // the model's <actuator> section, copied per robot (nu x nv moment matrix)
};

// What to compose.
struct SceneSpec {
  std::string arena = "thesis-10x8";   // arena name (models/arenas/<name>.xml, or open-RxC) or path
  std::vector<RobotPlacement> robots;  // one per robot
  std::string models_dir;              // empty = default_models_dir()
  double timestep = 0.005;             // physics step, seconds (written into <option>)
  int extra_contacts_per_robot = 1;    // average contacts per robot beyond its 3 ground ones
                                       // (walls, other robots): sizes nconmax and njmax
  WheelDrive wheels = WheelDrive::kAppliedTorque;  // wheel motors (same dynamics either way)
  int ghosts = 0;  // mocap stand-ins for robots of a neighbouring tile (physics/tile_set.h)
};

// Ids of one robot's parts in the compiled model.
struct RobotIds {
  std::string name;                   // prefix without '/'
  int body = -1;                      // root (chassis) body
  int qpos_adr = -1;                  // free joint's first qpos (x y z qw qx qy qz)
  int dof_adr = -1;                   // free joint's first dof
  int wheel_qpos[2] = {-1, -1};       // {left, right} hinge qpos address
  int wheel_dof[2] = {-1, -1};        // {left, right} hinge dof address
  int actuator[2] = {-1, -1};         // {left, right} velocity actuator; -1 = applied torque
  WheelMotorParams motor[2];          // {left, right} servo, from the template's actuators
  int chassis_geom = -1;              // the chassis box geom
  int ranger_site[kNumRangers] = {};  // sites in Ranger order
  int edge_site[2] = {-1, -1};        // {left, right} edge detector sites
  int geom_begin = 0, geom_end = 0;   // this robot's geoms are [geom_begin, geom_end)
  Pose2 start;                        // placement pose
};

// Ids of one ghost: a mocap body with a Garcia's chassis and ray-visible geoms and no dofs,
// posed each step where a robot of another tile is (physics/tile_set.h).
struct GhostIds {
  int body = -1;                     // the mocap body
  int mocap = -1;                    // its index in mjData::mocap_pos / mocap_quat
  int geom_begin = 0, geom_end = 0;  // its geoms are [geom_begin, geom_end)
};

// A compiled scene.
struct Scene {
  MjModelPtr model;              // the compiled model
  maps::GridSpec grid;                 // the arena's grid
  std::vector<RobotIds> robots;  // per robot, in placement order
  std::vector<GhostIds> ghosts;  // SceneSpec::ghosts of them, named g0, g1, ...
  std::string arena_name;        // arena file stem, e.g. "thesis-10x8"
  std::string xml;               // the composed MJCF (for debugging and tests)
};

std::string default_models_dir();  // $GARCIA_MODELS_DIR, else the source tree's models/
// The file of an arena given by name (models_dir/arenas/<name>.xml) or path; "" for a generated
// name (open-RxC, physics/generated_arena.h) with no file of that name. Throws on an unknown
// name, listing the known ones.
std::string resolve_arena_path(const std::string& arena, const std::string& models_dir);
maps::GridSpec read_arena_grid(const std::string& arena_path);  // the garcia_grid of an arena file
maps::GridSpec arena_grid(const std::string& arena,
                    const std::string& models_dir);  // same, for a name, path or generated name
std::string arena_stem(const std::string& arena,
                       const std::string& models_dir);  // file stem, or the generated name
// The placements with default names and poses filled in, checked against the arena's grid as
// build_scene checks them (throws on the first problem), without compiling anything.
std::vector<RobotPlacement> resolve_placements(const SceneSpec& spec);
std::string compose_scene_xml(const SceneSpec& spec, maps::GridSpec* grid_out);  // MJCF text
Scene build_scene(const SceneSpec& spec);                                  // compose and compile

}  // namespace garcia
