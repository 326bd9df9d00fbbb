// What the in-memory team tests share (AgentCores without sockets or physics): each robot's
// inbox by address, and the delivery half of one tick.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agents/agent_core.h"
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

}  // namespace garcia::agents::testing
