garcia_add_test(physics_tests
  SOURCES garcia_body_test.cc scene_builder_test.cc
  LIBS garcia_physics)
