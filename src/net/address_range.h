// Addresses of real interfaces for a team: `--bind 10.77.0.10-10.77.0.19` (an inclusive range
// or one address) and the checks that a `--broadcast` address reaches every bound address.
// Pure: no sockets (whether the addresses exist on an interface is the kernel's answer at bind).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace garcia::net {

inline constexpr std::uint32_t kLimitedBroadcast = 0xffffffffu;  // 255.255.255.255
inline constexpr std::size_t kMaxRangeAddresses = 4096;          // sanity cap on a --bind range

// An inclusive range of IPv4 unicast addresses, first <= last.
struct AddressRange {
  std::uint32_t first = 0;  // host byte order
  std::uint32_t last = 0;   // host byte order, >= first
  std::size_t size() const { return static_cast<std::size_t>(last - first) + 1; }  // count
  // The first `n` addresses as dotted quads. Throws std::invalid_argument when the range holds
  // fewer than n ("the range gives 10 addresses but 12 robots need one each: widen it").
  std::vector<std::string> take(std::size_t n) const;
  std::string to_string() const;  // "a.b.c.d-e.f.g.h" (or "a.b.c.d" for one address)
  bool operator==(const AddressRange&) const = default;
};

// "A-B" or "A". Throws std::invalid_argument on a bad address, B < A, more than
// kMaxRangeAddresses, or addresses that cannot be a host's own (0.0.0.0/8, multicast 224/4,
// 240/4 and 255.255.255.255).
AddressRange parse_address_range(std::string_view text);

// Whether `address` (host order) can be an interface's own unicast address.
bool is_bindable_unicast(std::uint32_t address);

// The longest prefix length p (8..30; shorter networks are not configured, and 127.255.255.255
// would otherwise pass as the broadcast of 0.0.0.0/1) for which `broadcast` is the directed
// broadcast of a /p network holding every address of `bound` as a host (neither network nor
// broadcast address); 0 for the limited broadcast 255.255.255.255 (reaches every directly attached
// host); -1 when `broadcast` reaches none of these prefixes.
int broadcast_prefix_length(std::uint32_t broadcast, const std::vector<std::uint32_t>& bound);

// Parse `broadcast` and require broadcast_prefix_length >= 0 for `bound` (dotted quads).
// Throws std::invalid_argument naming the first address the broadcast cannot reach and the
// broadcast address that would (e.g. "10.77.0.255 for a /24"). Returns the parsed address.
std::uint32_t check_broadcast(std::string_view broadcast, const std::vector<std::string>& bound);

}  // namespace garcia::net
