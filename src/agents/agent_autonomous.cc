// AgentCore: autonomous missions (docs/missions.md, "autonomous: the team drives the rounds").
// After its first round (the host's BEGIN) a robot needs no host: when a round ends it holds an
// arrived task for the task's service time, tells every known robot that it served the task
// (Q DONE) and that it is idle (Q IDLE, again with each beacon while idle), and drops the served
// cells from its targets. Once every known robot that is not silent has said IDLE since the
// round began, and targets are open, it starts the next round itself, as if BEGIN had come. In
// lockstep every robot sees the same IDLE messages in the same tick, so the team begins together
// and every robot's snapshot (targets, matrix rows) agrees.
#include <algorithm>

#include "agents/agent_core.h"
#include "core/log.h"

namespace garcia::agents {

double AgentCore::service_of(net::Cell cell) const {
  for (const TaskService& t : config_.task_service) {
    if (t.cell == cell) return t.service_s;
  }
  return 0;
}

void AgentCore::announce_done(net::Cell cell) {
  // The cell is served: off our own open targets too, as off every peer's.
  targets_.erase(std::remove(targets_.begin(), targets_.end(), cell), targets_.end());
  for (const auto& [addr, peer] : peers_) send_tcp(addr, net::QueryDone{cell});
  GARCIA_LOG(kInfo, "agent") << config_.address << ": served (" << cell.row << ", " << cell.col
                             << "): DONE";
}

bool AgentCore::team_idle(SimNanos now) const {
  return std::all_of(peers_.begin(), peers_.end(),
                     [&](const auto& p) { return p.second.idle || silent(p.second, now); });
}

void AgentCore::autonomous_round_began() {
  // Every peer must say IDLE again for the round after this one (this round's IDLEs are spent).
  for (auto& [addr, peer] : peers_) peer.idle = false;
  auto_.pending = false;
  auto_.done_cell.reset();
  auto_.idle_sent = -1;
  auto_.since_power_on = false;
}

void AgentCore::autonomous_round_ended(SimNanos now) {
  const Round& r = *round_;
  auto_.pending = true;
  auto_.ready_at = now;
  auto_.done_cell.reset();
  auto_.idle_sent = -1;
  // An arrived task is held for its service time first (as a route holds each of its tasks),
  // so the robot neither says DONE nor starts a round before the target counts as served.
  if (r.rec.outcome == "arrived" && r.target >= 0) {
    const net::Cell cell = r.targets.at(static_cast<std::size_t>(r.target));
    auto_.done_cell = cell;
    auto_.ready_at = now + from_seconds(service_of(cell) + kServeMarginS);
  }
}

void AgentCore::autonomous_power(bool on, SimNanos now) {
  auto_ = Autonomy{};
  // Back on: idle (its round ended "failed" when it went off); it says so at the next tick and
  // joins the next round, or the one its peers are running when their round traffic reaches it.
  if (on) {
    auto_.pending = true;
    auto_.ready_at = now;
    auto_.since_power_on = true;
  }
}

void AgentCore::autonomous_beacon() {
  // Repeated while idle, so a lost IDLE is made good and a robot heard of late learns it.
  if (phase_ != AgentPhase::kIdle || round_ || auto_.pending || auto_.idle_sent < 0) return;
  for (const auto& [addr, peer] : peers_) send_tcp(addr, net::QueryIdle{decisions_});
}

bool AgentCore::autonomous_message(const net::Message& m, SimNanos now) {
  Peer& peer = peers_.at(m.sender);
  if (std::holds_alternative<net::Beacon>(m.body) ||
      std::holds_alternative<net::QueryDone>(m.body) ||
      std::holds_alternative<net::QueryIdle>(m.body)) {
    peer.last_common = now;  // sent to every robot: the team agrees on when it was last heard
  }
  if (const auto* done = std::get_if<net::QueryDone>(&m.body)) {
    // Open targets are the last TAR minus the cells served since (anyone's, own included).
    targets_.erase(std::remove(targets_.begin(), targets_.end(), done->cell), targets_.end());
    return true;
  }
  if (const auto* idle = std::get_if<net::QueryIdle>(&m.body)) {
    if (idle->rounds >= peer.idle_rounds) {  // an older IDLE overtaken by a newer one: dropped
      peer.idle = true;
      peer.idle_rounds = idle->rounds;
    }
    return true;
  }
  // WHAT and WHERE come only from a robot collecting a round (PREF, XPREF and BID also answer
  // late queries of a round already run, so they tell nothing). One from a peer that had said
  // IDLE since our last round began means that peer has begun the next round: an idle robot
  // that missed an IDLE (or was just powered on) is pulled in, and the peer is no longer idle.
  const bool asks = std::holds_alternative<net::QueryWhat>(m.body) ||
                    std::holds_alternative<net::QueryWhere>(m.body);
  if (!asks) return false;
  const bool began_again = peer.idle || auto_.since_power_on;
  peer.idle = false;
  if (phase_ == AgentPhase::kIdle && !round_ && decisions_ > 0 && !auto_.pending && began_again &&
      setup_ready()) {
    GARCIA_LOG(kInfo, "agent") << config_.address << ": " << net::type_name(m.body) << " from "
                               << m.sender << " after its IDLE: joining its round";
    begin_round(now, true);
  }
  return false;  // the query itself is handled as usual
}

void AgentCore::autonomous_tick(SimNanos now) {
  if (phase_ != AgentPhase::kIdle || round_) return;
  if (auto_.pending) {
    if (now < auto_.ready_at) return;  // still holding the task it arrived on
    if (auto_.done_cell) announce_done(*auto_.done_cell);
    auto_.done_cell.reset();
    for (const auto& [addr, peer] : peers_) send_tcp(addr, net::QueryIdle{decisions_});
    auto_.pending = false;
    auto_.idle_sent = now;
    return;  // the peers hear it at the next tick: the team begins then, together
  }
  // The first round is the host's (BEGIN); a robot with no location or no open target waits.
  if (auto_.idle_sent < 0 || auto_.idle_sent >= now || decisions_ == 0 || !setup_ready()) return;
  if (!team_idle(now)) return;
  GARCIA_LOG(kInfo, "agent") << config_.address << ": the team is idle, " << targets_.size()
                             << " targets open: round " << decisions_ + 1 << " at "
                             << to_seconds(now) << " s";
  begin_round(now, false);
  round_->rec.trigger = "autonomous";
}

}  // namespace garcia::agents
