# garcia_net: the wire protocol (codec), UDP/TCP transport, fault injection, message tap and the
# in-flight accounting for the lockstep clock.
add_library(garcia_net
  address.cc
  chunking.cc
  codec_format.cc
  codec_parse.cc
  directory.cc
  endpoint.cc
  fault.cc
  message.cc
  radio.cc
  radio_model.cc
  tap.cc
  tcp_client.cc
  tcp_server.cc
  udp_socket.cc
)
target_include_directories(garcia_net PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_net PUBLIC garcia_maps garcia_core nlohmann_json::nlohmann_json
                      PRIVATE garcia_warnings)
# Real endpoints: CONTROL-sender allow-list (--allow-hosts) and --bind/--broadcast address checks.
target_sources(garcia_net PRIVATE allow_list.cc address_range.cc)
