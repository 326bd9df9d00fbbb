#include "physics/wheel_motor.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "physics_test_support.h"

namespace garcia {
namespace {

using testing::at;

class WheelMotorTest : public testing::PhysicsTest {
 protected:
  static std::string robot_path() {
    return (std::filesystem::path(GARCIA_MODELS_DIR) / "garcia.xml").string();
  }
  static std::unique_ptr<World> world(WheelDrive wheels, std::vector<RobotPlacement> robots) {
    SceneSpec spec;
    spec.arena = "thesis-10x8";
    spec.models_dir = GARCIA_MODELS_DIR;
    spec.robots = std::move(robots);
    spec.wheels = wheels;
    return std::make_unique<World>(build_scene(spec));
  }
};

TEST_F(WheelMotorTest, ReadsTheTemplatesVelocityServoGains) {
  const WheelMotorParams p = read_wheel_motor(robot_path(), "left_motor");
  EXPECT_DOUBLE_EQ(p.gain, 0.4);  // garcia.xml, default class "garcia": kv
  EXPECT_DOUBLE_EQ(p.bias[0], 0);
  EXPECT_DOUBLE_EQ(p.bias[1], 0);
  EXPECT_DOUBLE_EQ(p.bias[2], -0.4);
  EXPECT_DOUBLE_EQ(p.gear, 1);
  EXPECT_TRUE(p.ctrl_limited);
  EXPECT_DOUBLE_EQ(p.ctrl_range[0], -9);
  EXPECT_DOUBLE_EQ(p.ctrl_range[1], 9);
  EXPECT_TRUE(p.force_limited);
  EXPECT_DOUBLE_EQ(p.force_range[0], -0.35);
  EXPECT_DOUBLE_EQ(p.force_range[1], 0.35);
  EXPECT_THROW(read_wheel_motor(robot_path(), "no_such_motor"), std::runtime_error);
  EXPECT_THROW(read_wheel_motor("no/such/robot.xml", "left_motor"), std::runtime_error);
}

TEST_F(WheelMotorTest, TorqueEqualsMujocosActuatorForceBitForBit) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(robot_path().c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(m) << error;
  MjDataPtr d(mj_makeData(m.get()));
  const int id = mj_name2id(m.get(), mjOBJ_ACTUATOR, "left_motor");
  const WheelMotorParams p = wheel_motor_params(m.get(), id);
  const int j = m->actuator_trnid[2 * id];
  const int dof = m->jnt_dofadr[j], qadr = m->jnt_qposadr[j];
  int clamped_ctrl = 0, clamped_force = 0;
  for (double ctrl : {-12.0, -9.0, -3.3, 0.0, 0.7, 7.87, 9.84}) {
    for (double qvel : {-10.0, -1.1, 0.0, 0.3, 7.9, 20.0}) {
      d->ctrl[id] = ctrl;
      d->qvel[dof] = qvel;
      d->qpos[qadr] = 1.234;
      mj_forward(m.get(), d.get());
      const double want = d->qfrc_actuator[dof];
      EXPECT_EQ(wheel_motor_torque(p, ctrl, d->qpos[qadr], qvel), want)
          << "ctrl " << ctrl << " qvel " << qvel;
      if (std::abs(ctrl) > 9) ++clamped_ctrl;
      if (std::abs(want) == 0.35) ++clamped_force;
    }
  }
  EXPECT_GT(clamped_ctrl, 0);  // the sweep reaches both limits
  EXPECT_GT(clamped_force, 0);
}

TEST_F(WheelMotorTest, ANonServoActuatorIsRefused) {
  const auto path = std::filesystem::path(GARCIA_BINARY_DIR) / "wheel_motor_test_motor.xml";
  std::ofstream(path) << "<mujoco><worldbody><body><joint name=\"j\" type=\"hinge\"/>"
                         "<geom size=\"0.1\"/></body></worldbody>"
                         "<actuator><motor joint=\"j\"/></actuator></mujoco>";
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(path.string().c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(m) << error;
  EXPECT_THROW(wheel_motor_params(m.get(), 0), std::invalid_argument);
  EXPECT_THROW(wheel_motor_params(m.get(), 1), std::invalid_argument);
}

// The World's servo and MuJoCo's actuators give the same wheel speed traces, bit for bit: a
// move, a pivot, timed wheel speeds and a push into another robot (contacts).
TEST_F(WheelMotorTest, WheelSpeedTracesMatchTheActuatorsExactly) {
  const std::vector<RobotPlacement> robots = {at(0, -1.5, maps::kYawNorth), at(0, -0.9, maps::kYawSouth),
                                              at(1, 0, maps::kYawEast)};
  auto a = world(WheelDrive::kMujocoActuators, robots);
  auto b = world(WheelDrive::kAppliedTorque, robots);
  EXPECT_EQ(a->model()->nu, 6);
  EXPECT_EQ(b->model()->nu, 0);
  for (World* w : {a.get(), b.get()}) {
    w->body(0).queue_move(1.0);  // into robot 1, which drives at it too
    w->body(1).queue_move(0.3);
    w->body(2).queue_move(0.4);
    w->body(2).queue_pivot(std::numbers::pi / 2);
    w->body(2).queue_wheels(0.2, -0.1, 1.5);
  }
  double max_speed = 0;
  for (int t = 0; t < 600; ++t) {
    a->tick();
    b->tick();
    for (int i = 0; i < 3; ++i) {
      for (int s = 0; s < 2; ++s) {
        const int dof = a->scene().robots[i].wheel_dof[s];
        ASSERT_EQ(a->data()->qvel[dof], b->data()->qvel[dof])
            << "robot " << i << " wheel " << s << " tick " << t;
        max_speed = std::max(max_speed, std::abs(a->data()->qvel[dof]));
      }
    }
  }
  EXPECT_GT(max_speed, 5.0);  // the wheels really turned (rad/s)
  for (int q = 0; q < a->model()->nq; ++q) EXPECT_EQ(a->data()->qpos[q], b->data()->qpos[q]);
  EXPECT_FALSE(a->collisions().empty());
  EXPECT_EQ(a->collisions().size(), b->collisions().size());
}

}  // namespace
}  // namespace garcia
