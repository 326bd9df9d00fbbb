#include "physics/robot_hardware.h"

namespace garcia {

const char* to_string(BehaviorStatus s) {
  switch (s) {
    case BehaviorStatus::kNormal:
      return "NORMAL";
    case BehaviorStatus::kStall:
      return "STALL";
    case BehaviorStatus::kFrontLeft:
      return "FRONT_LEFT";
    case BehaviorStatus::kFrontRight:
      return "FRONT_RIGHT";
    case BehaviorStatus::kRearLeft:
      return "REAR_LEFT";
    case BehaviorStatus::kRearRight:
      return "REAR_RIGHT";
    case BehaviorStatus::kSideLeft:
      return "SIDE_LEFT";
    case BehaviorStatus::kSideRight:
      return "SIDE_RIGHT";
    case BehaviorStatus::kFallLeft:
      return "FALL_LEFT";
    case BehaviorStatus::kFallRight:
      return "FALL_RIGHT";
    case BehaviorStatus::kAbort:
      return "ABORT";
    case BehaviorStatus::kNotExecuted:
      return "NOTEXECUTED";
    case BehaviorStatus::kWontExecute:
      return "WONTEXECUTE";
  }
  return "UNKNOWN";
}

}  // namespace garcia
