# Tests of the net layer. Network tests use loopback 127.0.0.x and their file's ports only
# (tests/port_blocks.cmake), a distinct block per TEST (ctest runs the TEST cases of a program in
# parallel).
garcia_add_test(net_codec_tests
  SOURCES codec_test.cc chunking_test.cc address_test.cc
  LIBS garcia_net)
garcia_add_test(net_endpoint_tests
  SOURCES endpoint_test.cc endpoint_lockstep_test.cc endpoint_retry_test.cc fault_test.cc
          endpoint_oversize_test.cc tcp_server_test.cc radio_test.cc
  LIBS garcia_net)
# Control auth (net/auth.h): pure tests, and real sockets on ports 34000-34099.
garcia_add_test(net_auth_tests
  SOURCES auth_test.cc endpoint_auth_test.cc
  LIBS garcia_net)
