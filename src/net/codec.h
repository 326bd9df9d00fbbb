// The wire codec of the Garcia team protocol (docs/protocol.md): typed Message <-> exact bytes.
// Pure: no sockets, no clocks, no allocation beyond the result. Safe on any input.
//
// Wire formats (fields joined by '|', ASCII; n = entry count):
//   CONTROL|ip|MAP|rows|cols        CONTROL|ip|LOC|row|col|dir     CONTROL|ip|TAR|n|r0|c0|...
//   CONTROL|ip|BEGIN  CONTROL|ip|STOP  CONTROL|ip|QUIT
//   BEACON|ip\0   BEACON|ip|LOC|row|col|dir\0     (the only messages sent with a trailing NUL)
//   Q|ip|WHERE  Q|ip|WHAT  Q|ip|LOC|row|col|dir  Q|ip|PREF|n|v0|k0|...|v(n-1)|k(n-1)
//   extensions: Q|ip|XPREF|iter|n|v0|k0|...      Q|ip|BID|round|target|amount
//               Q|ip|DONE|row|col                 Q|ip|IDLE|rounds     (autonomous missions)
// PREF/XPREF values: as `stringstream << float` writes them (6 significant digits, %g style),
// or the shortest exact round-trip form. BID amounts: shortest round-trip double, always.
#pragma once

#include <string>
#include <string_view>

#include "net/message.h"

namespace garcia::net {

enum class FloatFormat {
  kThesis,     // std::ostream default for float: 6 significant digits ("0.292893", "1e-05")
  kRoundTrip,  // shortest digits that read back to the same float (std::to_chars)
};

struct FormatOptions {
  FloatFormat float_format = FloatFormat::kThesis;  // how PREF / XPREF values are written
  bool beacon_nul = true;  // BEACON ends with '\0' as the listing sends it (length() of +'\0')
};

// The exact bytes of `m`. Throws std::invalid_argument on a message no listing could send
// (a non-finite PREF value or BID amount, a malformed target key): a caller bug. Does not
// enforce the 512-byte limit (Endpoint does, when sending).
std::string format_message(const Message& m, const FormatOptions& options = {});

// What the receiver knows when parsing: limits that depend on state.
struct ParseContext {
  int map_rows = 0;      // >0: cells must have row < map_rows (else row < kMaxRowsCols)
  int map_cols = 0;      // >0: cells must have col < map_cols (else col < kMaxRowsCols)
  int target_count = 0;  // >0: PREF keys t<j> and BID targets must have j < target_count
};

enum class ParseStatus {
  kOk,                  // a well-formed message of a known type
  kIgnoredUnknownType,  // well-formed enough, but a type we do not know: ignored, as the thesis
  kRejected,            // malformed: never acted on
};
const char* parse_status_name(ParseStatus s);  // "ok", "ignored", "rejected"

struct ParseResult {
  ParseStatus status = ParseStatus::kRejected;  // verdict
  Message message;                              // valid when status == kOk
  std::string reason;  // why, when not ok (human-readable, names the field)
  std::string type;    // type for counters: qualified_type_name when ok, else best guess
  bool ok() const { return status == ParseStatus::kOk; }  // shorthand
};

// Parse one message (a datagram or a whole TCP stream). Accepts a trailing NUL; bytes after
// the first NUL are ignored. Checks: <= 512 bytes, printable ASCII, field counts (TAR and PREF
// counts match the fields that follow), complete numbers, rows/cols in 1..100, cells in the
// map, directions N NE E SE S SW W NW u, a dotted IPv4 field 1, target keys t<j>.
ParseResult parse_message(std::string_view bytes, const ParseContext& context = {});

}  // namespace garcia::net
