// Typed messages of the Garcia team protocol (docs/protocol.md) and its extensions. Pure data:
// formatting and parsing live in codec.h. Field 1 of every message is the sender's IPv4
// address, kept here as text exactly as it appeared on the wire (dotted quad, validated).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/cell.h"
#include "maps/compass.h"
#include "maps/grid.h"

namespace garcia::net {

// Facing as the host types it, upper-cased (docs/protocol.md); kUnknown is "u" (maps/compass.h).
using maps::Dir;

// A grid cell (core/cell.h); kUnsetCell (9999) in both fields = unknown, as in the listings.
using garcia::Cell;
using garcia::kUnsetCell;
using garcia::kUnsetLocation;
inline constexpr int kMaxRowsCols = maps::kMaxRowsCols;  // MAX_ROWS_COLS (100)
inline constexpr std::size_t kMaxMessageBytes = 512;  // BUFFER_SIZE

// One preference entry of PREF: (value, target key "t<j>"), kept as on the wire.
struct PrefEntry {
  float value = 0;  // distance (column-decided) or selection variable (coupled selection)
  std::string key;  // "t<j>"
  int target = -1;  // j parsed from key
  bool operator==(const PrefEntry&) const = default;
};

// --- host to robots: CONTROL|<host-ip>|... ---
struct ControlMap {
  int rows = 0;
  int cols = 0;
  bool operator==(const ControlMap&) const = default;
};
struct ControlLoc {
  Cell cell = kUnsetLocation;
  Dir dir = Dir::kUnknown;
  bool operator==(const ControlLoc&) const = default;
};
struct ControlTar {
  std::vector<Cell> targets;
  bool operator==(const ControlTar&) const = default;
};
struct ControlBegin {
  bool operator==(const ControlBegin&) const = default;
};
struct ControlStop {
  bool operator==(const ControlStop&) const = default;
};
struct ControlQuit {
  bool operator==(const ControlQuit&) const = default;
};

// --- robot to robots ---
// BEACON|ip  or  BEACON|ip|LOC|r|c|d
struct Beacon {
  std::optional<ControlLoc> loc;
  bool operator==(const Beacon&) const = default;
};
struct QueryWhere {
  bool operator==(const QueryWhere&) const = default;
};  // Q|ip|WHERE
struct QueryWhat {
  bool operator==(const QueryWhat&) const = default;
};  // Q|ip|WHAT
struct QueryLoc {
  Cell cell = kUnsetLocation;
  Dir dir = Dir::kUnknown;
  bool operator==(const QueryLoc&) const = default;
};  // Q|ip|LOC|r|c|d
struct QueryPref {
  std::vector<PrefEntry> entries;
  bool operator==(const QueryPref&) const = default;
};  // Q|ip|PREF|n|v|k...

// --- extensions (thesis endpoints ignore unknown types, so these are safe to send) ---
// Q|ip|XPREF|<iter>|<n>|<v0>|<k0>|...: an iteration-tagged preference row, for distributed
// iterative allocators (coupled selection exchanges its row every iteration).
struct QueryIterPref {
  int iteration = 0;               // 0-based iteration the row belongs to
  std::vector<PrefEntry> entries;  // as in PREF
  bool operator==(const QueryIterPref&) const = default;
};
// Q|ip|BID|<round>|<target or -1>|<amount>: one robot's bid in a synchronous auction round
// (target -1 = no bid this round, sent so that every robot can close the round).
struct QueryBid {
  int round = 0;      // 0-based auction round
  int target = -1;    // target index bid on, -1 for none
  double amount = 0;  // bid (price increment included)
  bool operator==(const QueryBid&) const = default;
};
// Q|ip|DONE|r|c: the sender has served the target on cell (r, c) (held it for its service time);
// robots of an autonomous mission drop that cell from their open targets (docs/missions.md).
struct QueryDone {
  Cell cell = kUnsetLocation;  // the served target's cell
  bool operator==(const QueryDone&) const = default;
};
// Q|ip|IDLE|k: the sender is idle after its k-th decision round and ready for the next one;
// repeated with each beacon while idle (an autonomous mission's team starts rounds on these).
struct QueryIdle {
  int rounds = 0;  // k: decision rounds the sender has begun so far
  bool operator==(const QueryIdle&) const = default;
};

// Q|ip|CBBA|<iter>|<k>|a_0|s_0|...|a_k-1|s_k-1|<m>|y_0|w_0|...|y_m-1|w_m-1: one robot's
// consensus-based bundle algorithm broadcast (docs/protocol.md, "CBBA"): the k robots it has
// news of with their timestamps (sim seconds), then per target its winning bid y and winner w
// (an index into the k robots, -1: none).
struct QueryCbba {
  int iteration = 0;                // the sender's broadcast count (for the tap; not used)
  std::vector<std::string> agents;  // dotted IPv4 of the robots the vectors name
  std::vector<double> times;        // s: per agent, when the sender last had news of it (>= 0)
  std::vector<double> bids;         // y: per target, the highest bid it knows (>= 0)
  std::vector<int> winners;         // z: per target, an index into agents, or -1
  bool operator==(const QueryCbba&) const = default;
};
// Q|ip|VFC|<address>: the sender's virtual fusion centre is <address> (itself when it is one);
// broadcast with each beacon when the team relays (docs/radio.md, "Fusion centres").
struct QueryVfc {
  std::string vfc;  // dotted IPv4
  bool operator==(const QueryVfc&) const = default;
};
// Q|ip|RELAY|<hops>|<message>: a robot's message forwarded by a fusion centre or a robot between
// groups; <message> is the original, whole (BEACON, PREF, PREFC, XPREF, XPREFC or BID, never a
// RELAY), and <hops> the radio hops it has travelled when this copy is received.
struct QueryRelay {
  int hops = 2;       // 1 would be the original heard directly
  std::string inner;  // the original message's wire text (without any tag)
  bool operator==(const QueryRelay&) const = default;
};

// --- chunked extension (net/chunking.h): a TAR, PREF or XPREF too long for 512 bytes travels
// as numbered parts; a receiver reassembles them (any order, repeats dropped). ---
inline constexpr int kMaxChunkedEntries = kMaxRowsCols * kMaxRowsCols;  // targets t0..t9999
// CONTROL|ip|TARC|<id>|<part>|<parts>|<n>|<first>|<k>|r|c|...: targets first..first+k-1 of n.
struct ControlTarPart {
  std::uint32_t id = 0;       // groups the parts: FNV-1a of the whole TAR's bytes (8 hex digits)
  int part = 0;               // 0-based part number, below parts
  int parts = 1;              // how many parts the whole TAR was cut into
  int total = 0;              // n: targets in the whole TAR
  int first = 0;              // index of this part's first target
  std::vector<Cell> targets;  // k targets: first .. first+k-1
  bool operator==(const ControlTarPart&) const = default;
};
// Q|ip|PREFC|<id>|<part>|<parts>|<n>|<k>|v|k...            (a PREF's entries, in order)
// Q|ip|XPREFC|<id>|<iter>|<part>|<parts>|<n>|<k>|v|k...    (an XPREF's entries, in order)
struct QueryPrefPart {
  std::uint32_t id = 0;            // groups the parts: FNV-1a of the whole message's bytes
  int iteration = -1;              // -1: part of a PREF; >= 0: part of that iteration's XPREF
  int part = 0;                    // 0-based part number, below parts
  int parts = 1;                   // how many parts the whole message was cut into
  int total = 0;                   // n: entries in the whole message
  std::vector<PrefEntry> entries;  // this part's k entries, in the whole message's order
  bool operator==(const QueryPrefPart&) const = default;
};

using Body =
    std::variant<ControlMap, ControlLoc, ControlTar, ControlBegin, ControlStop, ControlQuit, Beacon,
                 QueryWhere, QueryWhat, QueryLoc, QueryPref, QueryIterPref, QueryBid,
                 ControlTarPart, QueryPrefPart, QueryDone, QueryIdle, QueryCbba, QueryVfc,
                 QueryRelay>;

struct Message {
  std::string sender;  // field 1: dotted IPv4 of the sender
  Body body;           // which message, with its fields
  bool operator==(const Message&) const = default;
};

const char* type_name(const Body& body);  // "MAP", "LOC", "TAR", "BEGIN", ..., "BEACON", "PREF"
bool is_control(const Body& body);        // a CONTROL|... message (from the host)
bool is_part(const Body& body);           // a TARC / PREFC / XPREFC part (net/chunking.h)
bool is_relayable(const Body& body);      // what a RELAY may carry: BEACON, PREF(C), XPREF(C), BID
// Unambiguous name for counters and the tap: "CONTROL.MAP", "BEACON", "BEACON.LOC", "Q.PREF"...
const char* qualified_type_name(const Body& body);
const char* dir_name(Dir d);                       // "N", "NE", ..., "NW", "u"
std::optional<Dir> parse_dir(std::string_view s);  // exact inverse of dir_name, else nullopt

}  // namespace garcia::net
