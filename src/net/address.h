// IPv4 addresses as the protocol writes them (dotted quad, as inet_ntoa prints them), the
// thesis's ports, and the loopback layout of a simulated team.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace garcia::net {

inline constexpr std::uint16_t kDefaultUdpPort = 8025;                // UDP_PORT of the listings
inline constexpr std::uint16_t kDefaultTcpPort = 8100;                // TCP_PORT of the listings
inline constexpr const char* kLoopbackBroadcast = "127.255.255.255";  // broadcast on lo
inline constexpr const char* kLoopbackHost = "127.0.0.2";  // default host (controller) address
inline constexpr int kMaxLoopbackRobots = 245;             // 127.0.0.10 .. 127.0.0.254

// Strict dotted quad: four decimal octets 0..255, no sign, no leading zeros, nothing else.
// Returns the address in host byte order.
std::optional<std::uint32_t> parse_ipv4(std::string_view s);
std::string format_ipv4(std::uint32_t host_order);  // "a.b.c.d"
// Canonical robot order: addresses ascending as 32-bit numbers ("127.0.0.9" < "127.0.0.10");
// text that is not a dotted quad sorts after every address, by its characters.
bool address_less(std::string_view a, std::string_view b);
// Robot i of a loopback team: 127.0.0.(10+i). Throws std::invalid_argument outside 0..244.
std::string loopback_robot_address(int i);

}  // namespace garcia::net
