// What the in-memory team tests share (AgentCores without sockets or physics): each robot's
// inbox by address, and the delivery half of one tick.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agents/agent_core.h"
#include "core/rng.h"
#include "ideal_body.h"
#include "net/codec.h"

namespace garcia::agents::testing {

// Messages waiting for each robot, by its address, with the transport they came by.
using Inbox = std::map<std::string, std::vector<std::pair<net::Message, net::Transport>>>;

// Robot i (cores[i], bodies[i]) handles its inbox, its body steps to `now`, then it ticks;
// what they send is left in their outboxes for the caller to route.
inline void deliver_tick(std::vector<std::unique_ptr<AgentCore>>& cores,
                         std::vector<std::unique_ptr<IdealBody>>& bodies, Inbox& inbox,
                         SimNanos now) {
  for (std::size_t i = 0; i < cores.size(); ++i) {
    AgentCore& c = *cores[i];
    auto msgs = std::move(inbox[c.config().address]);
    inbox[c.config().address].clear();
    for (auto& [m, via] : msgs) c.on_message(m, via, now);
    bodies[i]->step(now);
    c.on_tick(now);
  }
}

// A team of AgentCores on an in-memory bus that passes every message through the real codec
// (format, then parse), with IdealBody bodies: robots added by add(), the host's messages put in
// by control(), everything routed at each tick(); `link` can cut pairs of robots apart.
inline constexpr SimNanos kTick = 10'000'000;  // 10 ms
inline constexpr const char* kHost = "127.0.0.2";

struct Team {
  alloc::AllocatorRegistry registry;
  std::vector<std::unique_ptr<IdealBody>> bodies;
  std::vector<std::unique_ptr<AgentCore>> cores;
  std::vector<std::string> silent;  // addresses that only beacon, never answer
  double udp_loss = 0;
  std::uint64_t seed = 1000;
  std::uint64_t seq = 0;
  SimNanos now = 0;
  testing::Inbox inbox;
  std::vector<net::Message> host_seen;  // what reached the host (beacons)
  // The radio between two robots (from, to): false drops the message, UDP and TCP (null: all).
  std::function<bool(const std::string&, const std::string&)> link;

  AgentCore& add(const std::string& address, AgentConfig cfg = {}) {
    cfg.address = address;
    cfg.name = "r" + std::to_string(cores.size());
    cfg.grid.rows = 10;
    cfg.grid.cols = 8;
    if (cfg.beacon_min_s == AgentConfig{}.beacon_min_s) {
      cfg.beacon_min_s = 0.5;
      cfg.beacon_max_s = 1.0;
    }
    bodies.push_back(std::make_unique<IdealBody>(cfg.name));
    cores.push_back(
        std::make_unique<AgentCore>(cfg, registry, *bodies.back(), Rng(seed + cores.size())));
    cores.back()->start(now);
    return *cores.back();
  }
  AgentCore* find(const std::string& address) {
    for (auto& c : cores) {
      if (c->config().address == address) return c.get();
    }
    return nullptr;
  }
  // Through the codec, as the wire would carry it.
  static net::Message wire(const net::Message& m) {
    net::ParseResult r = net::parse_message(net::format_message(m));
    EXPECT_TRUE(r.ok()) << r.reason;
    return r.message;
  }
  void route(const std::string& from, const Outgoing& o) {
    net::Message m = wire(o.message);
    if (o.via == net::Transport::kUdp) {
      host_seen.push_back(m);
      for (auto& c : cores) {
        const std::string& to = c->config().address;
        if (to == from) continue;
        if (hash_draw({7, seq++}) < udp_loss) continue;
        if (link && !link(from, to)) continue;
        inbox[to].push_back({m, net::Transport::kUdp});
      }
    } else if (!link || link(from, o.to)) {
      inbox[o.to].push_back({m, net::Transport::kTcp});
    }
  }
  void control(const std::string& to, net::Body body, net::Transport via = net::Transport::kTcp) {
    inbox[to].push_back({net::Message{kHost, std::move(body)}, via});
  }
  void control_all(net::Body body) {
    for (auto& c : cores) control(c->config().address, body, net::Transport::kUdp);
  }
  // Silent robots: beacon with LOC every second, answer nothing.
  void silent_beacons() {
    if (now % kNanosPerSecond != 0) return;
    for (const auto& s : silent) {
      for (auto& c : cores) {
        inbox[c->config().address].push_back(
            {net::Message{s, net::Beacon{net::ControlLoc{{0, 0}, net::Dir::kN}}},
             net::Transport::kUdp});
      }
    }
  }
  void tick() {
    now += kTick;
    silent_beacons();
    testing::deliver_tick(cores, bodies, inbox, now);
    for (auto& c : cores) {
      for (auto& o : c->take_outbox()) route(c->config().address, o);
    }
  }
  void run(double seconds, const std::function<bool()>& until = nullptr) {
    SimNanos end = now + from_seconds(seconds);
    while (now < end) {
      tick();
      if (until && until()) return;
    }
  }
  bool all_done(size_t decisions = 1) const {
    return std::all_of(cores.begin(), cores.end(), [&](const auto& c) {
      return c->result().decisions.size() >= decisions && c->phase() == AgentPhase::kIdle;
    });
  }
  // The scenario setup of the host: MAP, each robot its LOC, all the targets, then BEGIN.
  void setup(const std::vector<net::Cell>& starts, const std::vector<net::Cell>& targets) {
    control_all(net::ControlMap{10, 8});
    for (size_t i = 0; i < cores.size(); ++i) {
      control(cores[i]->config().address, net::ControlLoc{starts[i], net::Dir::kN});
      control(cores[i]->config().address, net::ControlTar{targets});
    }
  }
};

}  // namespace garcia::agents::testing
