// The chunked extension (docs/protocol.md, "Messages over 512 bytes"): a TAR, PREF or XPREF
// whose thesis form does not fit in the 512-byte buffer travels as numbered parts
// (CONTROL|ip|TARC|..., Q|ip|PREFC|..., Q|ip|XPREFC|...), each at most 512 bytes. Every part
// names its group id (FNV-1a of the whole message's thesis bytes), its number, the part count
// and the entry total, so a receiver reassembles from any order, drops repeats and notices a
// missing part. A message that fits is never cut: thesis-sized teams send the thesis's bytes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "net/codec.h"

namespace garcia::net {

// FNV-1a (32 bit) of `bytes`: the group id of a chunked message.
std::uint32_t fnv1a32(std::string_view bytes);

// The bytes to send for `m`: its thesis form if that fits in kMaxMessageBytes, else the parts
// (TAR, PREF and XPREF only; anything else that does not fit comes back whole, and the
// endpoint refuses it as too long). `limit`: the bytes each piece may take (less than 512
// when the endpoint appends a tag, net/auth.h). Throws as format_message does.
std::vector<std::string> format_wire(const Message& m, const FormatOptions& options = {},
                                     std::size_t limit = kMaxMessageBytes);

// Collects parts and returns whole messages. Not thread-safe: one owner (an endpoint).
class Reassembler {
 public:
  struct Outcome {
    std::optional<Message> whole;       // the reassembled TAR / PREF / XPREF, once complete
    std::vector<std::string> problems;  // parts refused or sets given up, for the log
  };
  explicit Reassembler(std::size_t max_sets_per_sender = 8) : max_sets_(max_sets_per_sender) {}
  // One parsed part (`m.body` is a ControlTarPart or QueryPrefPart). A repeat of a part it
  // holds changes nothing; a part that contradicts its set (other part count or total) is
  // refused. When a set completes, older incomplete sets of the same sender and kind are
  // given up (reported with their missing part numbers), and so is the oldest set when the
  // sender already holds max_sets_per_sender of them, or all senders together kMaxSets.
  Outcome add(const Message& m);
  std::size_t pending() const { return sets_.size(); }  // incomplete sets held
  static constexpr std::size_t kMaxSets = 1024;         // held over all senders

 private:
  // sender, kind (0 TAR, 1 PREF, 2 XPREF), iteration (-1 for TAR and PREF), id
  using Key = std::tuple<std::string, int, int, std::uint32_t>;
  struct Set {
    int parts = 0, total = 0;
    std::uint64_t born = 0;    // arrival order, for eviction
    std::map<int, Body> have;  // part number -> part
  };
  std::optional<Message> assemble(const Key& key, const Set& set, std::string* problem) const;
  static std::string missing(const Key& key, const Set& set);  // "PREFC 1a2b3c4d from ...: ..."
  std::size_t max_sets_;
  std::uint64_t counter_ = 0;
  std::map<Key, Set> sets_;
};

// Parse bytes made by format_wire (one whole message or all its parts) back to one message:
// what every receiver will see. ok only if every part parses and they reassemble.
ParseResult parse_wire(const std::vector<std::string>& bytes, const ParseContext& context = {});

}  // namespace garcia::net
