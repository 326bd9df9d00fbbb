// Test double: a RobotHardware that executes its queue exactly, one behaviour per step() call,
// with no physics. For decision-logic tests only.
#pragma once

#include <cmath>
#include <deque>
#include <mutex>

#include "physics/robot_hardware.h"

namespace garcia::agents::testing {

class IdealBody : public RobotHardware {
 public:
  explicit IdealBody(std::string name) : name_(std::move(name)) {}
  std::uint64_t queue_move(double m) override { return push(BehaviorKind::kMove, m); }
  std::uint64_t queue_pivot(double r) override { return push(BehaviorKind::kPivot, r); }
  std::uint64_t queue_wheels(double, double, double s) override {
    return push(BehaviorKind::kWheels, s);
  }
  void flush() override {
    std::lock_guard<std::mutex> l(mu_);
    bool first = true;
    for (auto& b : queue_) {
      b.status = first ? BehaviorStatus::kAbort : BehaviorStatus::kWontExecute;
      first = false;
      done_.push_back(b);
    }
    queue_.clear();
  }
  bool idle() const override {
    std::lock_guard<std::mutex> l(mu_);
    return queue_.empty();
  }
  std::vector<BehaviorResult> take_results() override {
    std::lock_guard<std::mutex> l(mu_);
    std::vector<BehaviorResult> out(done_.begin(), done_.end());
    done_.clear();
    return out;
  }
  void set_speed(double) override {}
  double speed() const override { return 0.2; }
  void set_ranger_threshold(Ranger, double) override {}
  std::array<double, kNumRangers> rangers() const override { return {}; }
  std::array<bool, 2> edges() const override { return {false, false}; }
  std::array<std::int64_t, 2> encoders() const override { return {0, 0}; }
  Pose2 odometry() const override {
    std::lock_guard<std::mutex> l(mu_);
    return pose_;
  }
  void reset_odometry(const Pose2& p) override {
    std::lock_guard<std::mutex> l(mu_);
    pose_ = p;
  }
  bool place(const Pose2& p) override {
    std::lock_guard<std::mutex> l(mu_);
    pose_ = p;
    ++placed_;
    return true;
  }
  std::string name() const override { return name_; }

  // Runs the first queued behaviour to completion at sim time `now`.
  void step(SimNanos now) {
    std::lock_guard<std::mutex> l(mu_);
    if (queue_.empty()) return;
    BehaviorResult b = queue_.front();
    queue_.pop_front();
    if (b.kind == BehaviorKind::kPivot) {
      pose_.yaw = std::remainder(pose_.yaw + b.param, 2 * 3.14159265358979323846);
    } else if (b.kind == BehaviorKind::kMove) {
      pose_.x += b.param * std::cos(pose_.yaw);
      pose_.y += b.param * std::sin(pose_.yaw);
    }
    b.started = now;
    b.ended = now;
    b.status = BehaviorStatus::kNormal;
    done_.push_back(b);
  }
  int placed() const { return placed_; }     // place() calls
  Pose2 pose() const { return odometry(); }  // exact pose

 private:
  std::uint64_t push(BehaviorKind k, double v) {
    std::lock_guard<std::mutex> l(mu_);
    BehaviorResult b;
    b.id = ++next_id_;
    b.kind = k;
    b.param = v;
    b.status = BehaviorStatus::kNotExecuted;
    queue_.push_back(b);
    return b.id;
  }
  mutable std::mutex mu_;
  std::string name_;
  std::deque<BehaviorResult> queue_;
  std::deque<BehaviorResult> done_;
  Pose2 pose_;
  std::uint64_t next_id_ = 0;
  int placed_ = 0;
};

}  // namespace garcia::agents::testing
