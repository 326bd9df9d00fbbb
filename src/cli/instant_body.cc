#include "cli/instant_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace garcia::cli {

InstantBody::InstantBody(std::string name, const SimClock& clock, BodyConfig geometry)
    : name_(std::move(name)), clock_(clock), geometry_(geometry), speed_(geometry.default_speed) {}

std::uint64_t InstantBody::finish(BehaviorKind kind, double param, double left_m, double right_m) {
  // Exact differential-drive update for wheel travels (left_m, right_m).
  const double d = (left_m + right_m) / 2;
  const double dyaw = (right_m - left_m) / geometry_.track;
  if (std::abs(dyaw) < 1e-12) {
    pose_.x += d * std::cos(pose_.yaw);
    pose_.y += d * std::sin(pose_.yaw);
  } else {
    const double r = d / dyaw;
    pose_.x += r * (std::sin(pose_.yaw + dyaw) - std::sin(pose_.yaw));
    pose_.y -= r * (std::cos(pose_.yaw + dyaw) - std::cos(pose_.yaw));
  }
  pose_.yaw = std::remainder(pose_.yaw + dyaw, 2 * std::numbers::pi);
  wheel_m_[0] += left_m;
  wheel_m_[1] += right_m;
  BehaviorResult b;
  b.id = next_id_++;
  b.kind = kind;
  b.param = param;
  b.status = BehaviorStatus::kNormal;
  b.started = clock_.now();
  b.ended = b.started;
  done_.push_back(b);
  return b.id;
}

std::uint64_t InstantBody::queue_move(double metres) {
  std::lock_guard<std::mutex> lock(mutex_);
  return finish(BehaviorKind::kMove, metres, metres, metres);
}

std::uint64_t InstantBody::queue_pivot(double radians) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double arc = radians * geometry_.track / 2;
  return finish(BehaviorKind::kPivot, radians, -arc, arc);
}

std::uint64_t InstantBody::queue_wheels(double left_mps, double right_mps, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double s = std::max(0.0, seconds);
  return finish(BehaviorKind::kWheels, seconds, left_mps * s, right_mps * s);
}

std::vector<BehaviorResult> InstantBody::take_results() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<BehaviorResult> out;
  out.swap(done_);
  return out;
}

void InstantBody::set_speed(double mps) {
  std::lock_guard<std::mutex> lock(mutex_);
  speed_ = std::clamp(mps, 0.0, geometry_.max_speed);
}

double InstantBody::speed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_;
}

std::array<std::int64_t, 2> InstantBody::encoders() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const double per_m = geometry_.ticks_per_rev / (std::numbers::pi * geometry_.wheel_diameter);
  return {std::llround(wheel_m_[0] * per_m), std::llround(wheel_m_[1] * per_m)};
}

Pose2 InstantBody::odometry() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pose_;
}

void InstantBody::reset_odometry(const Pose2& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = pose;
}

bool InstantBody::place(const Pose2& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = pose;
  return true;
}

}  // namespace garcia::cli
