#include "agents/participant_loop.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/log.h"

namespace garcia::agents {

ParticipantLoop::ParticipantLoop(Participant& core, std::mutex& core_mutex,
                                 std::unique_ptr<net::Endpoint> endpoint, LoopOptions options)
    : core_(core),
      core_mutex_(core_mutex),
      endpoint_(std::move(endpoint)),
      config_(endpoint_->config()),
      options_(std::move(options)) {
  if (!options_.now) throw std::invalid_argument("ParticipantLoop: no clock");
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  if (options_.gate && options_.gate->options().mode == ClockMode::kLockstep) {
    batch_ = std::make_unique<TickBatch>(true, options_.now());
  }
}

ParticipantLoop::~ParticipantLoop() {
  stop();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void ParticipantLoop::start() {
  if (thread_.joinable() || finished_) return;
  if (options_.gate) {
    gate_id_ = options_.gate->join(options_.name);
    if (options_.waker) options_.gate->set_waker(gate_id_, options_.waker);
  }
  {
    // On the caller's thread, at the clock's current time: when the thread gets to run must
    // not shift the participant's timers (a realtime clock may already be ticking).
    std::lock_guard<std::mutex> lock(core_mutex_);
    const SimNanos now = options_.now();
    guarded([&] { core_.start(now); }, now);
  }
  thread_ = std::thread([this] { run(); });
}

void ParticipantLoop::wake() {
  const std::uint64_t one = 1;
  [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void ParticipantLoop::request_tick() {
  if (options_.gate && gate_id_ >= 0) options_.gate->request_tick(gate_id_);
}

void ParticipantLoop::stop() {
  stop_ = true;
  wake();
  if (thread_.joinable()) thread_.join();
}

bool ParticipantLoop::finished() const {
  return finished_;
}

net::EndpointStats ParticipantLoop::endpoint_stats() const {
  std::lock_guard<std::mutex> lock(endpoint_mutex_);
  return endpoint_ ? endpoint_->stats() : final_stats_;
}

void ParticipantLoop::guarded(const std::function<void()>& f, SimNanos now) {
  try {
    f();
  } catch (const std::exception& e) {
    ++failures_;
    GARCIA_LOG(kError, options_.log_tag) << options_.name << ": " << e.what();
    core_.on_failure(e.what(), now);
  } catch (...) {
    ++failures_;
    GARCIA_LOG(kError, options_.log_tag) << options_.name << ": unknown exception";
    core_.on_failure("unknown exception", now);
  }
}

void ParticipantLoop::pump() {
  std::vector<Outgoing> out;
  net::ParseContext ctx;
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    out = core_.take_outbox();
    ctx = core_.parse_context();
  }
  // Sends block on connect (one-shot TCP): never with the core's mutex held, so snapshots
  // (result(), phase()) taken by other threads do not wait on the network.
  std::lock_guard<std::mutex> lock(endpoint_mutex_);
  for (const Outgoing& o : out) {
    net::SendResult r = o.via == net::Transport::kUdp ? endpoint_->broadcast(o.message.body)
                                                      : endpoint_->send_tcp(o.to, o.message.body);
    if (!r.ok) {
      GARCIA_LOG(kDebug, options_.log_tag)
          << options_.name << ": send " << net::qualified_type_name(o.message.body) << " to "
          << (o.to.empty() ? "all" : o.to) << " failed: " << r.error;
    }
  }
  endpoint_->set_parse_context(ctx);
}

void ParticipantLoop::step(bool ticked, bool ready) {
  const SimNanos now = options_.now();
  std::vector<net::Incoming> in;
  if (batch_) {
    // Bulk-synchronous (tick_batch.h): at a new tick, first what arrived during the last one.
    if (batch_->new_tick(now)) {
      std::lock_guard<std::mutex> lock(core_mutex_);
      for (const net::Incoming& m : batch_->take()) {
        guarded([&] { core_.on_message(m.message, m.transport, now); }, now);
      }
      guarded([&] { core_.on_tick(now); }, now);
    }
    pump();  // also what another thread queued through the owner (wake())
    std::lock_guard<std::mutex> lock(endpoint_mutex_);
    in = endpoint_->drain(now, ready);
    batch_->hold(in);
    endpoint_->mark_handled(in);  // delivered: the clock may advance; handled next tick
    return;
  }
  {
    std::lock_guard<std::mutex> lock(endpoint_mutex_);
    in = endpoint_->drain(now, ready);
  }
  {
    std::lock_guard<std::mutex> lock(core_mutex_);
    for (const net::Incoming& m : in) {
      guarded([&] { core_.on_message(m.message, m.transport, now); }, now);
    }
    if (ticked) guarded([&] { core_.on_tick(now); }, now);
  }
  pump();  // replies are counted in flight ...
  std::lock_guard<std::mutex> lock(endpoint_mutex_);
  endpoint_->mark_handled(in);  // ... before what caused them is marked handled
}

void ParticipantLoop::run() {
  LockstepGate* gate = options_.gate;
  pump();  // what start() queued
  const int tick_fd = gate ? gate->tick_fd(gate_id_) : -1;
  while (!stop_) {
    TickNeed need;
    {
      std::lock_guard<std::mutex> lock(core_mutex_);
      if (core_.finished()) break;
      need = core_.tick_need();
    }
    // Messages held for the next tick need it; otherwise the core says when it has work, and
    // the World does not wake us before (a message still does, through the poll below).
    if (batch_ && batch_->pending()) need = TickNeed{};
    if (gate) gate->park_until(gate_id_, need.at, need.on_body);
    pollfd fds[3] = {{-1, POLLIN, 0}, {wake_fd_, POLLIN, 0}, {tick_fd, POLLIN, 0}};
    {
      std::lock_guard<std::mutex> lock(endpoint_mutex_);
      fds[0].fd = endpoint_->poll_fd();
    }
    // Without a gate nothing signals ticks: wake every 10 ms (wall) to run the timers.
    const int n = ::poll(fds, gate ? 3 : 2, gate ? -1 : 10);
    if (n < 0 && errno != EINTR) {
      GARCIA_LOG(kError, options_.log_tag) << options_.name << ": poll: " << std::strerror(errno);
      break;
    }
    if (stop_) break;
    if (gate) gate->unpark(gate_id_);
    if (fds[1].revents & POLLIN) {
      std::uint64_t v;
      [[maybe_unused]] ssize_t r = ::read(wake_fd_, &v, sizeof v);
    }
    bool ticked = gate == nullptr;
    if (gate && (fds[2].revents & POLLIN)) {
      gate->consume_tick(gate_id_);
      ticked = true;
      if (gate->is_shut_down()) break;
    }
    // The endpoint's sockets are read only when its epoll fd said so: a tick alone costs no
    // socket system calls. What arrives after the poll keeps that fd readable, so the next
    // poll returns at once and it is read in the same tick.
    step(ticked, (fds[0].revents & POLLIN) != 0);
  }
  {
    // Close the sockets now: senders stop counting messages to us, and whatever is still
    // unread is un-counted by the endpoint, so the clock never waits for a participant
    // that is gone.
    std::lock_guard<std::mutex> lock(endpoint_mutex_);
    final_stats_ = endpoint_->stats();
    endpoint_.reset();
  }
  if (gate) gate->leave(gate_id_);
  finished_ = true;
}

}  // namespace garcia::agents
