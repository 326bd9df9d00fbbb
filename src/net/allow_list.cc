#include "net/allow_list.h"

#include <charconv>
#include <stdexcept>

#include "net/address.h"

namespace garcia::net {
namespace {

std::uint32_t mask_of(int prefix_length) {
  return prefix_length == 0 ? 0u : ~std::uint32_t{0} << (32 - prefix_length);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

bool Cidr::contains(std::uint32_t address) const {
  return (address & mask_of(prefix_length)) == network;
}

std::string Cidr::to_string() const {
  return format_ipv4(network) + "/" + std::to_string(prefix_length);
}

Cidr parse_cidr(std::string_view text) {
  const std::string shown(text);
  const auto slash = text.find('/');
  const std::string_view address_part = text.substr(0, slash);
  const auto address = parse_ipv4(address_part);
  if (!address) {
    throw std::invalid_argument("allow-hosts entry '" + shown +
                                "': not an IPv4 address (write a.b.c.d or a.b.c.d/n)");
  }
  int prefix = 32;
  if (slash != std::string_view::npos) {
    const std::string_view p = text.substr(slash + 1);
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), prefix);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size() || p.front() == '+' ||
        prefix < 0 || prefix > 32 || (p.size() > 1 && p.front() == '0')) {
      throw std::invalid_argument("allow-hosts entry '" + shown +
                                  "': the prefix length after '/' must be a number 0..32");
    }
  }
  const std::uint32_t network = *address & mask_of(prefix);
  if (network != *address) {
    throw std::invalid_argument("allow-hosts entry '" + shown +
                                "': host bits are set; did you mean " + format_ipv4(network) + "/" +
                                std::to_string(prefix) + "?");
  }
  return Cidr{network, prefix};
}

AllowList::AllowList(std::vector<Cidr> blocks) : allow_all_(false), blocks_(std::move(blocks)) {}

AllowList AllowList::parse(std::string_view text) {
  if (trim(text).empty()) {
    throw std::invalid_argument(
        "allow-hosts: empty list; give CIDR blocks such as 10.77.0.2/32,10.77.1.0/24, or omit "
        "the option to allow every host");
  }
  std::vector<Cidr> blocks;
  while (true) {
    const auto comma = text.find(',');
    const std::string_view item = trim(text.substr(0, comma));
    if (item.empty()) {
      throw std::invalid_argument("allow-hosts: empty entry between commas in the list");
    }
    blocks.push_back(parse_cidr(item));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return AllowList(std::move(blocks));
}

bool AllowList::allows(std::uint32_t address) const {
  if (allow_all_) return true;
  for (const Cidr& block : blocks_) {
    if (block.contains(address)) return true;
  }
  return false;
}

bool AllowList::allows(std::string_view dotted) const {
  if (allow_all_) return true;
  const auto address = parse_ipv4(dotted);
  return address && allows(*address);
}

std::string AllowList::to_string() const {
  if (allow_all_) return "all";
  std::string out;
  for (const Cidr& block : blocks_) {
    if (!out.empty()) out += ",";
    out += block.to_string();
  }
  return out;
}

}  // namespace garcia::net
