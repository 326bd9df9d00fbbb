// AgentCore: the round's motion, driven by its MotionController (agents/motion_controller.h), and
// how the round concludes when the motion is over: LOC from odometry, the outcome.
#include <algorithm>

#include "agents/agent_core.h"
#include "core/log.h"
#include "maps/compass.h"

namespace garcia::agents {

void AgentCore::start_motion(int target, SimNanos now) {
  motion_->start(*round_, peers_, target, now);
  phase_ = AgentPhase::kMoving;
}

void AgentCore::finish_motion(SimNanos now) {
  if (motion_->update(*round_, peers_, phase_ == AgentPhase::kMoving, now)) conclude(now);
}

void AgentCore::conclude(SimNanos now) {
  Round& r = *round_;
  r.rec.motion_end_s = to_seconds(now);
  const bool stopped = phase_ == AgentPhase::kStopping;
  // Where the robot is now, as a real Garcia knows it: from its odometry.
  motion_->finish();
  Pose2 odo = body_.odometry();
  Cell c = config_.grid.cell_of(odo.x, odo.y);
  const maps::GridSpec map = map_grid(config_.grid, r.map_rows, r.map_cols);
  phase_ = AgentPhase::kIdle;  // so that a pending host LOC is applied, not deferred again
  if (pending_loc_) {
    apply_host_location(*pending_loc_);
    pending_loc_.reset();
  } else if (map.contains(c)) {
    loc_ = net::ControlLoc{net::Cell{c.row, c.col}, maps::yaw_to_dir(odo.yaw)};
  } else {
    GARCIA_LOG(kWarn, "agent") << config_.address << ": odometry puts the robot off the map ("
                               << odo.x << ", " << odo.y << "); location now unknown";
    loc_.reset();
  }
  r.rec.end_cell = loc_ ? loc_->cell : kUnsetLocation;
  r.rec.end_dir = loc_ ? loc_->dir : net::Dir::kUnknown;
  result_.final_cell = r.rec.end_cell;
  result_.final_dir = r.rec.end_dir;
  beacon(now);  // tell the others (and the host) where it ended
  // Open loop: any behaviour not NORMAL ends the attempt. Step by step, stops were reacted to
  // and only a reaction's own outcome (gave-up, ledge, unreachable) ends it early.
  const bool all_normal =
      motion_->stepwise() ||
      std::all_of(r.rec.behaviours.begin(), r.rec.behaviours.end(),
                  [](const BehaviorResult& b) { return b.status == BehaviorStatus::kNormal; });
  if (redirect_) {  // stopped for a consensus redirect: on to the new target, or no target
    const int next = *redirect_;
    redirect_.reset();
    if (next < 0) {
      end_round("no-target", "outbid while driving; no target left to win", now);
      return;
    }
    if (loc_) {
      r.own = *loc_;
      r.rec.behaviours.clear();  // the flushed ones are not this drive's
      motion_->reset();
      start_motion(next, now);
      return;
    }
  }
  const net::Cell want = r.targets.at(static_cast<size_t>(r.target));
  if (stopped) {
    end_round("stopped", "STOP while moving", now);
  } else if (!motion_->outcome().empty()) {
    end_round(motion_->outcome(), motion_->detail(), now);
  } else if (!all_normal) {
    end_round("blocked", "a behaviour did not end NORMAL", now);
  } else if (!loc_ || !(loc_->cell == want)) {
    end_round("off-target", "odometry cell differs from the target cell", now);
  } else if (!strategy_->on_arrival(*this, now)) {  // a route's next task, if any, after holding it
    end_round("arrived", "", now);
  }
}

void AgentCore::redirect(int target, SimNanos now) {
  if (!round_) return;
  if (phase_ == AgentPhase::kStopping && !redirect_) return;  // the host's STOP: it wins
  if (phase_ == AgentPhase::kMoving || phase_ == AgentPhase::kStopping) {
    body_.flush();  // conclude() takes it from there once the body is idle
    phase_ = AgentPhase::kStopping;
    redirect_ = target;
    return;
  }
  if (target < 0) {
    end_round("no-target", "outbid; no target left to win", now);
    return;
  }
  if (loc_) round_->own = *loc_;
  motion_->reset();
  start_motion(target, now);
}

}  // namespace garcia::agents
