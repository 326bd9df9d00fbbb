#include "physics/wheel_motor.h"

#include <memory>
#include <stdexcept>

#include "physics/mujoco_ptr.h"

namespace garcia {

WheelMotorParams wheel_motor_params(const mjModel* m, int id) {
  if (m == nullptr || id < 0 || id >= m->nu) {
    throw std::invalid_argument("wheel motor: no actuator " + std::to_string(id));
  }
  const char* name = mj_id2name(m, mjOBJ_ACTUATOR, id);
  const std::string label = name != nullptr ? name : std::to_string(id);
  if (m->actuator_trntype[id] != mjTRN_JOINT || m->actuator_dyntype[id] != mjDYN_NONE ||
      m->actuator_gaintype[id] != mjGAIN_FIXED || m->actuator_biastype[id] != mjBIAS_AFFINE) {
    throw std::invalid_argument("wheel motor '" + label +
                                "' must be a <velocity> (or other fixed-gain, affine-bias) "
                                "actuator on a joint, without activation dynamics");
  }
  const int j = m->actuator_trnid[2 * id];
  if (j < 0 || m->jnt_type[j] != mjJNT_HINGE) {
    throw std::invalid_argument("wheel motor '" + label + "' must drive a hinge joint");
  }
  WheelMotorParams p;
  p.gain = m->actuator_gainprm[mjNGAIN * id];
  for (int k = 0; k < 3; ++k) p.bias[k] = m->actuator_biasprm[mjNBIAS * id + k];
  p.gear = m->actuator_gear[6 * id];
  p.ctrl_limited = m->actuator_ctrllimited[id] != 0;
  p.force_limited = m->actuator_forcelimited[id] != 0;
  for (int k = 0; k < 2; ++k) {
    p.ctrl_range[k] = m->actuator_ctrlrange[2 * id + k];
    p.force_range[k] = m->actuator_forcerange[2 * id + k];
  }
  return p;
}

WheelMotorParams read_wheel_motor(const std::string& robot_path, const std::string& actuator) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(robot_path.c_str(), nullptr, error, sizeof error));
  if (!m) {
    throw std::runtime_error("robot model '" + robot_path + "' does not compile alone: " + error);
  }
  const int id = mj_name2id(m.get(), mjOBJ_ACTUATOR, actuator.c_str());
  if (id < 0) {
    throw std::runtime_error("robot model '" + robot_path + "' has no actuator '" + actuator +
                             "' (the wheel motors' gains are read from it)");
  }
  return wheel_motor_params(m.get(), id);
}

}  // namespace garcia
