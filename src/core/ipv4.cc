#include "core/ipv4.h"

namespace garcia {

std::optional<std::uint32_t> parse_ipv4(std::string_view s) {
  std::uint32_t out = 0;
  std::size_t pos = 0;
  for (int octet = 0; octet < 4; ++octet) {
    if (octet > 0) {
      if (pos >= s.size() || s[pos] != '.') return std::nullopt;
      ++pos;
    }
    std::size_t start = pos;
    unsigned value = 0;
    while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9' && pos - start < 3) {
      value = value * 10 + static_cast<unsigned>(s[pos] - '0');
      ++pos;
    }
    std::size_t digits = pos - start;
    if (digits == 0 || value > 255) return std::nullopt;
    if (digits > 1 && s[start] == '0') return std::nullopt;  // "01" is not how inet_ntoa writes
    out = (out << 8) | value;
  }
  if (pos != s.size()) return std::nullopt;
  return out;
}

std::string format_ipv4(std::uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 0xff) + "." +
         std::to_string((a >> 8) & 0xff) + "." + std::to_string(a & 0xff);
}

bool address_less(std::string_view a, std::string_view b) {
  const auto x = parse_ipv4(a), y = parse_ipv4(b);
  if (x && y) return *x != *y ? *x < *y : a < b;
  if (x || y) return x.has_value();  // addresses first
  return a < b;
}

}  // namespace garcia
