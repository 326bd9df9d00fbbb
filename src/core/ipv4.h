// IPv4 addresses as text, the way the protocol writes them (dotted quad, as inet_ntoa prints
// them), and the canonical order of robots by address. Plain text handling, no sockets: the
// planners order robots by it as the network layer does (net/address.h re-exports it).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace garcia {

// Strict dotted quad: four decimal octets 0..255, no sign, no leading zeros, nothing else.
// Returns the address in host byte order.
std::optional<std::uint32_t> parse_ipv4(std::string_view s);
std::string format_ipv4(std::uint32_t host_order);  // "a.b.c.d"
// Canonical robot order: addresses ascending as 32-bit numbers ("127.0.0.9" < "127.0.0.10");
// text that is not a dotted quad sorts after every address, by its characters.
bool address_less(std::string_view a, std::string_view b);

}  // namespace garcia
