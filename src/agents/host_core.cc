#include "agents/host_core.h"

#include <algorithm>
#include <stdexcept>

#include "core/log.h"
#include "net/address.h"

namespace garcia::agents {

HostCore::HostCore(std::string address) : address_(std::move(address)) {
  if (!net::parse_ipv4(address_)) {
    throw std::invalid_argument("host: address '" + address_ +
                                "' is not a dotted IPv4 address (e.g. 127.0.0.2)");
  }
}

TrackedRobot* HostCore::find(const std::string& address) {
  for (auto& r : robots_) {
    if (r.address == address) return &r;
  }
  return nullptr;
}

void HostCore::on_message(const net::Message& m, net::Transport, SimNanos now) {
  if (m.sender == address_ || net::is_control(m.body)) return;  // IGNORE_SELF_BC; other hosts
  TrackedRobot* r = find(m.sender);
  if (r == nullptr) {  // UDPMsgHandler(): a robot heard for the first time
    robots_.push_back(TrackedRobot{m.sender, kUnsetLocation, net::Dir::kUnknown, now, now, 0});
    r = &robots_.back();
    GARCIA_LOG(kInfo, "host") << "robot " << m.sender << " heard";
  }
  r->last_heard = now;
  if (auto* b = std::get_if<net::Beacon>(&m.body)) {
    ++r->beacons;
    if (b->loc) {
      r->cell = b->loc->cell;
      r->dir = b->loc->dir;
    }
  }
}

std::vector<Outgoing> HostCore::take_outbox() {
  std::vector<Outgoing> out;
  out.swap(outbox_);
  return out;
}

void HostCore::check_cell(net::Cell c, const char* what) const {
  if (rows_ < 1 || cols_ < 1) {
    throw std::invalid_argument(std::string("no valid map exists: build one before setting ") +
                                what);
  }
  if (c.row < 0 || c.row >= rows_ || c.col < 0 || c.col >= cols_) {
    throw std::invalid_argument(std::string(what) + " " + std::to_string(c.row) + "-" +
                                std::to_string(c.col) + " is outside the " + std::to_string(rows_) +
                                " x " + std::to_string(cols_) + " map");
  }
}

void HostCore::build_map(int rows, int cols) {
  if (rows < 1 || cols < 1 || rows > net::kMaxRowsCols || cols > net::kMaxRowsCols) {
    throw std::invalid_argument("map size " + std::to_string(rows) + " x " + std::to_string(cols) +
                                " is not within 1..100 x 1..100");
  }
  rows_ = rows;
  cols_ = cols;
  broadcast(net::ControlMap{rows, cols});
}

void HostCore::set_robot_location(const std::string& address, net::Cell cell, net::Dir dir) {
  check_cell(cell, "robot location");
  if (TrackedRobot* r = find(address)) {
    r->cell = cell;
    r->dir = dir;
  }
  send_tcp(address, net::ControlLoc{cell, dir});
}

void HostCore::set_targets(const std::vector<net::Cell>& targets) {
  for (const auto& t : targets) check_cell(t, "target");
  targets_ = targets;
  if (!targets_.empty()) send_tcp_all(net::ControlTar{targets_});
}

void HostCore::broadcast(net::Body body) {
  outbox_.push_back(Outgoing{net::Transport::kUdp, "", net::Message{address_, std::move(body)}});
}

void HostCore::send_tcp(const std::string& to, net::Body body) {
  outbox_.push_back(Outgoing{net::Transport::kTcp, to, net::Message{address_, std::move(body)}});
}

void HostCore::send_tcp_all(const net::Body& body) {
  for (const auto& r : robots_) send_tcp(r.address, body);
}

std::vector<std::string> HostCore::missing_robots() const {
  std::vector<std::string> out;
  for (const auto& s : script_.robots) {
    bool heard = std::any_of(robots_.begin(), robots_.end(),
                             [&](const TrackedRobot& r) { return r.address == s.address; });
    if (!heard) out.push_back(s.address);
  }
  return out;
}

void HostCore::run_script(HostScript script, SimNanos now) {
  if (script.rows < 1 || script.cols < 1 || script.rows > net::kMaxRowsCols ||
      script.cols > net::kMaxRowsCols) {
    throw std::invalid_argument("script: map size must be within 1..100 x 1..100");
  }
  for (const auto& r : script.robots) {
    if (!net::parse_ipv4(r.address)) {
      throw std::invalid_argument("script: robot address '" + r.address + "' is not IPv4");
    }
    if (r.cell.row < 0 || r.cell.row >= script.rows || r.cell.col < 0 ||
        r.cell.col >= script.cols) {
      throw std::invalid_argument("script: robot " + r.address + " starts off the map");
    }
  }
  for (const auto& t : script.targets) {
    if (t.row < 0 || t.row >= script.rows || t.col < 0 || t.col >= script.cols) {
      throw std::invalid_argument("script: target " + std::to_string(t.row) + "-" +
                                  std::to_string(t.col) + " is off the map");
    }
  }
  script_ = std::move(script);
  phase_ = ScriptPhase::kWaitRobots;
  phase_started_ = now;
}

void HostCore::send_setup_and_begin() {
  broadcast(net::ControlMap{rows_, cols_});
  for (const auto& r : script_.robots) {
    send_tcp(r.address, net::ControlMap{rows_, cols_});
    send_tcp(r.address, net::ControlLoc{r.cell, r.dir});
    if (!script_.targets.empty()) send_tcp(r.address, net::ControlTar{script_.targets});
    send_tcp(r.address, net::ControlBegin{});
  }
  broadcast(net::ControlBegin{});
}

net::ParseContext HostCore::parse_context() const {
  net::ParseContext ctx;
  ctx.map_rows = rows_;
  ctx.map_cols = cols_;
  return ctx;
}

void HostCore::on_failure(const std::string& what, SimNanos) noexcept {
  try {
    GARCIA_LOG(kError, "host") << "script abandoned: " << what;
    phase_ = ScriptPhase::kNone;
  } catch (...) {
    // Logging failed too; the host goes on tracking robots.
  }
}

void HostCore::feed_round(SimNanos now) {
  if (begin_at_ < 0 && stop_feed_ && stop_feed_(now)) {
    // Both ways, as BEGIN: one lost datagram must not leave a robot driving on.
    broadcast(net::ControlStop{});
    for (const auto& r : script_.robots) send_tcp(r.address, net::ControlStop{});
    ++feed_stops_;
    GARCIA_LOG(kInfo, "host") << "STOP " << feed_stops_ << " at " << to_seconds(now)
                              << " s: the mission changed";
    return;
  }
  if (!feed_) return;
  if (begin_at_ >= 0) {
    if (now < begin_at_) return;
    broadcast(net::ControlBegin{});
    for (const auto& r : script_.robots) send_tcp(r.address, net::ControlBegin{});
    begin_at_ = -1;
    GARCIA_LOG(kInfo, "host") << "round " << feed_rounds_ + 1 << ": BEGIN at " << to_seconds(now)
                              << " s";
    return;
  }
  const std::optional<std::vector<net::Cell>> targets = feed_(now);
  if (!targets) return;
  for (const auto& t : *targets) check_cell(t, "target");
  targets_ = *targets;
  // TAR to each scripted robot now; BEGIN at the next tick, both ways, so one lost datagram
  // cannot leave a robot out of the round.
  for (const auto& r : script_.robots) {
    if (!targets_.empty()) send_tcp(r.address, net::ControlTar{targets_});
  }
  ++feed_rounds_;
  begin_at_ = now + 1;
  GARCIA_LOG(kInfo, "host") << "round " << feed_rounds_ + 1 << ": TAR of " << targets_.size()
                            << " targets at " << to_seconds(now) << " s";
}

void HostCore::feed_tar(SimNanos now) {
  if (!tar_feed_) return;
  const std::optional<std::vector<net::Cell>> targets = tar_feed_(now);
  if (!targets || targets->empty()) return;  // a TAR names at least one target
  for (const auto& t : *targets) check_cell(t, "target");
  targets_ = *targets;
  for (const auto& r : script_.robots) send_tcp(r.address, net::ControlTar{targets_});
  ++tar_updates_;
  GARCIA_LOG(kInfo, "host") << "TAR of " << targets_.size() << " targets at " << to_seconds(now)
                            << " s (no BEGIN: the robots start rounds themselves)";
}

void HostCore::on_tick(SimNanos now) {
  switch (phase_) {
    case ScriptPhase::kNone:
      return;
    case ScriptPhase::kDone:
      feed_round(now);
      feed_tar(now);
      return;
    case ScriptPhase::kWaitRobots: {
      std::vector<std::string> missing = missing_robots();
      if (!missing.empty() && now < phase_started_ + from_seconds(script_.wait_for_robots_s)) {
        return;
      }
      for (const auto& a : missing) {
        GARCIA_LOG(kWarn, "host") << "robot " << a << " not heard after "
                                  << script_.wait_for_robots_s << " s; sending it its setup anyway";
      }
      build_map(script_.rows, script_.cols);
      for (const auto& r : script_.robots) {
        if (script_.control_over_tcp_too) send_tcp(r.address, net::ControlMap{rows_, cols_});
        set_robot_location(r.address, r.cell, r.dir);
        if (!script_.targets.empty()) send_tcp(r.address, net::ControlTar{script_.targets});
      }
      targets_ = script_.targets;
      phase_ = ScriptPhase::kSettle;
      phase_started_ = now;
      return;
    }
    case ScriptPhase::kSettle:
      if (now < phase_started_ + from_seconds(script_.begin_delay_s)) return;
      broadcast(net::ControlBegin{});
      if (script_.control_over_tcp_too) {
        for (const auto& r : script_.robots) send_tcp(r.address, net::ControlBegin{});
      }
      GARCIA_LOG(kInfo, "host") << "BEGIN sent at " << to_seconds(now) << " s";
      phase_ = script_.resend_for_s > 0 ? ScriptPhase::kResend : ScriptPhase::kDone;
      phase_started_ = now;
      next_resend_ = now + from_seconds(script_.resend_interval_s);
      return;
    case ScriptPhase::kResend:
      if (now >= phase_started_ + from_seconds(script_.resend_for_s)) {
        phase_ = ScriptPhase::kDone;
        feed_round(now);
        feed_tar(now);
        return;
      }
      if (now < next_resend_) return;
      send_setup_and_begin();
      ++resends_;
      next_resend_ = now + from_seconds(script_.resend_interval_s);
      return;
  }
}

}  // namespace garcia::agents
