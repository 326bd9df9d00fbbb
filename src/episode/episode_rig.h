// The live parts of one episode and the run itself: the World (MuJoCo behind the clock gate),
// the message tap, the built-in host (unless external) and one RobotAgent thread per robot,
// all on the scenario's ports and addresses. run_episode (episode.h) builds a Rig, runs it with
// run_rig and reads it with collect_result (episode_collect.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "alloc/registry.h"
#include "agents/host_controller.h"
#include "agents/robot_agent.h"
#include "core/lockstep_gate.h"
#include "episode/episode.h"
#include "episode/mission_driver.h"
#include "episode/network_check.h"
#include "episode/radio_nodes.h"
#include "net/directory.h"
#include "net/tap.h"
#include "physics/world.h"

namespace garcia::episode {

// Everything of one run, in construction order; built from a checked scenario. Not movable:
// the directory and the threads hold pointers into it.
struct Rig {
  LockstepGate gate;                                        // lockstep or realtime pacing
  std::unique_ptr<World> world;                             // scene, bodies, trajectories
  net::InProcessDirectory directory;                        // loopback endpoint lookup
  std::unique_ptr<net::MessageTap> tap;                     // counters, messages.jsonl
  alloc::AllocatorRegistry registry;                        // the robots' allocators
  std::unique_ptr<EpisodeRadio> radio;                      // null: the perfect radio
  std::unique_ptr<agents::HostController> host;             // null with an external host
  std::vector<std::unique_ptr<agents::RobotAgent>> agents;  // one per scenario robot
  HostOptions host_options;                                 // from the scenario's network
  std::vector<std::string> addresses;                       // robot i's address
  agents::HostScript script;                                // MAP/LOC/TAR the host announces
  std::shared_ptr<const maps::OccupancyMap> occupancy;    // the arena's map, every robot's
  std::unique_ptr<MissionDriver> mission;                   // served targets, on-idle rounds

  // Builds the scene and every endpoint of `s` (models from `models_dir`); starts nothing.
  Rig(const Scenario& s, const EpisodeOptions& options, const std::string& models_dir);
  ~Rig();  // stops the threads first, then frees the rest
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
};

// How the run ended.
struct RigRun {
  bool completed = false;  // every robot idle after a decision (external: every robot quit;
                           // a mission with a replan policy: every target served or cancelled)
  // Ended before the time limit because every robot had finished (quit, failed for good, or
  // idle after a decision) and nothing else could happen, though the run did not complete as
  // above (e.g. the host's QUIT reached every robot before it decided). Then completed is true.
  bool all_finished = false;
  double wall_s = 0;  // wall time from the start of the threads to the end
};

// Starts the host and the agents, runs the world until done or the time limit (reporting
// progress through options.on_progress), then stops every thread and flushes the tap.
RigRun run_rig(Rig& rig, const Scenario& s, const EpisodeOptions& options);

}  // namespace garcia::episode
