#include "agents/robot_agent.h"
#include "agents/tick_batch.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/log.h"

namespace garcia::agents {

namespace {
net::EndpointConfig endpoint_for(net::EndpointConfig e, const AgentConfig& a) {
  e.address = a.address;
  e.format = a.format;
  return e;
}
}  // namespace

RobotAgent::RobotAgent(AgentConfig config, net::EndpointConfig endpoint,
                       net::EndpointServices services, const alloc::AllocatorRegistry& registry,
                       RobotHardware& body, const SimClock& clock, LockstepGate* gate, Rng rng)
    : address_(config.address), clock_(clock), gate_(gate) {
  if (services.clock == nullptr) services.clock = &clock;
  net::EndpointConfig ep = endpoint_for(std::move(endpoint), config);
  core_ = std::make_unique<AgentCore>(std::move(config), registry, body, std::move(rng));
  endpoint_ = std::make_unique<net::Endpoint>(std::move(ep), services);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
}

RobotAgent::~RobotAgent() {
  stop();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void RobotAgent::start() {
  if (thread_.joinable() || finished_) return;
  if (gate_) gate_id_ = gate_->join("agent " + address_);
  thread_ = std::thread([this] { run(); });
}

void RobotAgent::stop() {
  stop_ = true;
  const std::uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof one);
  if (thread_.joinable()) thread_.join();
}

bool RobotAgent::finished() const {
  return finished_;
}

AgentPhase RobotAgent::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_->phase();
}

AgentResult RobotAgent::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_->result();
}

net::EndpointStats RobotAgent::endpoint_stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return endpoint_ ? endpoint_->stats() : final_stats_;
}

void RobotAgent::pump(SimNanos now) {
  for (const Outgoing& o : core_->take_outbox()) {
    net::SendResult r = o.via == Via::kUdp ? endpoint_->broadcast(o.message.body)
                                           : endpoint_->send_tcp(o.to, o.message.body);
    if (!r.ok) {
      GARCIA_LOG(kDebug, "agent") << address_ << ": send to " << (o.to.empty() ? "all" : o.to)
                                  << " failed at " << to_seconds(now) << " s: " << r.error;
    }
  }
  // Parse limits follow the host's MAP. No target-count limit: the auction's BID may name a
  // dummy target beyond the real ones, and the core checks PREF / XPREF rows itself.
  net::ParseContext ctx;
  ctx.map_rows = core_->map_rows();
  ctx.map_cols = core_->map_cols();
  endpoint_->set_parse_context(ctx);
}

void RobotAgent::run() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    core_->start(clock_.now());
    pump(clock_.now());
  }
  const int tick_fd = gate_ ? gate_->tick_fd(gate_id_) : -1;
  TickBatch batch(gate_ && gate_->options().mode == ClockMode::kLockstep, clock_.now());
  while (!stop_) {
    if (gate_) gate_->park(gate_id_);
    pollfd fds[3] = {
        {endpoint_->poll_fd(), POLLIN, 0}, {wake_fd_, POLLIN, 0}, {tick_fd, POLLIN, 0}};
    // Without a gate nothing signals ticks: wake every 10 ms (wall) to run the timers.
    int n = ::poll(fds, gate_ ? 3 : 2, gate_ ? -1 : 10);
    if (n < 0 && errno != EINTR) {
      GARCIA_LOG(kError, "agent") << address_ << ": poll: " << std::strerror(errno);
      break;
    }
    if (stop_) break;
    if (gate_) gate_->unpark(gate_id_);
    bool ticked = !gate_;
    if (gate_ && (fds[2].revents & POLLIN)) {
      gate_->consume_tick(gate_id_);
      ticked = true;
      if (gate_->is_shut_down()) break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const SimNanos now = clock_.now();
    if (batch.lockstep()) {
      // Bulk-synchronous (tick_batch.h): at a new tick, first what arrived during the last one.
      if (batch.new_tick(now)) {
        for (const net::Incoming& m : batch.take()) {
          core_->on_message(m.message,
                            m.transport == net::Transport::kUdp ? Via::kUdp : Via::kTcp, now);
        }
        core_->on_tick(now);
        pump(now);
      }
      std::vector<net::Incoming> in = endpoint_->drain(now);
      batch.hold(in);
      endpoint_->mark_handled(in);  // delivered: the clock may advance; handled next tick
    } else {
      std::vector<net::Incoming> in = endpoint_->drain(now);
      for (const net::Incoming& m : in) {
        core_->on_message(m.message, m.transport == net::Transport::kUdp ? Via::kUdp : Via::kTcp,
                          now);
      }
      if (ticked) core_->on_tick(now);
      pump(now);                    // replies are counted in flight ...
      endpoint_->mark_handled(in);  // ... before what caused them is marked handled
    }
    if (core_->finished()) break;
  }
  {
    // Close the sockets now: senders stop counting messages to us (DESIGN.md, lockstep), and
    // whatever is still unread is un-counted by the endpoint, so the clock never waits for a
    // robot that is gone.
    std::lock_guard<std::mutex> lock(mutex_);
    final_stats_ = endpoint_->stats();
    endpoint_.reset();
  }
  if (gate_) gate_->leave(gate_id_);
  finished_ = true;
}

}  // namespace garcia::agents
