garcia_add_test(physics_tests
  SOURCES garcia_body_test.cc
  LIBS garcia_physics)
