# Episode layer tests. Network tests use ports 22000-23999 on loopback, distinct per TEST case.
garcia_add_test(episode_tests
  SOURCES scenario_json_test.cc
  LIBS garcia_episode)
