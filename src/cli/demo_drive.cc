#include "cli/demo_drive.h"

#include <numbers>

namespace garcia::cli {

void SquarePatrol::update(RobotHardware& hw) {
  for (const BehaviorResult& r : hw.take_results()) ++statuses_[to_string(r.status)];
  if (!hw.idle()) return;
  hw.queue_move(side_);
  hw.queue_pivot(-std::numbers::pi / 2);
  ++legs_;
}

}  // namespace garcia::cli
