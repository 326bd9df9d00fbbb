#include "agents/robot_agent.h"

namespace garcia::agents {

RobotAgent::RobotAgent(AgentConfig config, net::EndpointConfig endpoint,
                       net::EndpointServices services, const alloc::AllocatorRegistry& registry,
                       RobotHardware& body, const SimClock& clock, LockstepGate* gate, Rng rng)
    : address_(config.address), clock_(&clock) {
  if (services.clock == nullptr) services.clock = &clock;
  endpoint.address = config.address;
  endpoint.format = config.format;
  core_ = std::make_unique<AgentCore>(std::move(config), registry, body, std::move(rng));
  LoopOptions lo;
  lo.name = "agent " + address_;
  lo.log_tag = "agent";
  lo.now = [&clock] { return clock.now(); };
  lo.gate = gate;
  // Driving open loop, the core has nothing to do until the body reports (tick_need()).
  lo.waker = [&body] { return body.has_results(); };
  loop_ = std::make_unique<ParticipantLoop>(
      *core_, mutex_, std::make_unique<net::Endpoint>(std::move(endpoint), services), lo);
}

RobotAgent::~RobotAgent() {
  stop();
}

void RobotAgent::start() {
  loop_->start();
}

void RobotAgent::stop() {
  loop_->stop();
}

bool RobotAgent::finished() const {
  return loop_->finished();
}

AgentPhase RobotAgent::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_->phase();
}

void RobotAgent::set_powered(bool on) {
  // No wake: what it queued (a beacon when it comes back) goes out with the next tick's
  // work, which the gate signals to every participant, so in lockstep it leaves at one tick.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (on) {
      core_->power_on(clock_->now());
    } else {
      core_->power_off(clock_->now());
    }
  }
  loop_->request_tick();  // parked until later (or for good, while off): the next tick now
}

AgentResult RobotAgent::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_->result();
}

RobotAgent::Progress RobotAgent::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Progress p;
  p.phase = core_->phase();
  const std::vector<DecisionRecord>& d = core_->result().decisions;
  p.decisions = static_cast<int>(d.size());
  if (!d.empty()) {
    p.last_target = d.back().own_target;
    p.last_arrived = d.back().outcome == "arrived";
    const int t = d.back().own_target;
    if (t >= 0 && static_cast<std::size_t>(t) < d.back().targets.size()) {
      p.last_target_cell = d.back().targets[static_cast<std::size_t>(t)];
    }
    p.last_motion_end_s = d.back().motion_end_s;
  }
  return p;
}

net::EndpointStats RobotAgent::endpoint_stats() const {
  return loop_->endpoint_stats();
}

std::uint64_t RobotAgent::failures() const {
  return loop_->failures();
}

}  // namespace garcia::agents
