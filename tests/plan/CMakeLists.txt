# Tests of src/plan: every planner on the map grid, pure functions (no physics, no network).
garcia_add_test(plan_tests
  SOURCES thesis_grid_planner_test.cc direct_planner_test.cc astar_planner_test.cc
          prioritized_planner_test.cc grid_search_test.cc space_time_test.cc
          reservation_table_test.cc space_time_search_test.cc parking_test.cc planner_test.cc
  LIBS garcia_plan)
