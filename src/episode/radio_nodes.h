// The radio of an episode (net/radio.h, docs/radio.md): where each simulated node is -- every
// robot at its ground truth, refreshed by the World thread at each tick, so what a robot sends
// is judged at the positions of the time of sending; the built-in host at a fixed point -- and
// the arena's static geometry for sight lines (physics/static_sight.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "episode/scenario.h"
#include "net/radio.h"
#include "physics/static_sight.h"
#include "physics/world.h"

namespace garcia::episode {

class RadioNodes final : public net::PositionSource {
 public:
  // Robot i at robot_addresses[i]; the host (if `host_address` is not empty) fixed at `host_at`.
  RadioNodes(const std::vector<std::string>& robot_addresses, const std::string& host_address,
             net::RadioPoint host_at);
  void update(const World& w);  // World thread (agents parked): every robot's ground truth now
  std::optional<net::RadioPoint> position(std::uint32_t address) const override;  // any thread

 private:
  std::unordered_map<std::uint32_t, int> index_;  // address -> robot index (-1: the host)
  net::RadioPoint host_;                          // the host's fixed point
  mutable std::shared_mutex mutex_;               // guards robots_
  std::vector<net::RadioPoint> robots_;           // robot i's position at the last update
};

// The arena's walls and obstacles between two nodes, at the antennas' height.
class WallSight final : public net::SightLine {
 public:
  WallSight(const mjModel* m, const mjData* d, double z) : sight_(m, d, z) {}
  bool blocked(net::RadioPoint a, net::RadioPoint b) const override {
    return sight_.blocked(a.x, a.y, b.x, b.y);
  }

 private:
  StaticSight sight_;  // copied static geometry: no mjData is read while the World steps
};

// Everything one run's radio needs, owned together.
struct EpisodeRadio {
  std::unique_ptr<RadioNodes> nodes;  // positions
  std::unique_ptr<WallSight> sight;   // null unless walls
  std::unique_ptr<net::Radio> radio;  // the medium the endpoints consult
};

// The host's radio point: radio.host_cell's centre, or the middle of the map's south edge.
net::RadioPoint host_radio_point(const Scenario& s, const maps::GridSpec& g);
// The scenario's radio for `world` (nodes placed at their start), or null when it is perfect
// (then no endpoint is given a radio and nothing is judged). `host_address` empty: no host node.
std::unique_ptr<EpisodeRadio> make_episode_radio(const Scenario& s, const World& world,
                                                 const std::vector<std::string>& robot_addresses,
                                                 const std::string& host_address);

}  // namespace garcia::episode
