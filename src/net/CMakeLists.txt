# garcia_net: the wire protocol (codec), UDP/TCP transport, fault injection, message tap and the
# in-flight accounting for the lockstep clock.
add_library(garcia_net
  address.cc
  auth.cc
  auth_crypto.cc
  chunking.cc
  codec_format.cc
  codec_parse.cc
  directory.cc
  endpoint.cc
  fault.cc
  key_file.cc
  message.cc
  radio.cc
  radio_model.cc
  replay_window.cc
  tap.cc
  tcp_client.cc
  tcp_server.cc
  udp_socket.cc
)
target_include_directories(garcia_net PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Control auth (net/auth.h): HKDF-SHA256 and HMAC-SHA256 from OpenSSL's libcrypto.
find_package(OpenSSL 3.0 REQUIRED COMPONENTS Crypto)
target_link_libraries(garcia_net PUBLIC garcia_maps garcia_core nlohmann_json::nlohmann_json
                      PRIVATE garcia_warnings OpenSSL::Crypto)
# Real endpoints: CONTROL-sender allow-list (--allow-hosts) and --bind/--broadcast address checks.
target_sources(garcia_net PRIVATE allow_list.cc address_range.cc)
