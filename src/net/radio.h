// The radio medium of a run: decides, from the endpoints' positions at the time of sending,
// whether a message between two simulated nodes gets through (net/radio_model.h gives the
// models). Positions and sight lines come through two interfaces that know nothing of physics;
// the episode implements them (episode/radio_nodes.h). An endpoint with no position (outside
// the process: an external host, `arena agent`) is not filtered: its radio is real.
// Every draw is a hash of (seed, purpose, sender, receiver, transport, per-link sequence), as
// fault injection does, so the fate of a message never depends on thread timing.
// Thread-safe: const, and both interfaces must be safe to call from every endpoint's thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "core/sim_time.h"
#include "net/radio_model.h"
#include "net/transport.h"

namespace garcia::net {

struct RadioPoint {
  double x = 0;  // metres East (world frame)
  double y = 0;  // metres North
};

// Where each simulated node is now.
class PositionSource {
 public:
  virtual ~PositionSource() = default;
  // The node at `address` (host order), or nullopt when the address is not simulated here.
  virtual std::optional<RadioPoint> position(std::uint32_t address) const = 0;
};

// Whether static geometry stands between two points (the radio's antennas).
class SightLine {
 public:
  virtual ~SightLine() = default;
  virtual bool blocked(RadioPoint a, RadioPoint b) const = 0;  // a wall or obstacle in between
};

// Why the radio did not deliver a message.
enum class RadioLoss { kNone, kOutOfRange, kBlocked, kFaded, kOverCapacity };
// "out of range", "blocked by wall", "faded", "over capacity" ("" for kNone)
const char* radio_loss_name(RadioLoss l);

class Radio {
 public:
  // Checks the configuration (check_radio_config). `sight` may be null unless config.walls.
  // Neither pointer is owned; both must outlive the radio. Throws std::invalid_argument.
  Radio(RadioConfig config, const PositionSource* positions, const SightLine* sight);
  bool active() const { return active_; }                 // anything can be lost
  const RadioConfig& config() const { return config_; }  // as given
  bool simulated(std::uint32_t address) const;           // has a position (is filtered)
  // The fate of message `seq` (0-based per sender, receiver and transport) of `bytes` from
  // `from` to `to`, at the positions now. kNone when either end is not simulated.
  RadioLoss link(std::uint32_t from, std::uint32_t to, Transport t, std::uint64_t seq,
                 std::size_t bytes) const;

 private:
  RadioConfig config_;
  const PositionSource* positions_;
  const SightLine* sight_;
  bool active_ = false;
};

// A node's transmit window for Radio capacity: owned by one endpoint (one thread).
class RadioWindow {
 public:
  // Whether `bytes` sent at `now` fit `capacity_bps` over the 1 s window ending at `now` (this
  // message included); a message that fits is counted, one that does not is not.
  bool admit(SimNanos now, std::size_t bytes, double capacity_bps);

 private:
  std::deque<std::pair<SimNanos, std::size_t>> sent_;  // (time, bytes) inside the window
  std::uint64_t bytes_ = 0;                            // their sum
};

}  // namespace garcia::net
