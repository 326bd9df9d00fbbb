# Physics tests: one program (MuJoCo warnings fail a test, see physics_test_support.h).
garcia_add_test(physics_tests
  SOURCES garcia_body_test.cc generated_arena_test.cc obstacle_probe_test.cc occupancy_grid_test.cc
          pure_models_test.cc static_sight_test.cc
          ray_caster_test.cc scene_builder_test.cc
          tile_layout_test.cc tile_set_test.cc wheel_motor_test.cc world_test.cc
  LIBS garcia_physics garcia_physics_demo)
