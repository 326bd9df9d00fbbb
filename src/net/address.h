// IPv4 addresses as the protocol writes them (dotted quad, as inet_ntoa prints them), the
// thesis's ports, and the loopback layout of a simulated team.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/ipv4.h"

namespace garcia::net {

inline constexpr std::uint16_t kDefaultUdpPort = 8025;                // UDP_PORT of the listings
inline constexpr std::uint16_t kDefaultTcpPort = 8100;                // TCP_PORT of the listings
inline constexpr const char* kLoopbackBroadcast = "127.255.255.255";  // broadcast on lo
inline constexpr const char* kLoopbackHost = "127.0.0.2";  // default host (controller) address
inline constexpr int kMaxLoopbackRobots = 245;             // 127.0.0.10 .. 127.0.0.254

// Dotted-quad parsing, formatting and the canonical robot order (core/ipv4.h).
using garcia::address_less;
using garcia::format_ipv4;
using garcia::parse_ipv4;
// Robot i of a loopback team: 127.0.0.(10+i). Throws std::invalid_argument outside 0..244.
std::string loopback_robot_address(int i);

}  // namespace garcia::net
