// AgentCore: construction, message handling, beacons and host commands. The round's common
// part (WHERE, PREF, WHAT) is in agent_round.cc, the decision in the robot's strategy
// (agents/strategy_registry.h), the motion and its sensor reactions in agent_motion.cc.
#include <algorithm>
#include <stdexcept>

#include "agents/agent_core.h"
#include "agents/strategy_registry.h"
#include "maps/compass.h"
#include "core/log.h"
#include "net/address.h"

namespace garcia::agents {

const char* phase_name(AgentPhase p) {
  switch (p) {
    case AgentPhase::kIdle:
      return "idle";
    case AgentPhase::kWaitSetup:
      return "wait-setup";
    case AgentPhase::kWaitLocations:
      return "wait-locations";
    case AgentPhase::kWaitPrefs:
      return "wait-prefs";
    case AgentPhase::kRounds:
      return "rounds";
    case AgentPhase::kMoving:
      return "moving";
    case AgentPhase::kStopping:
      return "stopping";
    case AgentPhase::kServing:
      return "serving";
    case AgentPhase::kQuit:
      return "quit";
  }
  return "?";
}

AgentCore::AgentCore(AgentConfig config, const alloc::AllocatorRegistry& registry,
                     RobotHardware& body, Rng rng)
    : AgentCore(std::move(config), registry, body, rng, nullptr) {}

AgentCore::AgentCore(AgentConfig config, const alloc::AllocatorRegistry& registry,
                     RobotHardware& body, Rng rng, std::unique_ptr<plan::Planner> planner)
    : config_(std::move(config)),
      registry_(registry),
      body_(body),
      beacon_rng_(rng.fork(1)),
      tiebreak_rng_(rng.fork(2)),
      reaction_rng_(rng.fork(3)) {
  if (!net::parse_ipv4(config_.address)) {
    throw std::invalid_argument("agent: address '" + config_.address +
                                "' is not a dotted IPv4 address (e.g. 127.0.0.10)");
  }
  if (!(config_.beacon_min_s > 0) || config_.beacon_max_s < config_.beacon_min_s) {
    throw std::invalid_argument("agent: beacon interval must satisfy 0 < min <= max (got " +
                                std::to_string(config_.beacon_min_s) + ".." +
                                std::to_string(config_.beacon_max_s) + " s)");
  }
  if (!(config_.query_interval_s > 0) || !(config_.answer_timeout_s > 0)) {
    throw std::invalid_argument("agent: query interval and answer timeout must be > 0 s");
  }
  // The strategy builds its allocator once now, so that bad parameters fail here, not in the
  // middle of a round.
  strategy_ = StrategyRegistry::global().make(config_, registry_);
  const MotionReaction& mr = config_.reaction;
  if (!(mr.front_threshold_m >= 0) || !(mr.backoff_min_s >= 0) ||
      mr.backoff_max_s < mr.backoff_min_s || !(mr.blocked_for_s >= 0) || mr.max_replans < 0) {
    throw std::invalid_argument(
        "agent: reaction needs front_threshold_m >= 0, 0 <= backoff_min_s <= backoff_max_s, "
        "blocked_for_s >= 0 and max_replans >= 0");
  }
  planner_ = planner ? std::move(planner) : plan::make_planner(config_.planner);
  motion_ = std::make_unique<MotionController>(config_, body_, *planner_, reaction_rng_);
  result_.address = config_.address;
  result_.name = config_.name;
  // A neighbour stays one for two of its longest beacon intervals: a beacon may be lost.
  if (config_.vfc) relay_ = std::make_unique<VfcRelay>(config_.address, 2 * config_.beacon_max_s + 1);
}

AgentCore::~AgentCore() = default;

void AgentCore::start(SimNanos now) {
  beacon(now);  // the listing's broadcast thread beacons at once, then sleeps
}

std::vector<Outgoing> AgentCore::take_outbox() {
  std::vector<Outgoing> out;
  out.swap(outbox_);
  return out;
}

std::optional<net::ControlLoc> AgentCore::own_location() const {
  return loc_;
}

std::vector<std::string> AgentCore::known_robots() const {
  std::vector<std::string> out;
  for (const auto& [addr, peer] : peers_) out.push_back(addr);
  std::sort(out.begin(), out.end(), net::address_less);
  return out;
}

void AgentCore::send_tcp(const std::string& to, net::Body body) {
  outbox_.push_back(
      Outgoing{net::Transport::kTcp, to, net::Message{config_.address, std::move(body)}});
}

void AgentCore::send_udp(net::Body body) {
  outbox_.push_back(
      Outgoing{net::Transport::kUdp, "", net::Message{config_.address, std::move(body)}});
}

void AgentCore::beacon(SimNanos now) {
  net::Beacon b;
  if (loc_) b.loc = *loc_;
  send_udp(b);
  ++result_.beacons_sent;
  if (relay_) announce_vfc(now, true);
  if (config_.autonomous()) autonomous_beacon();
  next_beacon_ =
      now + from_seconds(beacon_rng_.uniform(config_.beacon_min_s, config_.beacon_max_s));
}

void AgentCore::learn(const std::string& address, SimNanos now) {
  auto [it, inserted] = peers_.try_emplace(address);
  it->second.last_heard = now;
  if (!inserted) return;
  it->second.first_heard = now;
  it->second.order = learned_++;
  // Kept sorted by insertion (known_robots() sorts the whole list: N times N log N parses).
  std::vector<std::string>& known = result_.known_robots;
  known.insert(std::upper_bound(known.begin(), known.end(), address, net::address_less), address);
  GARCIA_LOG(kDebug, "agent") << config_.address << ": learned of robot " << address;
  // A robot heard of while waiting for PREFs gets ours too, so it can count us (docs/protocol.md:
  // PREF goes to every known robot).
  if (round_ && phase_ == AgentPhase::kWaitPrefs && own_pref_) send_tcp(address, *own_pref_);
}

void AgentCore::on_message(const net::Message& m, net::Transport via, SimNanos now) {
  if (finished() || !powered_) return;
  if (m.sender == config_.address) return;  // our own broadcast coming back
  ++result_.messages_handled;
  if (net::is_control(m.body)) {
    handle_control(m, now);
  } else if (const auto* relay = std::get_if<net::QueryRelay>(&m.body)) {
    handle_relay(m, *relay, now);
  } else {
    learn(m.sender, now);
    if (relay_) {
      relay_->heard(m.sender, now);
      if (const auto* v = std::get_if<net::QueryVfc>(&m.body)) relay_->announced(m.sender, v->vfc);
      announce_vfc(now, false);
    }
    handle_robot(m, now);
    if (relay_) pass_on(m, 1, m.sender, now);
  }
  (void)via;
  advance(now);
}

void AgentCore::handle_control(const net::Message& m, SimNanos now) {
  // A host repeating its setup under loss sends the same MAP, LOC and TAR again: those copies
  // change nothing (a LOC equal to the last one is not applied again, so a moving robot is not
  // put back on its start cell) and do not make the next BEGIN a new decision.
  if (auto* map = std::get_if<net::ControlMap>(&m.body)) {
    map_rows_ = map->rows;
    map_cols_ = map->cols;
  } else if (auto* loc = std::get_if<net::ControlLoc>(&m.body)) {
    if (host_loc_ && *host_loc_ == *loc) return;
    host_loc_ = *loc;
    apply_host_location(*loc);
  } else if (auto* tar = std::get_if<net::ControlTar>(&m.body)) {
    targets_ = tar->targets;
  } else if (std::holds_alternative<net::ControlBegin>(m.body)) {
    if (phase_ != AgentPhase::kIdle) {
      GARCIA_LOG(kDebug, "agent") << config_.address << ": BEGIN ignored while "
                                  << phase_name(phase_);
      return;
    }
    if (is_repeated_begin(now)) {
      GARCIA_LOG(kDebug, "agent") << config_.address << ": repeated BEGIN ignored";
      return;
    }
    begin_round(now, false);
  } else if (std::holds_alternative<net::ControlStop>(m.body)) {
    stop(now);
  } else if (std::holds_alternative<net::ControlQuit>(m.body)) {
    body_.flush();
    if (round_) end_round("quit", "QUIT from the host", now);
    phase_ = AgentPhase::kQuit;
    result_.quit = true;
    result_.quit_s = to_seconds(now);
    result_.quit_from = m.sender;
  }
}

AgentCore::Setup AgentCore::current_setup() const {
  return Setup{map_rows_, map_cols_, targets_, host_loc_};
}

bool AgentCore::is_repeated_begin(SimNanos now) const {
  // Only a round that ran to its end (arrived, no target) is repeated by a copy: after STOP or
  // a failure, a BEGIN means "decide again".
  if (result_.decisions.empty()) return false;
  const std::string& last = result_.decisions.back().outcome;
  if (last != "arrived" && last != "no-target" && last != "off-target") return false;
  return last_begin_ >= 0 && last_setup_ && *last_setup_ == current_setup() &&
         now - last_begin_ <= from_seconds(config_.repeat_begin_window_s);
}

void AgentCore::begin_round(SimNanos now, bool pulled_in, const char* trigger) {
  round_ = std::make_unique<Round>();
  round_->rec.index = decisions_++;
  round_->rec.allocator = config_.allocator;
  round_->rec.distributed = strategy_->distributed();
  round_->rec.begin_s = to_seconds(now);
  round_->rec.pulled_in = pulled_in;
  round_->rec.trigger = trigger ? trigger : pulled_in ? "pulled-in" : "begin";
  round_->wall_begin = std::chrono::steady_clock::now();
  round_->rec.begin_wall_s =
      std::chrono::duration<double>(round_->wall_begin.time_since_epoch()).count();
  round_->phase_started = now;
  last_begin_ = now;
  phase_ = AgentPhase::kWaitSetup;
  motion_->reset();  // a round's motion starts from nothing
  strategy_->round_began(*this);
  if (config_.autonomous()) autonomous_round_began();
}

void AgentCore::handle_robot(const net::Message& m, SimNanos now) {
  // A robot that missed BEGIN (lost) learns that the first round has begun when a peer asks
  // for its preferences or sends its own: it joins as if BEGIN had come. Only before its first
  // decision: later, a late query belongs to a round it has already finished.
  const bool round_traffic = std::holds_alternative<net::QueryWhat>(m.body) ||
                             std::holds_alternative<net::QueryPref>(m.body) ||
                             std::holds_alternative<net::QueryIterPref>(m.body) ||
                             std::holds_alternative<net::QueryBid>(m.body);
  if (config_.autonomous() && autonomous_message(m, now)) return;  // DONE, IDLE; pulls it in
  if (round_traffic && phase_ == AgentPhase::kIdle && decisions_ == 0) {
    GARCIA_LOG(kInfo, "agent") << config_.address << ": " << net::type_name(m.body) << " from "
                               << m.sender << " before any BEGIN: joining the round";
    begin_round(now, true);
  }
  Peer& peer = peers_.at(m.sender);
  if (auto* b = std::get_if<net::Beacon>(&m.body)) {
    if (b->loc) peer.loc = *b->loc;
  } else if (std::holds_alternative<net::QueryWhere>(m.body)) {
    if (loc_) send_tcp(m.sender, net::QueryLoc{loc_->cell, loc_->dir});
  } else if (std::holds_alternative<net::QueryWhat>(m.body)) {
    // A peer still deciding that lost our PREF asks again after we have finished: answer with
    // the PREF we decided on, or it would leave us out after its answer timeout and derive
    // another assignment. (Rounds carry no id yet: a WHAT of a later round we have not begun
    // would get this one; the peer's matrix check refuses a PREF of the wrong size.)
    if (own_pref_) {
      send_tcp(m.sender, *own_pref_);
    } else if (phase_ == AgentPhase::kIdle && last_pref_) {
      send_tcp(m.sender, *last_pref_);
    }
  } else if (auto* l = std::get_if<net::QueryLoc>(&m.body)) {
    peer.loc = net::ControlLoc{l->cell, l->dir};
  } else if (auto* p = std::get_if<net::QueryPref>(&m.body)) {
    // A PREF that comes when no decision is collecting them (a late answer to a WHAT of the
    // round just decided) would be taken for the next round's when that one has as many
    // targets: dropped. A peer of a round we have not begun yet is asked again by WHAT.
    const bool collecting = phase_ == AgentPhase::kWaitSetup ||
                            phase_ == AgentPhase::kWaitLocations ||
                            phase_ == AgentPhase::kWaitPrefs || phase_ == AgentPhase::kRounds;
    if (collecting) {
      peer.set_pref(p->entries);
      peer.pref_hops = inbound_hops_;
    } else {
      GARCIA_LOG(kDebug, "agent") << config_.address << ": PREF from " << m.sender
                                  << " ignored while " << phase_name(phase_);
    }
  } else {
    strategy_->on_message(*this, m, now);  // XPREF, BID and what else the strategy speaks
  }
}

void AgentCore::apply_host_location(const net::ControlLoc& loc) {
  if (phase_ == AgentPhase::kMoving || phase_ == AgentPhase::kStopping) {
    pending_loc_ = loc;  // placing a body in mid-motion would fight the behaviours
    return;
  }
  loc_ = loc;
  result_.final_cell = loc.cell;
  result_.final_dir = loc.dir;
  maps::Point2 c = config_.grid.cell_center(loc.cell.row, loc.cell.col);
  Pose2 pose{c.x, c.y, maps::dir_to_yaw(loc.dir)};
  if (!body_.place(pose)) body_.reset_odometry(pose);  // a real body: the host is its GPS
}

void AgentCore::stop(SimNanos now) {
  body_.flush();
  redirect_.reset();  // the host's STOP wins over a consensus redirect
  if (!round_) return;
  if (phase_ == AgentPhase::kMoving) {
    phase_ = AgentPhase::kStopping;
    return;
  }
  if (phase_ == AgentPhase::kServing) {
    end_round("stopped", "STOP while holding a task of its route", now);
  } else if (phase_ != AgentPhase::kStopping) {
    end_round("stopped", "STOP before moving", now);
  }
}

net::ParseContext AgentCore::parse_context() const {
  // Limits follow the host's MAP. No target-count limit: the auction's BID may name a dummy
  // target beyond the real ones, and the round checks PREF / XPREF rows itself.
  net::ParseContext ctx;
  ctx.map_rows = map_rows_;
  ctx.map_cols = map_cols_;
  return ctx;
}

void AgentCore::on_failure(const std::string& what, SimNanos now) noexcept {
  try {
    body_.flush();  // whatever the failed step queued must not run
    if (round_) {
      end_round("failed", what, now);  // back to idle (kQuit stays): waits for the next BEGIN
    } else {
      GARCIA_LOG(kError, "agent") << config_.address << ": outside a round: " << what;
    }
  } catch (...) {
    // Nothing more can be recorded; the thread goes on answering queries.
  }
}

TickNeed AgentCore::tick_need() const {
  // Mirrors on_tick(): what it would do at a tick, given no message comes before it.
  if (finished() || !powered_) return TickNeed{kNoTickNeeded, false};  // power_on wakes it
  // The strategy's own timer (consensus broadcasts) or the next beacon, whichever is first.
  const SimNanos timer = std::min(next_beacon_, strategy_->wake_at());
  if (!round_) return TickNeed{timer, false};  // advance() has nothing to do
  const bool open_loop = (phase_ == AgentPhase::kMoving || phase_ == AgentPhase::kStopping) &&
                         motion_->waiting_on_body();
  // finish_motion() only takes the body's results and waits for the queued ones.
  if (open_loop) return TickNeed{timer, true};
  return TickNeed{};
}

void AgentCore::on_tick(SimNanos now) {
  if (finished() || !powered_) return;
  if (now >= next_beacon_) beacon(now);
  if (config_.autonomous()) autonomous_tick(now);
  strategy_->tick(*this, now);
  advance(now);
}

void AgentCore::power_off(SimNanos now) {
  if (!powered_ || finished()) return;
  body_.flush();
  if (round_) end_round("failed", "powered off (fail event)", now);
  outbox_.clear();  // what it had not sent yet never leaves
  pending_loc_.reset();
  powered_ = false;
  if (config_.autonomous()) autonomous_power(false, now);
  GARCIA_LOG(kInfo, "agent") << config_.address << ": powered off at " << to_seconds(now) << " s";
}

void AgentCore::power_on(SimNanos now) {
  if (powered_ || finished()) return;
  powered_ = true;
  const Pose2 odo = body_.odometry();
  const Cell c = config_.grid.cell_of(odo.x, odo.y);
  maps::GridSpec map = config_.grid;
  if (map_rows_ > 0) map.rows = map_rows_;
  if (map_cols_ > 0) map.cols = map_cols_;
  if (map.contains(c)) {
    loc_ = net::ControlLoc{net::Cell{c.row, c.col}, maps::yaw_to_dir(odo.yaw)};
    result_.final_cell = loc_->cell;
    result_.final_dir = loc_->dir;
  }
  if (config_.autonomous()) autonomous_power(true, now);
  beacon(now);  // the others learn it is back (and where) from this
  GARCIA_LOG(kInfo, "agent") << config_.address << ": powered on at " << to_seconds(now) << " s";
}

void AgentCore::end_round(const std::string& outcome, const std::string& detail, SimNanos now) {
  if (!round_) return;
  round_->rec.outcome = outcome;
  round_->rec.detail = detail;
  GARCIA_LOG(kInfo, "agent") << config_.address << ": decision " << round_->rec.index << " "
                             << outcome << (detail.empty() ? "" : ": ") << detail << " at "
                             << to_seconds(now) << " s";
  result_.decisions.push_back(round_->rec);
  if (config_.autonomous()) autonomous_round_ended(now);
  // ResetAllRobotsPrefs(.., true): the next decision starts from fresh preferences.
  for (auto& [addr, peer] : peers_) peer.set_pref(std::nullopt);
  strategy_->round_ended(*this);
  if (own_pref_) last_pref_ = own_pref_;
  own_pref_.reset();
  round_.reset();
  if (phase_ != AgentPhase::kQuit) phase_ = AgentPhase::kIdle;
}

void AgentCore::reset_motion() {
  motion_->reset();
}

void AgentCore::task_served(net::Cell cell) {
  if (config_.autonomous()) announce_done(cell);
}

const std::vector<double>* AgentCore::peer_row(const Peer& peer, int m) const {
  if (!peer.pref()) return nullptr;
  if (peer.row_for_ != m) {
    peer.row_for_ = m;
    peer.row_ = strategy_->pref_row(*peer.pref(), m);
  }
  return peer.row_ ? &*peer.row_ : nullptr;
}

}  // namespace garcia::agents
