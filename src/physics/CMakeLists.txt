# garcia_hardware: the seam between a robot's mind and its body, without MuJoCo: the
# RobotHardware interface (shaped like the Garcia API), behaviour statuses, poses and the grid.
# Agents link this and nothing else of physics, so agent code that calls MuJoCo fails to link.
add_library(garcia_hardware robot_hardware.cc)
target_include_directories(garcia_hardware PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_hardware PUBLIC garcia_maps garcia_core PRIVATE garcia_warnings)

# garcia_physics: scene composition (arena + N Garcias), the World (MuJoCo model/data, clock,
# lockstep gate, step order), the Garcia hardware (behaviours, encoders, odometry, IR, edges),
# ray broad phase and ground-truth events.

add_library(garcia_physics
  contact_monitor.cc
  garcia_body.cc
  wheel_motor.cc
  obstacle_probe.cc
  occupancy_grid.cc
  placements.cc
  ray_caster.cc
  generated_arena.cc
  scene_builder.cc
  static_sight.cc
  step_pool.cc
  tile_layout.cc
  tile_set.cc
  world.cc
)
target_include_directories(garcia_physics PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_physics
  PUBLIC garcia_hardware garcia_core mujoco::mujoco
  PRIVATE tinyxml2::tinyxml2 garcia_warnings)
