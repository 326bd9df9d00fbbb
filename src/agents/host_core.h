// The host's logic (the thesis's AppController), without sockets or threads: it tracks robots
// from what they send (beacons with LOC), keeps the map and the targets, builds the CONTROL
// messages the menu or a script asks for, and runs a scenario script on clock ticks:
//   wait until every scripted robot has been heard (or wait_for_robots_s passes) ->
//   MAP by UDP broadcast -> LOC to each robot and TAR to every robot by TCP ->
//   begin_delay_s later BEGIN by UDP broadcast -> (resend_for_s > 0: every resend_interval_s
//   for resend_for_s, MAP, LOC, TAR and BEGIN again, by UDP and TCP, so a robot that lost
//   one of them gets it; robots ignore the copies: docs/protocol.md, "Loss") -> done.
// With control_over_tcp_too, MAP and BEGIN also go to each robot by TCP (as the menu's
// 'a' does), so that a lost broadcast cannot leave a robot out. HostController runs it on a
// thread over a net Endpoint; HostConsole drives it from the menu.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "agents/participant.h"
#include "core/sim_time.h"
#include "net/message.h"

namespace garcia::agents {

// A robot the host knows, in the order it was first heard (the thesis's robots vector).
struct TrackedRobot {
  std::string address;                // its IPv4
  net::Cell cell = kUnsetLocation;    // last known cell (9999 = unknown)
  net::Dir dir = net::Dir::kUnknown;  // last known facing ("u")
  SimNanos first_heard = 0;           // host time it was first heard
  SimNanos last_heard = 0;            // host time of its last message
  int beacons = 0;                    // beacons heard
};

// One robot's start in a script.
struct ScriptedRobot {
  std::string address;          // the robot to send LOC to
  net::Cell cell;               // its cell
  net::Dir dir = net::Dir::kN;  // its facing
};

// What a scripted host does.
struct HostScript {
  int rows = 10;                      // MAP rows (1..100)
  int cols = 8;                       // MAP cols (1..100)
  std::vector<ScriptedRobot> robots;  // LOC for each
  std::vector<net::Cell> targets;     // TAR for everyone
  double wait_for_robots_s = 30;      // give up waiting for beacons after this (host time)
  double begin_delay_s = 0.5;         // between LOC/TAR and BEGIN
  bool control_over_tcp_too = false;  // MAP and BEGIN also by TCP to each robot
  double resend_for_s = 0;            // repeat the setup and BEGIN this long (0: once, thesis)
  double resend_interval_s = 1.0;     // between repeats
};

// A mission's next round (docs/missions.md, on-idle): asked on every tick once the script has
// sent its BEGIN; returns the targets of a new round (sent as TAR to each robot, then BEGIN by
// UDP broadcast and TCP to each one tick later, so every robot has the TAR when BEGIN comes) or
// nullopt for no round now.
using RoundFeed = std::function<std::optional<std::vector<net::Cell>>(SimNanos now)>;

// on-change (docs/missions.md): asked on every tick before the round feed; true = interrupt the
// team now (STOP by UDP broadcast and by TCP to each robot; the next round follows from the
// round feed once the robots are idle).
using StopFeed = std::function<bool(SimNanos now)>;

enum class ScriptPhase { kNone, kWaitRobots, kSettle, kResend, kDone };  // where a script is

class HostCore final : public Participant {
 public:
  explicit HostCore(std::string address);  // throws std::invalid_argument if not dotted IPv4

  void start(SimNanos) override {}  // nothing until a command or a script
  void on_message(const net::Message& m, net::Transport via, SimNanos now) override;  // tracks
  void on_tick(SimNanos now) override;               // runs the script
  std::vector<Outgoing> take_outbox() override;      // messages queued since the last call
  net::ParseContext parse_context() const override;  // limits from the map it built
  bool finished() const override { return false; }   // the host runs until stopped
  // A command or the script threw inside the host thread: logged, the script is abandoned.
  void on_failure(const std::string& what, SimNanos now) noexcept override;

  // --- commands (the menu's, or a program's) ---
  // Validate, remember and queue; throw std::invalid_argument on bad input (off-map cells...).
  void build_map(int rows, int cols);  // 'b': MAP by UDP broadcast
  void set_robot_location(const std::string& address, net::Cell cell, net::Dir dir);  // LOC TCP
  void set_targets(const std::vector<net::Cell>& targets);  // TAR by TCP to every known robot
  void broadcast(net::Body body);                           // 'u': CONTROL by UDP broadcast
  void send_tcp(const std::string& to, net::Body body);     // 't': CONTROL by TCP to one robot
  void send_tcp_all(const net::Body& body);                 // 'a': CONTROL by TCP to each robot
  void run_script(HostScript script, SimNanos now);         // start a script (validated)
  void set_round_feed(RoundFeed feed) { feed_ = std::move(feed); }  // rounds after the script
  void set_stop_feed(StopFeed feed) { stop_feed_ = std::move(feed); }  // interrupts (on-change)
  // Autonomous missions: asked on every tick once the script is done; the targets it gives go
  // out as TAR to each scripted robot by TCP, with no BEGIN (the robots start rounds themselves).
  void set_tar_feed(RoundFeed feed) { tar_feed_ = std::move(feed); }

  const std::string& address() const { return address_; }              // own IPv4
  const std::vector<TrackedRobot>& robots() const { return robots_; }  // in discovery order
  int map_rows() const { return rows_; }                               // 0 until a map is built
  int map_cols() const { return cols_; }                               // 0 until a map is built
  const std::vector<net::Cell>& targets() const { return targets_; }   // as last set
  ScriptPhase script_phase() const { return phase_; }                  // kDone once BEGIN went out
  std::vector<std::string> missing_robots() const;  // scripted robots never heard
  int resends() const { return resends_; }          // setup + BEGIN repeats sent by the script
  int feed_rounds() const { return feed_rounds_; }  // rounds the feed started (TAR + BEGIN)

 private:
  TrackedRobot* find(const std::string& address);
  void check_cell(net::Cell c, const char* what) const;
  std::string address_;
  std::vector<TrackedRobot> robots_;
  int rows_ = 0, cols_ = 0;
  std::vector<net::Cell> targets_;
  std::vector<Outgoing> outbox_;
  HostScript script_;
  ScriptPhase phase_ = ScriptPhase::kNone;
  SimNanos phase_started_ = 0;
  SimNanos next_resend_ = 0;      // kResend: when to repeat next
  int resends_ = 0;               // repeats sent
  RoundFeed feed_;                // mission rounds after the script (empty: none)
  int feed_rounds_ = 0;           // rounds it started
  StopFeed stop_feed_;            // interrupts after the script (empty: none)
  int feed_stops_ = 0;            // STOPs it sent
  SimNanos begin_at_ = -1;        // a fed round's BEGIN is due then (-1: none due)
  void feed_round(SimNanos now);  // ask the feed; announce a round if it gives one
  RoundFeed tar_feed_;            // autonomous missions: TAR updates (empty: none)
  int tar_updates_ = 0;           // TARs it sent
  void feed_tar(SimNanos now);    // ask the TAR feed; send a TAR if it gives targets
  void send_setup_and_begin();    // one round of the script's messages, UDP and TCP
};

}  // namespace garcia::agents
