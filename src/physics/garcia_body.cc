#include "physics/garcia_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "physics/odometry.h"
#include "physics/wheel_motor.h"

namespace garcia {
namespace {

constexpr BehaviorStatus kRangerStatus[kNumRangers] = {
    BehaviorStatus::kFrontLeft, BehaviorStatus::kFrontRight, BehaviorStatus::kSideLeft,
    BehaviorStatus::kSideRight, BehaviorStatus::kRearLeft,   BehaviorStatus::kRearRight};

void require_finite(double v, const char* what) {
  if (!std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " must be a finite number");
}

double approach(double from, double to, double step) {
  return from < to ? std::min(to, from + step) : std::max(to, from - step);
}

}  // namespace

GarciaBody::GarciaBody(const mjModel* m, const RobotIds& ids, int index, const BodyConfig& config,
                       Rng rng)
    : m_(m),
      ids_(ids),
      index_(index),
      slot_(index),
      name_(ids.name),
      cfg_(config),
      rng_(std::move(rng)),
      metres_per_tick_(std::numbers::pi * config.wheel_diameter / config.ticks_per_rev),
      speed_(std::min(config.default_speed, config.max_speed)),
      odom_(ids.start) {}

void GarciaBody::rebind(const mjModel* m, const RobotIds& ids, int slot) {
  std::lock_guard<std::mutex> lock(mu_);
  const Pose2 start = ids_.start;
  m_ = m;
  ids_ = ids;
  ids_.name = name_;
  ids_.start = start;
  slot_ = slot;
}

std::uint64_t GarciaBody::enqueue(BehaviorKind kind, double param, double l, double r) {
  std::lock_guard<std::mutex> lock(mu_);
  Behavior b;
  b.id = next_id_++;
  b.kind = kind;
  b.param = param;
  b.left = l;
  b.right = r;
  inbox_.emplace_back(b);
  return b.id;
}

std::uint64_t GarciaBody::queue_move(double metres) {
  require_finite(metres, "move distance");
  if (std::abs(metres) > 1000) throw std::invalid_argument("move distance must be within 1000 m");
  return enqueue(BehaviorKind::kMove, metres, 0, 0);
}

std::uint64_t GarciaBody::queue_pivot(double radians) {
  require_finite(radians, "pivot angle");
  if (std::abs(radians) > 100) throw std::invalid_argument("pivot angle must be within 100 rad");
  return enqueue(BehaviorKind::kPivot, radians, 0, 0);
}

std::uint64_t GarciaBody::queue_wheels(double left_mps, double right_mps, double seconds) {
  require_finite(left_mps, "left wheel speed");
  require_finite(right_mps, "right wheel speed");
  require_finite(seconds, "wheels duration");
  if (seconds <= 0) throw std::invalid_argument("wheels duration must be > 0 s");
  const double v = cfg_.max_speed;
  return enqueue(BehaviorKind::kWheels, seconds, std::clamp(left_mps, -v, v),
                 std::clamp(right_mps, -v, v));
}

void GarciaBody::flush() {
  std::lock_guard<std::mutex> lock(mu_);
  inbox_.emplace_back(Flush{});
}

bool GarciaBody::idle() const {
  std::lock_guard<std::mutex> lock(mu_);
  for (const Command& c : inbox_) {
    if (std::holds_alternative<Behavior>(c)) return false;
  }
  return !running_ && queue_.empty();
}

std::vector<BehaviorResult> GarciaBody::take_results() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<BehaviorResult> out;
  out.swap(results_);
  return out;
}

bool GarciaBody::has_results() const {
  std::lock_guard<std::mutex> lock(mu_);
  return !results_.empty();
}

void GarciaBody::set_speed(double mps) {
  require_finite(mps, "speed");
  if (mps <= 0) throw std::invalid_argument("speed must be > 0 m/s");
  std::lock_guard<std::mutex> lock(mu_);
  speed_ = std::min(mps, cfg_.max_speed);
}

double GarciaBody::speed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return speed_;
}

void GarciaBody::set_ranger_threshold(Ranger r, double metres) {
  require_finite(metres, "ranger threshold");
  const int i = static_cast<int>(r);
  if (metres < 0 || i < 0 || i >= kNumRangers) {
    throw std::invalid_argument("ranger threshold must be >= 0 m (0 disables) for a valid ranger");
  }
  std::lock_guard<std::mutex> lock(mu_);
  threshold_[static_cast<size_t>(i)] = metres;
}

std::array<double, kNumRangers> GarciaBody::rangers() const {
  std::lock_guard<std::mutex> lock(mu_);
  return rangers_;
}

std::array<bool, 2> GarciaBody::edges() const {
  std::lock_guard<std::mutex> lock(mu_);
  return edges_;
}

std::array<std::int64_t, 2> GarciaBody::encoders() const {
  std::lock_guard<std::mutex> lock(mu_);
  return ticks_;
}

Pose2 GarciaBody::odometry() const {
  std::lock_guard<std::mutex> lock(mu_);
  return odom_;
}

void GarciaBody::reset_odometry(const Pose2& pose) {
  require_finite(pose.x + pose.y + pose.yaw, "odometry pose");
  std::lock_guard<std::mutex> lock(mu_);
  odom_ = pose;
}

bool GarciaBody::place(const Pose2& pose) {
  require_finite(pose.x + pose.y + pose.yaw, "placement pose");
  std::lock_guard<std::mutex> lock(mu_);
  odom_ = pose;
  inbox_.emplace_back(Place{pose});
  return true;
}

void GarciaBody::set_wheels_blocked(bool blocked) {
  std::lock_guard<std::mutex> lock(mu_);
  blocked_ = blocked;
}

bool GarciaBody::wheels_blocked() const {
  std::lock_guard<std::mutex> lock(mu_);
  return blocked_;
}

std::string GarciaBody::name() const {
  return name_;
}

double GarciaBody::wheel_travel(const mjData* d, int side) const {
  const double q = d->qpos[ids_.wheel_qpos[side]];
  const double ticks = std::floor(q / (2 * std::numbers::pi) * cfg_.ticks_per_rev);
  return ticks * metres_per_tick_;
}

void GarciaBody::start(Behavior& b, SimNanos now) {
  b.started = now;
  s0_ = travel_;
  sref_ = travel_;
  vref_ = {0, 0};
  if (b.kind == BehaviorKind::kMove) {
    profile_ = MotionProfile(std::abs(b.param), speed_, cfg_.accel);
    sign_ = {b.param >= 0 ? 1.0 : -1.0, b.param >= 0 ? 1.0 : -1.0};
  } else if (b.kind == BehaviorKind::kPivot) {
    profile_ = MotionProfile(std::abs(b.param) * cfg_.track / 2, speed_, cfg_.accel);
    sign_ = {b.param >= 0 ? -1.0 : 1.0, b.param >= 0 ? 1.0 : -1.0};
  }
  running_ = b;
}

void GarciaBody::finish(BehaviorStatus s, SimNanos now) {
  const Behavior& b = *running_;
  results_.push_back(BehaviorResult{b.id, b.kind, b.param, s, b.started, now});
  running_.reset();
}

void GarciaBody::fail_queue(BehaviorStatus s, SimNanos now) {
  for (const Behavior& b : queue_) {
    results_.push_back(BehaviorResult{b.id, b.kind, b.param, s, -1, now});
  }
  queue_.clear();
}

void GarciaBody::pre_step(mjData* d, SimNanos now, double dt) {
  std::lock_guard<std::mutex> lock(mu_);
  while (!inbox_.empty()) {
    Command c = std::move(inbox_.front());
    inbox_.pop_front();
    if (auto* b = std::get_if<Behavior>(&c)) {
      queue_.push_back(*b);
    } else if (std::holds_alternative<Flush>(c)) {
      if (running_) finish(BehaviorStatus::kAbort, now);
      fail_queue(BehaviorStatus::kWontExecute, now);
    } else if (auto* p = std::get_if<Place>(&c)) {
      mjtNum* q = d->qpos + ids_.qpos_adr;
      q[0] = p->pose.x;
      q[1] = p->pose.y;
      q[3] = std::cos(p->pose.yaw / 2);
      q[4] = 0;
      q[5] = 0;
      q[6] = std::sin(p->pose.yaw / 2);
      for (int i = 0; i < 6; ++i) d->qvel[ids_.dof_adr + i] = 0;
      for (int s = 0; s < 2; ++s) d->qvel[ids_.wheel_dof[s]] = 0;
      cmd_ = {0, 0};
    }
  }
  if (blocked_ != brake_on_) {  // a jam begins (held where the wheels are) or ends
    brake_on_ = blocked_;
    for (int s = 0; s < 2; ++s) {
      hold_[s] = d->qpos[ids_.wheel_qpos[s]];
      if (!brake_on_ && ids_.actuator[s] >= 0) d->qfrc_applied[ids_.wheel_dof[s]] = 0;
    }
  }
  if (!running_ && !queue_.empty() && cmd_[0] == 0 && cmd_[1] == 0) {
    Behavior b = queue_.front();
    queue_.pop_front();
    start(b, now);
  }
  const double vmax = cfg_.max_speed * 1.25;
  if (running_ && running_->kind != BehaviorKind::kWheels) {
    const double t = to_seconds(now - running_->started);
    for (int s = 0; s < 2; ++s) {
      const double sref = s0_[s] + sign_[s] * profile_.position(t);
      const double vff = sign_[s] * profile_.speed(t + dt / 2);
      cmd_[s] = std::clamp(vff + cfg_.position_gain * (sref - travel_[s]), -vmax, vmax);
    }
  } else if (running_) {
    const double target[2] = {running_->left, running_->right};
    for (int s = 0; s < 2; ++s) {
      vref_[s] = approach(vref_[s], target[s], cfg_.accel * dt);
      cmd_[s] = std::clamp(vref_[s] + cfg_.position_gain * (sref_[s] - travel_[s]), -vmax, vmax);
      sref_[s] += vref_[s] * dt;
    }
  } else {
    for (int s = 0; s < 2; ++s) cmd_[s] = approach(cmd_[s], 0.0, cfg_.stop_decel * dt);
  }
  const double r = cfg_.wheel_diameter / 2;
  for (int s = 0; s < 2; ++s) {
    target_[s] = cmd_[s] / r;
    // A jammed wheel's actuator gets no speed target (its torque would go into the jam).
    if (ids_.actuator[s] >= 0) d->ctrl[ids_.actuator[s]] = brake_on_ ? 0.0 : target_[s];
  }
}

void GarciaBody::apply_motors(mjData* d) const {
  for (int s = 0; s < 2; ++s) {
    const int dof = ids_.wheel_dof[s];
    if (brake_on_) {  // the jam holds the wheel, whichever way the motor is driven
      d->qfrc_applied[dof] = wheel_brake_torque(d->qM[m_->dof_Madr[dof]], m_->opt.timestep,
                                                d->qpos[ids_.wheel_qpos[s]], d->qvel[dof], hold_[s],
                                                cfg_.brake_torque, cfg_.brake_return_s);
      continue;
    }
    if (ids_.actuator[s] >= 0) continue;  // MuJoCo's actuator runs the servo
    d->qfrc_applied[dof] =
        wheel_motor_torque(ids_.motor[s], target_[s], d->qpos[ids_.wheel_qpos[s]], d->qvel[dof]);
  }
}

void GarciaBody::post_step(const mjData* d, RayCaster& rays, bool rangers_due, SimNanos now) {
  std::lock_guard<std::mutex> lock(mu_);
  // Encoders and dead reckoning.
  std::array<double, 2> travel{};
  for (int s = 0; s < 2; ++s) {
    travel[s] = wheel_travel(d, s);
    ticks_[s] = std::llround(travel[s] / metres_per_tick_);
  }
  integrate_odometry(odom_, travel[0] - travel_[0], travel[1] - travel_[1], cfg_.track);
  travel_ = travel;

  // Edge detectors: a ray down (the site's +x axis) of edge_drop metres.
  for (int s = 0; s < 2; ++s) {
    const int site = ids_.edge_site[s];
    const mjtNum* R = d->site_xmat + 9 * site;
    const mjtNum dir[3] = {R[0], R[3], R[6]};
    edges_[s] = rays.cast(d, d->site_xpos + 3 * site, dir, cfg_.edge_drop, slot_) < 0;
  }
  if (rangers_due) {
    for (int k = 0; k < kNumRangers; ++k) {
      const int site = ids_.ranger_site[k];
      const mjtNum* R = d->site_xmat + 9 * site;
      const mjtNum dir[3] = {R[0], R[3], R[6]};
      const double dist = rays.cast(d, d->site_xpos + 3 * site, dir, cfg_.ranger_ray, slot_);
      rangers_[k] = cfg_.ir.reading(dist, rng_);
    }
  }
  if (!running_) return;

  // Behaviour outcome.
  const double t = to_seconds(now - running_->started);
  std::optional<BehaviorStatus> failure;
  // The edge detectors sit at the front: a backward move carries them back over the floor, so
  // it is how a robot stopped at an edge backs off, and they do not end it.
  const bool backing = running_->kind == BehaviorKind::kMove && running_->param < 0;
  if (edges_[0] && !backing) {
    failure = BehaviorStatus::kFallLeft;
  } else if (edges_[1] && !backing) {
    failure = BehaviorStatus::kFallRight;
  }
  const double forward = 0.5 * (cmd_[0] + cmd_[1]);
  const bool moving = std::abs(cmd_[0]) > 1e-3 || std::abs(cmd_[1]) > 1e-3;
  for (int k = 0; k < kNumRangers && !failure; ++k) {
    const Ranger which = static_cast<Ranger>(k);
    const bool front = which == Ranger::kFrontLeft || which == Ranger::kFrontRight;
    const bool rear = which == Ranger::kRearLeft || which == Ranger::kRearRight;
    const bool applies = front ? forward > 1e-3 : rear ? forward < -1e-3 : moving;
    if (applies && threshold_[k] > 0 && rangers_[k] > 0 && rangers_[k] < threshold_[k]) {
      failure = kRangerStatus[k];
    }
  }
  std::optional<BehaviorStatus> done;
  if (running_->kind == BehaviorKind::kWheels) {
    for (int s = 0; s < 2 && !failure; ++s) {
      if (std::abs(sref_[s] - travel_[s]) > cfg_.stall_error) failure = BehaviorStatus::kStall;
    }
    if (t >= running_->param - 1e-9) done = BehaviorStatus::kNormal;
  } else {
    double worst_end = 0;
    for (int s = 0; s < 2; ++s) {
      const double sref = s0_[s] + sign_[s] * profile_.position(t);
      if (std::abs(sref - travel_[s]) > cfg_.stall_error) failure = BehaviorStatus::kStall;
      const double send = s0_[s] + sign_[s] * profile_.distance();
      worst_end = std::max(worst_end, std::abs(send - travel_[s]));
    }
    if (t >= profile_.duration() && worst_end <= cfg_.done_tolerance) {
      done = BehaviorStatus::kNormal;
    } else if (t >= profile_.duration() + cfg_.settle_timeout) {
      done =
          worst_end <= 10 * cfg_.done_tolerance ? BehaviorStatus::kNormal : BehaviorStatus::kStall;
    }
  }
  if (failure) {
    finish(*failure, now);
    fail_queue(BehaviorStatus::kWontExecute, now);
  } else if (done) {
    // A move/pivot profile ends at rest: command rest at once so the next one starts next tick.
    if (*done == BehaviorStatus::kNormal && running_->kind != BehaviorKind::kWheels) cmd_ = {0, 0};
    finish(*done, now);
    if (*done != BehaviorStatus::kNormal) fail_queue(BehaviorStatus::kWontExecute, now);
  }
}

}  // namespace garcia
