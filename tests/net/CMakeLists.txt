# Tests of the net layer. Network tests use loopback 127.0.0.x and ports 20000-20999 only, a
# distinct block per TEST (ctest runs the TEST cases of a program in parallel).
garcia_add_test(net_codec_tests
  SOURCES codec_test.cc
  LIBS garcia_net)
# Real-endpoint address helpers (pure, no sockets).
garcia_add_test(net_realnet_address_tests
  SOURCES allow_list_test.cc address_range_test.cc
  LIBS garcia_net)
garcia_add_test(net_endpoint_tests
  SOURCES endpoint_test.cc
  LIBS garcia_net)
