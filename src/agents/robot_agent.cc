#include "agents/robot_agent.h"

namespace garcia::agents {

RobotAgent::RobotAgent(AgentConfig config, net::EndpointConfig endpoint,
                       net::EndpointServices services, const alloc::AllocatorRegistry& registry,
                       RobotHardware& body, const SimClock& clock, LockstepGate* gate, Rng rng)
    : address_(config.address) {
  if (services.clock == nullptr) services.clock = &clock;
  endpoint.address = config.address;
  endpoint.format = config.format;
  core_ = std::make_unique<AgentCore>(std::move(config), registry, body, std::move(rng));
  LoopOptions lo;
  lo.name = "agent " + address_;
  lo.log_tag = "agent";
  lo.now = [&clock] { return clock.now(); };
  lo.gate = gate;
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
