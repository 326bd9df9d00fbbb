// The Garcia's wheel motors without MuJoCo actuators: the same velocity servo that the model's
// <velocity> actuators define (torque = kv * (target - wheel speed), target and torque clamped to
// the model's ranges), computed by the World before every physics step and written into
// mjData::qfrc_applied at the wheel dofs. MuJoCo 2.2.2 keeps a dense nu x nv actuator moment
// matrix and multiplies it every step, which grows as N^2 with N robots; this does not.
// The parameters are read from the robot template's compiled actuators, so the gains stay the
// model's own (models/garcia.xml, default class "garcia").
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace garcia {

// One wheel's servo, as MuJoCo's actuator fields give it (fixed gain, affine bias, no dynamics,
// joint transmission).
struct WheelMotorParams {
  double gain = 0;                 // gainprm[0]: kv, N m per rad/s of target
  double bias[3] = {0, 0, 0};      // biasprm[0..2]: constant, per joint angle, per joint speed
  double gear = 1;                 // gear[0]: torque and speed ratio of the joint transmission
  bool ctrl_limited = false;       // clamp the target to ctrl_range
  double ctrl_range[2] = {0, 0};   // rad/s
  bool force_limited = false;      // clamp the torque to force_range
  double force_range[2] = {0, 0};  // N m
};

// The params of actuator `id` of `m`. Throws std::invalid_argument if it is not a fixed-gain,
// affine-bias, dynamics-free actuator on a joint (the only kind this motor reproduces).
WheelMotorParams wheel_motor_params(const mjModel* m, int id);

// The params of the actuator called `actuator` in the MJCF file `robot_path` compiled alone.
// Throws std::runtime_error if the file does not compile or has no such actuator.
WheelMotorParams read_wheel_motor(const std::string& robot_path, const std::string& actuator);

// The joint torque for target speed `ctrl` (rad/s) at joint angle `qpos` and speed `qvel`,
// in the same operations and order as MuJoCo 2.2.2's actuation, so the result is bit-identical.
inline double wheel_motor_torque(const WheelMotorParams& p, double ctrl, double qpos, double qvel) {
  if (p.ctrl_limited) ctrl = mju_clip(ctrl, p.ctrl_range[0], p.ctrl_range[1]);
  const double length = p.gear * qpos, velocity = p.gear * qvel;
  double force = p.gain * ctrl + (p.bias[0] + p.bias[1] * length + p.bias[2] * velocity);
  if (p.force_limited) force = mju_clip(force, p.force_range[0], p.force_range[1]);
  return p.gear * force;
}

// A blocked wheel (a jam: the scenario's stall event, docs/missions.md): the joint torque that
// holds the hinge at angle `hold` (rad) against whatever drives it. It stops the wheel within
// one physics step of `timestep` s (a damper of `inertia` / timestep, `inertia` being the
// wheel dof's diagonal of the mass matrix, kg m^2: stable under explicit Euler) and pulls the
// angle back to `hold` over `return_s` s, clamped to +-max_torque (N m). The motor's own torque
// goes into the jam, so the wheel turns only if the ground drags it harder than max_torque.
inline double wheel_brake_torque(double inertia, double timestep, double qpos, double qvel,
                                 double hold, double max_torque, double return_s) {
  const double torque = -(inertia / timestep) * (qvel + (qpos - hold) / return_s);
  return mju_clip(torque, -max_torque, max_torque);
}

}  // namespace garcia
