#include "agents/host_controller.h"

namespace garcia::agents {

HostController::HostController(net::EndpointConfig endpoint, net::EndpointServices services,
                               const SimClock* clock, LockstepGate* gate)
    : address_(endpoint.address),
      clock_(clock),
      wall_start_(std::chrono::steady_clock::now()),
      core_(endpoint.address) {
  if (services.clock == nullptr) services.clock = clock;
  LoopOptions lo;
  lo.name = "host " + address_;
  lo.log_tag = "host";
  lo.now = [this] { return now(); };
  lo.gate = gate;
  loop_ = std::make_unique<ParticipantLoop>(
      core_, mutex_, std::make_unique<net::Endpoint>(std::move(endpoint), services), lo);
}

HostController::~HostController() {
  stop();
}

SimNanos HostController::now() const {
  if (clock_) return clock_->now();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() -
                                                              wall_start_)
      .count();
}

void HostController::start() {
  loop_->start();
}

void HostController::stop() {
  loop_->stop();
}

void HostController::with_core(const std::function<void(HostCore&, SimNanos)>& fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn(core_, now());
  }
  loop_->wake();
}

HostCore HostController::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_;
}

}  // namespace garcia::agents
