// format_message: builds each message exactly as the thesis listings build it (stringstream
// with '|' separators; ints in decimal; floats in the ostream default format).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "net/codec.h"

namespace garcia::net {
namespace {

void put_int(std::string& out, long long v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void put_float(std::string& out, float v, FloatFormat f) {
  if (!std::isfinite(v)) throw std::invalid_argument("cannot send a non-finite preference value");
  char buf[48];
  std::to_chars_result r = f == FloatFormat::kThesis ? std::to_chars(buf, buf + sizeof buf, v,
                                                                     std::chars_format::general, 6)
                                                     : std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void put_double(std::string& out, double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("cannot send a non-finite bid amount");
  char buf[48];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void put_cell(std::string& out, const Cell& c) {
  out += '|';
  put_int(out, c.row);
  out += '|';
  put_int(out, c.col);
}

void put_loc(std::string& out, const Cell& c, Dir d) {
  out += "|LOC";
  put_cell(out, c);
  out += '|';
  out += dir_name(d);
}

void put_entries(std::string& out, const std::vector<PrefEntry>& entries, FloatFormat f) {
  out += '|';
  put_int(out, static_cast<long long>(entries.size()));
  for (const PrefEntry& e : entries) {
    out += '|';
    put_float(out, e.value, f);
    out += '|';
    if (e.key.empty() || e.key.find_first_of("|") != std::string::npos) {
      throw std::invalid_argument("preference key '" + e.key + "' is not a target key t<j>");
    }
    out += e.key;
  }
}

// A part's group id: 8 lowercase hex digits.
void put_id(std::string& out, std::uint32_t id) {
  char buf[12];
  std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(id));
  out += buf;
}

// "|<id>|<part>|<parts>|<n>" of a chunked part.
void put_part_header(std::string& out, std::uint32_t id, int part, int parts, int total) {
  out += '|';
  put_id(out, id);
  for (int v : {part, parts, total}) {
    out += '|';
    put_int(out, v);
  }
}

// A dotted IPv4 address field; anything else is a caller bug.
void put_address(std::string& out, const std::string& a) {
  if (a.empty() || a.find_first_not_of("0123456789.") != std::string::npos) {
    throw std::invalid_argument("'" + a + "' is not a dotted IPv4 address");
  }
  out += a;
}

// |CBBA|iter|k|a|s...|m|y|w... (message.h QueryCbba).
void put_cbba(std::string& out, const QueryCbba& b) {
  if (b.times.size() != b.agents.size() || b.winners.size() != b.bids.size()) {
    throw std::invalid_argument("CBBA: agents and times, bids and winners differ in length");
  }
  out += "|CBBA|";
  put_int(out, b.iteration);
  out += '|';
  put_int(out, static_cast<long long>(b.agents.size()));
  for (std::size_t k = 0; k < b.agents.size(); ++k) {
    out += '|';
    put_address(out, b.agents[k]);
    out += '|';
    put_double(out, b.times[k]);
  }
  out += '|';
  put_int(out, static_cast<long long>(b.bids.size()));
  for (std::size_t j = 0; j < b.bids.size(); ++j) {
    out += '|';
    put_double(out, b.bids[j]);
    out += '|';
    put_int(out, b.winners[j]);
  }
}

}  // namespace

std::string format_message(const Message& m, const FormatOptions& options) {
  std::string out;
  out.reserve(64);
  const bool control = is_control(m.body);
  const bool beacon = std::holds_alternative<Beacon>(m.body);
  out += control ? "CONTROL|" : beacon ? "BEACON|" : "Q|";
  out += m.sender;
  std::visit(
      [&](const auto& b) {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, ControlMap>) {
          out += "|MAP|";
          put_int(out, b.rows);
          out += '|';
          put_int(out, b.cols);
        } else if constexpr (std::is_same_v<T, ControlLoc>) {
          put_loc(out, b.cell, b.dir);
        } else if constexpr (std::is_same_v<T, ControlTar>) {
          out += "|TAR|";
          put_int(out, static_cast<long long>(b.targets.size()));
          for (const Cell& c : b.targets) put_cell(out, c);
        } else if constexpr (std::is_same_v<T, ControlBegin>) {
          out += "|BEGIN";
        } else if constexpr (std::is_same_v<T, ControlStop>) {
          out += "|STOP";
        } else if constexpr (std::is_same_v<T, ControlQuit>) {
          out += "|QUIT";
        } else if constexpr (std::is_same_v<T, Beacon>) {
          if (b.loc) put_loc(out, b.loc->cell, b.loc->dir);
          if (options.beacon_nul) out += '\0';
        } else if constexpr (std::is_same_v<T, QueryWhere>) {
          out += "|WHERE";
        } else if constexpr (std::is_same_v<T, QueryWhat>) {
          out += "|WHAT";
        } else if constexpr (std::is_same_v<T, QueryLoc>) {
          put_loc(out, b.cell, b.dir);
        } else if constexpr (std::is_same_v<T, QueryPref>) {
          out += "|PREF";
          put_entries(out, b.entries, options.float_format);
        } else if constexpr (std::is_same_v<T, QueryIterPref>) {
          out += "|XPREF|";
          put_int(out, b.iteration);
          put_entries(out, b.entries, options.float_format);
        } else if constexpr (std::is_same_v<T, QueryBid>) {
          out += "|BID|";
          put_int(out, b.round);
          out += '|';
          put_int(out, b.target);
          out += '|';
          put_double(out, b.amount);
        } else if constexpr (std::is_same_v<T, ControlTarPart>) {
          out += "|TARC";
          put_part_header(out, b.id, b.part, b.parts, b.total);
          out += '|';
          put_int(out, b.first);
          out += '|';
          put_int(out, static_cast<long long>(b.targets.size()));
          for (const Cell& c : b.targets) put_cell(out, c);
        } else if constexpr (std::is_same_v<T, QueryPrefPart>) {
          // PREFC|id|part|parts|n  or  XPREFC|id|iter|part|parts|n, then k and the pairs.
          out += b.iteration < 0 ? "|PREFC|" : "|XPREFC|";
          put_id(out, b.id);
          if (b.iteration >= 0) {
            out += '|';
            put_int(out, b.iteration);
          }
          for (int v : {b.part, b.parts, b.total}) {
            out += '|';
            put_int(out, v);
          }
          put_entries(out, b.entries, options.float_format);
        } else if constexpr (std::is_same_v<T, QueryDone>) {
          out += "|DONE";
          put_cell(out, b.cell);
        } else if constexpr (std::is_same_v<T, QueryIdle>) {
          out += "|IDLE|";
          put_int(out, b.rounds);
        } else if constexpr (std::is_same_v<T, QueryCbba>) {
          put_cbba(out, b);
        } else if constexpr (std::is_same_v<T, QueryVfc>) {
          out += "|VFC|";
          put_address(out, b.vfc);
        } else if constexpr (std::is_same_v<T, QueryRelay>) {
          out += "|RELAY|";
          put_int(out, b.hops);
          out += '|';
          out += b.inner;
        }
      },
      m.body);
  return out;
}

}  // namespace garcia::net
