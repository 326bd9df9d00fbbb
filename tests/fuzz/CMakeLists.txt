# Replay of the committed fuzz corpus (fuzz/corpus/<fuzzer>/, grown by scripts/fuzz.sh) with the
# normal build: each fuzzer's LLVMFuzzerTestOneInput runs on every input, so a regression on an
# input the fuzzer once found fails ctest. Fuzzing itself needs clang: scripts/fuzz.sh.
set(FUZZ_DIR ${CMAKE_SOURCE_DIR}/fuzz)

# garcia_fuzz_replay(<fuzzer> <libs...>): builds <fuzzer>_replay from fuzz/<fuzzer>.cc and
# registers ctest fuzz_replay.<fuzzer> over fuzz/corpus/<fuzzer>/ (plus fuzz/seeds for the
# parser, whose input format they are).
function(garcia_fuzz_replay fuzzer)
  add_executable(${fuzzer}_replay ${FUZZ_DIR}/${fuzzer}.cc replay_main.cc)
  target_link_libraries(${fuzzer}_replay PRIVATE ${ARGN} garcia_warnings)
  set(dirs ${FUZZ_DIR}/corpus/${fuzzer})
  if(fuzzer STREQUAL "net_parse_fuzzer")
    list(APPEND dirs ${FUZZ_DIR}/seeds)
  endif()
  add_test(NAME fuzz_replay.${fuzzer} COMMAND ${fuzzer}_replay ${dirs})
  set_tests_properties(fuzz_replay.${fuzzer} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

garcia_fuzz_replay(net_parse_fuzzer garcia_net)
garcia_fuzz_replay(endpoint_receive_fuzzer garcia_net)
garcia_fuzz_replay(auth_verify_fuzzer garcia_net)
