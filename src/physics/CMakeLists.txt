# garcia_physics: scene composition (arena + N Garcias), the World (MuJoCo model/data, clock,
# lockstep gate, step order), the Garcia hardware (behaviours, encoders, odometry, IR, edges),
# ray broad phase and ground-truth events.
add_library(garcia_physics
  contact_monitor.cc
  demo_drive.cc
  garcia_body.cc
  physics_bench.cc
  ray_caster.cc
  robot_hardware.cc
  scene_builder.cc
  world.cc
)
target_include_directories(garcia_physics PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_physics
  PUBLIC garcia_core mujoco::mujoco Eigen3::Eigen
  PRIVATE tinyxml2::tinyxml2 garcia_warnings)
target_compile_definitions(garcia_physics PRIVATE GARCIA_MODELS_DIR="${GARCIA_MODELS_DIR}")
