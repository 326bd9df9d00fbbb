#include "net/address_range.h"

#include <stdexcept>

#include "net/address.h"

namespace garcia::net {
namespace {

std::uint32_t parse_or_throw(std::string_view text, const char* what) {
  const auto a = parse_ipv4(text);
  if (!a) {
    throw std::invalid_argument(std::string(what) + " '" + std::string(text) +
                                "' is not a dotted IPv4 address (write e.g. 10.77.0.10)");
  }
  return *a;
}

std::uint32_t host_mask(int prefix_length) {
  return prefix_length == 32 ? 0u : ~std::uint32_t{0} >> prefix_length;
}

}  // namespace

bool is_bindable_unicast(std::uint32_t a) {
  const std::uint32_t top = a >> 24;
  return top != 0 && top < 224;  // not 0/8, not multicast 224/4, not 240/4 or 255.255.255.255
}

std::vector<std::string> AddressRange::take(std::size_t n) const {
  if (n > size()) {
    throw std::invalid_argument("--bind " + to_string() + " gives " + std::to_string(size()) +
                                " address(es) but " + std::to_string(n) +
                                " robots need one each: widen the range");
  }
  std::vector<std::string> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(format_ipv4(first + static_cast<std::uint32_t>(i)));
  return out;
}

std::string AddressRange::to_string() const {
  if (first == last) return format_ipv4(first);
  return format_ipv4(first) + "-" + format_ipv4(last);
}

AddressRange parse_address_range(std::string_view text) {
  const auto dash = text.find('-');
  AddressRange r;
  r.first = parse_or_throw(text.substr(0, dash), "--bind address");
  r.last = dash == std::string_view::npos ? r.first
                                          : parse_or_throw(text.substr(dash + 1), "--bind address");
  if (r.last < r.first) {
    throw std::invalid_argument("--bind " + std::string(text) +
                                ": the range ends before it starts; write LOW-HIGH");
  }
  if (r.size() > kMaxRangeAddresses) {
    throw std::invalid_argument("--bind " + std::string(text) + " spans " +
                                std::to_string(r.size()) + " addresses; at most " +
                                std::to_string(kMaxRangeAddresses) + " are allowed");
  }
  for (const std::uint32_t end : {r.first, r.last}) {
    if (!is_bindable_unicast(end)) {
      throw std::invalid_argument("--bind " + std::string(text) + ": " + format_ipv4(end) +
                                  " cannot be an interface's own address (0/8, multicast and "
                                  "240/4 are not); give unicast addresses");
    }
  }
  // The range is contiguous and 1..223 at both ends, so no address in between is reserved.
  return r;
}

int broadcast_prefix_length(std::uint32_t broadcast, const std::vector<std::uint32_t>& bound) {
  if (broadcast == kLimitedBroadcast) return 0;
  for (int p = 30; p >= 8; --p) {
    const std::uint32_t hosts = host_mask(p);
    if ((broadcast & hosts) != hosts) continue;  // not all host bits set: not this prefix
    const std::uint32_t network = broadcast & ~hosts;
    bool all_inside = true;
    for (const std::uint32_t a : bound) {
      if ((a & ~hosts) != network || a == network || a == broadcast) {
        all_inside = false;
        break;
      }
    }
    if (all_inside) return p;
  }
  return -1;
}

std::uint32_t check_broadcast(std::string_view broadcast, const std::vector<std::string>& bound) {
  const std::uint32_t b = parse_or_throw(broadcast, "--broadcast address");
  std::vector<std::uint32_t> addresses;
  addresses.reserve(bound.size());
  for (const std::string& s : bound) addresses.push_back(parse_or_throw(s, "bound address"));
  if (broadcast_prefix_length(b, addresses) >= 0) return b;
  // Name the first address that breaks it, and what its /24 broadcast would be (a common LAN).
  for (const std::uint32_t a : addresses) {
    if (broadcast_prefix_length(b, {a}) < 0) {
      throw std::invalid_argument(
          "--broadcast " + std::string(broadcast) + " does not reach " + format_ipv4(a) +
          ": it must be the broadcast address of a subnet holding every bound address (e.g. " +
          format_ipv4(a | 0xffu) + " for a /24, or 255.255.255.255)");
    }
  }
  throw std::invalid_argument("--broadcast " + std::string(broadcast) +
                              " is not the broadcast address of one subnet holding all of " +
                              std::to_string(addresses.size()) +
                              " bound addresses; use the subnet's broadcast (host bits all 1)");
}

}  // namespace garcia::net
