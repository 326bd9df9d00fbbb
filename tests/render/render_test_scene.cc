#include "render_test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

namespace garcia::render::testing {
namespace {

const char kArena[] = R"(
<mujoco model="render-test-arena">
  <visual><quality shadowsize="1024"/></visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1=".82 .82 .80" rgb2=".74 .74 .72"
             width="64" height="64"/>
    <material name="floor" texture="checker" texrepeat="5 4" specular="0"/>
    <material name="robot" rgba=".3 .3 .33 1" specular="0"/>
    <material name="blue" rgba="0 0 1 1" emission="1" specular="0" shininess="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2.5 2 0.1" material="floor"/>
    <geom name="tile" type="box" pos="1.85 -0.35 0.001" size="0.1 0.1 0.001" material="blue"
          contype="0" conaffinity="0"/>
    <body name="r0" pos="-2.25 -1.75 0.06"><freejoint/>
      <geom type="box" size="0.136 0.0965 0.05" material="robot"/></body>
    <body name="r1" pos="0.25 -1.75 0.06"><freejoint/>
      <geom type="box" size="0.136 0.0965 0.05" material="robot"/></body>
    <body name="r2" pos="-2.25 1.75 0.06"><freejoint/>
      <geom type="box" size="0.136 0.0965 0.05" material="robot"/></body>
  </worldbody>
</mujoco>)";

void record_warning(const char* msg) {
  WarningTrap::warnings().emplace_back(msg);
}

}  // namespace

WarningTrap::WarningTrap() {
  warnings().clear();
  mju_user_warning = record_warning;
}

WarningTrap::~WarningTrap() {
  mju_user_warning = nullptr;
}

std::vector<std::string>& WarningTrap::warnings() {
  static std::vector<std::string> w;
  return w;
}

mjModel* load_test_model() {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "arena.xml", static_cast<int>(sizeof kArena - 1));
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "arena.xml")], kArena, sizeof kArena - 1);
  char err[1000] = "";
  mjModel* m = mj_loadXML("arena.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (m == nullptr) ADD_FAILURE() << "test arena: " << err;
  return m;
}

maps::GridSpec test_grid() {
  return maps::GridSpec{8, 10, 0.5, -2.5, 2.0};
}

std::vector<PoseSample> drive(const maps::GridSpec& g,
                              const std::vector<std::pair<int, int>>& cells, double t0) {
  std::vector<PoseSample> out;
  const double dt = 0.1, speed = 0.2, turn = 1.0;
  double t = t0;
  double x = g.cell_center_x(cells[0].second), y = g.cell_center_y(cells[0].first);
  double yaw = std::numbers::pi / 2;  // facing North, as the thesis's robots start
  out.push_back({t, x, y, yaw});
  for (std::size_t k = 1; k < cells.size(); ++k) {
    const double tx = g.cell_center_x(cells[k].second), ty = g.cell_center_y(cells[k].first);
    const double heading = std::atan2(ty - y, tx - x);
    const double dyaw = std::remainder(heading - yaw, 2 * std::numbers::pi);
    const int nturn = static_cast<int>(std::ceil(std::fabs(dyaw) / (turn * dt)));
    for (int i = 1; i <= nturn; ++i) out.push_back({t += dt, x, y, yaw + dyaw * i / nturn});
    yaw = heading;
    const double len = std::hypot(tx - x, ty - y);
    const int nmove = static_cast<int>(std::ceil(len / (speed * dt)));
    const double x0 = x, y0 = y;
    for (int i = 1; i <= nmove; ++i) {
      x = x0 + (tx - x0) * i / nmove;
      y = y0 + (ty - y0) * i / nmove;
      out.push_back({t += dt, x, y, yaw});
    }
  }
  return out;
}

std::vector<std::pair<int, int>> test_route(int i) {
  switch (i) {
    case 0:
      return {{7, 0}, {3, 0}, {3, 3}};  // North, then East to target 0
    case 1:
      return {{7, 5}, {5, 7}, {1, 7}};  // diagonal NE, then North to target 1
    default:
      return {{0, 0}, {0, 4}};  // East along the top row to target 2
  }
}

PathScene test_scene(bool bodies) {
  PathScene s;
  s.grid = test_grid();
  s.title = "render test: 3 robots, 4 targets";
  s.targets = {{3, 3, ""}, {1, 7, ""}, {0, 4, ""}, {5, 2, ""}};
  const char* names[] = {"garcia0 (127.0.0.1:7001)", "garcia1 (127.0.0.1:7002)",
                         "garcia2 (127.0.0.1:7003)"};
  for (int i = 0; i < 3; ++i) {
    RobotTrack r;
    r.name = names[i];
    r.samples = drive(s.grid, test_route(i));
    if (bodies) r.body = "r" + std::to_string(i);
    s.robots.push_back(r);
  }
  return s;
}

PathScene crowd_scene(int n, int rows, int cols, unsigned seed) {
  PathScene s;
  s.grid = maps::GridSpec{rows, cols, 0.3, 0.0, 0.0};
  s.title = "crowd: " + std::to_string(n) + " robots x " + std::to_string(n) + " targets";
  std::vector<int> cells(static_cast<std::size_t>(rows * cols));
  for (std::size_t k = 0; k < cells.size(); ++k) cells[k] = static_cast<int>(k);
  std::mt19937 rng(seed);  // raw draws: the same cells with every standard library
  for (std::size_t k = cells.size() - 1; k > 0; --k) {
    std::swap(cells[k], cells[rng() % (k + 1)]);
  }
  for (int i = 0; i < n; ++i) {
    const int start = cells[static_cast<std::size_t>(i)];
    const int goal = cells[static_cast<std::size_t>(n + i)];
    const std::pair<int, int> a{start / cols, start % cols}, b{goal / cols, goal % cols};
    std::vector<std::pair<int, int>> route = {a};
    if (a.second != b.second) route.push_back({a.first, b.second});
    if (a.first != b.first) route.push_back(b);
    RobotTrack r;
    r.name = "r" + std::to_string(i) + " 127.0.0." + std::to_string(10 + i);
    r.samples = drive(s.grid, route);
    TargetMark t{b.first, b.second, "t" + std::to_string(i)};
    t.judged = true;
    t.served_s = r.samples.back().t;
    t.served_by = i;
    s.targets.push_back(t);
    s.robots.push_back(std::move(r));
  }
  return s;
}

}  // namespace garcia::render::testing
