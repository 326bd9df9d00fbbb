// Who may command the robots: a list of IPv4 CIDR blocks (`--allow-hosts CIDR[,CIDR]`).
// A CONTROL message whose sender is not in the list is logged and ignored by the receiver, so
// stray traffic on a shared lab network cannot STOP or QUIT a team. Pure: no sockets.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace garcia::net {

// One CIDR block: the addresses whose first `prefix_length` bits equal `network`'s.
struct Cidr {
  std::uint32_t network = 0;                   // host byte order, host bits zero
  int prefix_length = 0;                       // 0..32 (0 = every address)
  bool contains(std::uint32_t address) const;  // address (host order) inside the block
  std::string to_string() const;               // "a.b.c.d/n"
  bool operator==(const Cidr&) const = default;
};

// "a.b.c.d/n" or a bare "a.b.c.d" (= /32). Throws std::invalid_argument naming what is wrong
// (bad address, prefix outside 0..32, host bits set: "did you mean 10.77.0.0/24?").
Cidr parse_cidr(std::string_view text);

// The set of allowed CONTROL senders. Default-constructed: allow everyone, as the thesis does.
class AllowList {
 public:
  AllowList() = default;                         // allow all
  explicit AllowList(std::vector<Cidr> blocks);  // allow these blocks only (empty = nobody)
  // Parse "CIDR[,CIDR...]" (spaces around commas allowed). Throws std::invalid_argument on an
  // empty list, an empty item or a bad CIDR.
  static AllowList parse(std::string_view text);

  bool allow_all() const { return allow_all_; }  // no restriction configured
  bool allows(std::uint32_t address) const;      // host byte order
  bool allows(std::string_view dotted) const;    // false for a non-address (unless allow all)
  const std::vector<Cidr>& blocks() const { return blocks_; }  // the configured blocks
  std::string to_string() const;                               // "all" or "a.b.c.d/n,a.b.c.d/n"

 private:
  bool allow_all_ = true;     // true until blocks are given
  std::vector<Cidr> blocks_;  // allowed blocks when !allow_all_
};

}  // namespace garcia::net
