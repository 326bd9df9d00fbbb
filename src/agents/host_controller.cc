#include "agents/host_controller.h"
#include "agents/tick_batch.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/log.h"

namespace garcia::agents {

HostController::HostController(net::EndpointConfig endpoint, net::EndpointServices services,
                               const SimClock* clock, LockstepGate* gate)
    : address_(endpoint.address),
      core_(endpoint.address),
      clock_(clock),
      gate_(gate),
      wall_start_(std::chrono::steady_clock::now()) {
  if (services.clock == nullptr) services.clock = clock;
  endpoint_ = std::make_unique<net::Endpoint>(std::move(endpoint), services);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
}

HostController::~HostController() {
  stop();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

SimNanos HostController::now() const {
  if (clock_) return clock_->now();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                              wall_start_)
      .count();
}

void HostController::start() {
  if (thread_.joinable()) return;
  if (gate_) gate_id_ = gate_->join("host " + address_);
  thread_ = std::thread([this] { run(); });
}

void HostController::wake() {
  const std::uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void HostController::stop() {
  stop_ = true;
  wake();
  if (thread_.joinable()) thread_.join();
}

void HostController::with_core(const std::function<void(HostCore&, SimNanos)>& fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn(core_, now());
  }
  wake();
}

HostCore HostController::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_;
}

void HostController::pump() {
  for (const Outgoing& o : core_.take_outbox()) {
    net::SendResult r = o.via == Via::kUdp ? endpoint_->broadcast(o.message.body)
                                           : endpoint_->send_tcp(o.to, o.message.body);
    if (!r.ok) {
      GARCIA_LOG(kWarn, "host") << "send " << net::qualified_type_name(o.message.body) << " to "
                                << (o.to.empty() ? "all" : o.to) << " failed: " << r.error;
    }
  }
}

void HostController::run() {
  const int tick_fd = gate_ ? gate_->tick_fd(gate_id_) : -1;
  const bool ticks = gate_ != nullptr;
  TickBatch batch(gate_ && gate_->options().mode == ClockMode::kLockstep, now());
  while (!stop_) {
    if (gate_) gate_->park(gate_id_);
    pollfd fds[3] = {
        {endpoint_->poll_fd(), POLLIN, 0}, {wake_fd_, POLLIN, 0}, {tick_fd, POLLIN, 0}};
    int n = ::poll(fds, ticks ? 3 : 2, ticks ? -1 : 10);
    if (n < 0 && errno != EINTR) {
      GARCIA_LOG(kError, "host") << "poll: " << std::strerror(errno);
      break;
    }
    if (stop_) break;
    if (gate_) gate_->unpark(gate_id_);
    if (fds[1].revents & POLLIN) {
      std::uint64_t v;
      [[maybe_unused]] ssize_t r = ::read(wake_fd_, &v, sizeof v);
    }
    bool ticked = !ticks;
    if (ticks && (fds[2].revents & POLLIN)) {
      gate_->consume_tick(gate_id_);
      ticked = true;
      if (gate_->is_shut_down()) break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const SimNanos t = now();
    if (batch.lockstep()) {
      // Bulk-synchronous (tick_batch.h): at a new tick, first what arrived during the last one.
      if (batch.new_tick(t)) {
        for (const net::Incoming& m : batch.take()) core_.on_message(m.message, t);
        core_.on_tick(t);
      }
      pump();  // also what with_core() queued from another thread
      std::vector<net::Incoming> in = endpoint_->drain(t);
      batch.hold(in);
      endpoint_->mark_handled(in);  // delivered: the clock may advance; handled next tick
    } else {
      std::vector<net::Incoming> in = endpoint_->drain(t);
      for (const net::Incoming& m : in) core_.on_message(m.message, t);
      if (ticked) core_.on_tick(t);
      pump();
      endpoint_->mark_handled(in);
    }
    net::ParseContext ctx;
    ctx.map_rows = core_.map_rows();
    ctx.map_cols = core_.map_cols();
    endpoint_->set_parse_context(ctx);
  }
  if (gate_) gate_->leave(gate_id_);
}

}  // namespace garcia::agents
