// AgentCore: relays through virtual fusion centres (agents/vfc_relay.h, docs/radio.md): a
// RELAY's original taken in as if its sender had been heard, and what is passed on.
#include "agents/agent_core.h"
#include "core/log.h"
#include "net/codec.h"

namespace garcia::agents {

void AgentCore::handle_relay(const net::Message& m, const net::QueryRelay& relay, SimNanos now) {
  if (relay_) relay_->heard(m.sender, now);  // the relaying robot is a neighbour
  learn(m.sender, now);
  const net::ParseResult inner = net::parse_message(relay.inner, parse_context());
  if (!inner.ok() || inner.message.sender == config_.address ||
      !net::is_relayable(inner.message.body)) {
    GARCIA_LOG(kDebug, "agent") << config_.address << ": RELAY from " << m.sender << " ignored"
                                << (inner.ok() ? "" : ": " + inner.reason);
    return;
  }
  const net::Message& original = inner.message;
  learn(original.sender, now);  // news of it, though not heard: no neighbour
  inbound_hops_ = relay.hops;
  handle_robot(original, now);
  inbound_hops_ = 1;
  if (relay_) pass_on(original, relay.hops, m.sender, now);
}

void AgentCore::pass_on(const net::Message& m, int hops, const std::string& via, SimNanos now) {
  if (!net::is_relayable(m.body)) return;
  const std::string text = net::format_message(m, config_.format);
  for (const std::string& to : relay_->forward(m, text, via, now)) {
    send_tcp(to, net::QueryRelay{hops + 1, text});
  }
}

void AgentCore::announce_vfc(SimNanos now, bool always) {
  if (relay_->announce_due(now) || always) send_udp(net::QueryVfc{relay_->vfc(now)});
}

}  // namespace garcia::agents
