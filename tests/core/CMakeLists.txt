garcia_add_test(core_tests
  SOURCES data_dir_test.cc lockstep_gate_test.cc log_test.cc rng_test.cc process_stats_test.cc
  LIBS garcia_core)
