// parse_message: a strict parser for the protocol. Every check that the thesis handlers skip
// (docs/protocol.md, "Thesis defects this implementation does not copy") is made here, and every
// failure names the offending field.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "net/address.h"
#include "net/codec.h"

namespace garcia::net {
namespace {

constexpr std::size_t kMaxFields = kMaxMessageBytes + 1;  // 512 bytes of '|' are 513 fields

struct Fields {
  std::array<std::string_view, kMaxFields> f;
  std::size_t n = 0;
  std::string_view operator[](std::size_t i) const { return f[i]; }
};

void split(std::string_view s, Fields* out) {
  std::size_t start = 0;
  for (;;) {
    std::size_t bar = s.find('|', start);
    if (bar == std::string_view::npos) {
      out->f[out->n++] = s.substr(start);
      return;
    }
    out->f[out->n++] = s.substr(start, bar - start);
    start = bar + 1;
  }
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kShow = 24;
  std::string q = "'";
  q.append(s.substr(0, kShow));
  if (s.size() > kShow) q += "...";
  return q + "'";
}

// The parser state for one message: fields, context and the result being filled.
class Parser {
 public:
  Parser(const Fields& fields, const ParseContext& ctx, ParseResult* out)
      : f_(fields), ctx_(ctx), out_(out) {}

  bool reject(std::string reason) {
    out_->status = ParseStatus::kRejected;
    out_->reason = std::move(reason);
    return false;
  }
  bool ignore(std::string reason) {
    out_->status = ParseStatus::kIgnoredUnknownType;
    out_->reason = std::move(reason);
    return false;
  }

  bool count(std::size_t want, const char* what) {
    if (f_.n == want) return true;
    return reject(std::string(what) + " needs " + std::to_string(want) + " fields, got " +
                  std::to_string(f_.n));
  }

  bool integer(std::size_t i, const char* what, int lo, int hi, int* v) {
    std::string_view s = f_[i];
    auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      return reject(std::string(what) + " (field " + std::to_string(i) + ") " + quoted(s) +
                    " is not an integer");
    }
    if (*v < lo || *v > hi) {
      return reject(std::string(what) + " (field " + std::to_string(i) + ") " + std::to_string(*v) +
                    " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    return true;
  }

  template <typename F>
  bool real(std::size_t i, const char* what, F* v) {
    std::string_view s = f_[i];
    auto r = std::from_chars(s.data(), s.data() + s.size(), *v, std::chars_format::general);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(*v)) {
      return reject(std::string(what) + " (field " + std::to_string(i) + ") " + quoted(s) +
                    " is not a finite number");
    }
    return true;
  }

  bool cell(std::size_t i, Cell* c) {
    int rows = ctx_.map_rows > 0 ? ctx_.map_rows : kMaxRowsCols;
    int cols = ctx_.map_cols > 0 ? ctx_.map_cols : kMaxRowsCols;
    return integer(i, "row", 0, rows - 1, &c->row) && integer(i + 1, "col", 0, cols - 1, &c->col);
  }

  bool dir(std::size_t i, Dir* d) {
    std::optional<Dir> parsed = parse_dir(f_[i]);
    if (!parsed) {
      return reject("direction (field " + std::to_string(i) + ") " + quoted(f_[i]) +
                    " is not one of N NE E SE S SW W NW u");
    }
    *d = *parsed;
    return true;
  }

  bool loc(Cell* c, Dir* d) { return count(6, "LOC") && cell(3, c) && dir(5, d); }

  // n (at index `at`) then n pairs (value, key t<j>); keys below `key_limit` when it is > 0.
  bool entries(std::size_t at, const char* what, std::vector<PrefEntry>* out, int key_limit = 0) {
    int n = 0;
    if (!integer(at, "entry count", 1, static_cast<int>(kMaxFields), &n)) return false;
    std::size_t want = at + 1 + 2 * static_cast<std::size_t>(n);
    if (f_.n != want) {
      return reject(std::string(what) + " announces " + std::to_string(n) + " entries (" +
                    std::to_string(want) + " fields), got " + std::to_string(f_.n) + " fields");
    }
    int max_target = (ctx_.target_count > 0 ? ctx_.target_count : kMaxRowsCols * kMaxRowsCols) - 1;
    if (key_limit > 0) max_target = std::min(max_target, key_limit - 1);
    out->resize(static_cast<std::size_t>(n));
    std::array<int, kMaxFields> seen;
    for (int k = 0; k < n; ++k) {
      std::size_t vi = at + 1 + 2 * static_cast<std::size_t>(k);
      PrefEntry& e = (*out)[static_cast<std::size_t>(k)];
      if (!real(vi, "preference value", &e.value)) return false;
      // t<j> (Appendix C, and what we send) or a bare <j> (Appendix H's keys).
      std::string_view key = f_[vi + 1];
      const bool bare = !key.empty() && key[0] != 't';
      const std::string_view index = bare ? key : key.substr(key.empty() ? 0 : 1);
      const bool all_digits =
          std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (index.empty() || (index.size() > 1 && index[0] == '0') || index[0] == '-' ||
          (bare && !all_digits)) {
        return reject("target key (field " + std::to_string(vi + 1) + ") " + quoted(key) +
                      " is not t<j> (or Appendix H's bare <j>)");
      }
      Fields one;
      one.f[0] = index;
      one.n = 1;
      Parser sub(one, ctx_, out_);
      if (!sub.integer(0, "target index", 0, max_target, &e.target)) {
        out_->reason = "target key (field " + std::to_string(vi + 1) + ") " + quoted(key) + ": " +
                       out_->reason;
        return false;
      }
      e.key = "t" + std::to_string(e.target);  // one spelling, whichever the sender used
      seen[static_cast<std::size_t>(k)] = e.target;
    }
    std::sort(seen.begin(), seen.begin() + n);
    auto dup = std::adjacent_find(seen.begin(), seen.begin() + n);
    if (dup != seen.begin() + n) {
      return reject("target key t" + std::to_string(*dup) + " appears twice");
    }
    return true;
  }

  // Field i: a chunked message's group id, exactly 8 lowercase hex digits.
  bool hex_id(std::size_t i, std::uint32_t* id) {
    std::string_view s = f_[i];
    bool hex = s.size() == 8 && std::all_of(s.begin(), s.end(), [](char c) {
                 return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
               });
    if (!hex) {
      return reject("part id (field " + std::to_string(i) + ") " + quoted(s) +
                    " is not 8 lowercase hex digits");
    }
    std::from_chars(s.data(), s.data() + s.size(), *id, 16);
    return true;
  }

  // Fields at, at+1, at+2: part, parts, n of a chunked message (part < parts <= n).
  bool part_header(std::size_t at, int* part, int* parts, int* total) {
    if (!integer(at + 2, "total count", 1, kMaxChunkedEntries, total) ||
        !integer(at + 1, "part count", 1, *total, parts) ||
        !integer(at, "part number", 0, *parts - 1, part)) {
      return false;
    }
    return true;
  }

  // CONTROL|ip|TARC|id|part|parts|n|first|k|r|c|...
  bool tar_part(ControlTarPart* m) {
    if (f_.n < 9) return reject("TARC needs id, part, parts, n, first and k (fields 3..8)");
    int k = 0;
    if (!hex_id(3, &m->id) || !part_header(4, &m->part, &m->parts, &m->total) ||
        !integer(7, "first target", 0, m->total - 1, &m->first) ||
        !integer(8, "target count", 1, m->total - m->first, &k)) {
      return false;
    }
    std::size_t want = 9 + 2 * static_cast<std::size_t>(k);
    if (f_.n != want) {
      return reject("TARC announces " + std::to_string(k) + " targets (" + std::to_string(want) +
                    " fields), got " + std::to_string(f_.n) + " fields");
    }
    m->targets.resize(static_cast<std::size_t>(k));
    for (int j = 0; j < k; ++j) {
      if (!cell(9 + 2 * static_cast<std::size_t>(j), &m->targets[static_cast<std::size_t>(j)])) {
        return false;
      }
    }
    return true;
  }

  // Q|ip|PREFC|id|part|parts|n|k|...  or  Q|ip|XPREFC|id|iter|part|parts|n|k|...
  bool pref_part(bool iterated, QueryPrefPart* m) {
    const char* what = iterated ? "XPREFC" : "PREFC";
    const std::size_t at = iterated ? 5 : 4;  // the part number
    if (f_.n < at + 4) {
      return reject(std::string(what) + " needs id, " + (iterated ? "iteration, " : "") +
                    "part, parts, n and k (fields 3.." + std::to_string(at + 3) + ")");
    }
    if (!hex_id(3, &m->id)) return false;
    if (iterated && !integer(4, "iteration", 0, 1'000'000'000, &m->iteration)) return false;
    if (!part_header(at, &m->part, &m->parts, &m->total)) return false;
    int k = 0;
    if (!integer(at + 3, "entry count", 1, m->total, &k)) return false;
    return entries(at + 3, what, &m->entries, m->total);
  }

  bool address(std::size_t i, const char* what, std::string* out) {
    if (!parse_ipv4(f_[i])) {
      return reject(std::string(what) + " (field " + std::to_string(i) + ") " + quoted(f_[i]) +
                    " is not a dotted IPv4 address");
    }
    out->assign(f_[i]);
    return true;
  }

  // A real at field i that is finite and >= 0.
  bool non_negative(std::size_t i, const char* what, double* v) {
    if (!real(i, what, v)) return false;
    if (*v < 0) return reject(std::string(what) + " (field " + std::to_string(i) + ") is negative");
    return true;
  }

  // Q|ip|CBBA|iter|k|a|s...|m|y|w... (message.h QueryCbba).
  bool cbba(QueryCbba* m) {
    if (f_.n < 6) return reject("CBBA needs an iteration and an agent count (fields 3, 4)");
    int k = 0;
    if (!integer(3, "iteration", 0, 1'000'000'000, &m->iteration) ||
        !integer(4, "agent count", 0, static_cast<int>(kMaxFields), &k)) {
      return false;
    }
    const std::size_t at_m = 5 + 2 * static_cast<std::size_t>(k);  // the target count
    if (f_.n <= at_m) return reject("CBBA announces " + std::to_string(k) + " agents, got fewer");
    for (int a = 0; a < k; ++a) {
      const std::size_t i = 5 + 2 * static_cast<std::size_t>(a);
      m->agents.emplace_back();
      m->times.emplace_back();
      if (!address(i, "agent", &m->agents.back()) ||
          !non_negative(i + 1, "timestamp", &m->times.back())) {
        return false;
      }
    }
    int tasks = 0;
    if (!integer(at_m, "target count", 1, static_cast<int>(kMaxFields), &tasks)) return false;
    const std::size_t want = at_m + 1 + 2 * static_cast<std::size_t>(tasks);
    if (f_.n != want) {
      return reject("CBBA announces " + std::to_string(tasks) + " targets (" +
                    std::to_string(want) + " fields), got " + std::to_string(f_.n) + " fields");
    }
    for (int j = 0; j < tasks; ++j) {
      const std::size_t i = at_m + 1 + 2 * static_cast<std::size_t>(j);
      m->bids.emplace_back();
      m->winners.emplace_back();
      if (!non_negative(i, "bid", &m->bids.back()) ||
          !integer(i + 1, "winner", -1, k - 1, &m->winners.back())) {
        return false;
      }
    }
    return true;
  }

  // Q|ip|RELAY|hops|<message>: the inner message must parse and be a robot's vector or beacon.
  bool relay(QueryRelay* m) {
    if (f_.n < 6) return reject("RELAY needs a hop count and a message (fields 3, 4..)");
    if (!integer(3, "hops", 2, 1'000'000, &m->hops)) return false;
    // A RELAY in a RELAY is refused before it is parsed: no recursion deeper than one level.
    if (f_.n > 6 && f_[4] == "Q" && f_[6] == "RELAY") {
      return reject("RELAY carries Q.RELAY, not a BEACON, PREF, PREFC, XPREF, XPREFC or BID");
    }
    const std::string_view last = f_[f_.n - 1];
    const std::string_view inner(f_[4].data(),
                                 static_cast<std::size_t>(last.data() + last.size() - f_[4].data()));
    const ParseResult r = parse_message(inner, ctx_);
    if (r.status != ParseStatus::kOk) return reject("RELAY's message: " + r.reason);
    const Body& b = r.message.body;
    if (!is_relayable(b)) {
      return reject(std::string("RELAY carries ") + qualified_type_name(b) +
                    ", not a BEACON, PREF, PREFC, XPREF, XPREFC or BID");
    }
    m->inner.assign(inner);
    return true;
  }

  bool control() {
    if (f_.n < 3) return reject("CONTROL message without a command (field 2)");
    std::string_view cmd = f_[2];
    Body& body = out_->message.body;
    if (cmd == "MAP" || cmd == "LOC" || cmd == "TAR" || cmd == "BEGIN" || cmd == "STOP" ||
        cmd == "QUIT" || cmd == "TARC") {
      out_->type = "CONTROL." + std::string(cmd);  // for counters, even when rejected
    }
    if (cmd == "MAP") {
      ControlMap m;
      if (!count(5, "MAP") || !integer(3, "rows", 1, kMaxRowsCols, &m.rows) ||
          !integer(4, "cols", 1, kMaxRowsCols, &m.cols)) {
        return false;
      }
      body = m;
    } else if (cmd == "LOC") {
      ControlLoc m;
      if (!loc(&m.cell, &m.dir)) return false;
      body = m;
    } else if (cmd == "TAR") {
      ControlTar m;
      if (f_.n < 4) return reject("TAR needs a target count (field 3)");
      int n = 0;
      if (!integer(3, "target count", 1, static_cast<int>(kMaxFields), &n)) return false;
      std::size_t want = 4 + 2 * static_cast<std::size_t>(n);
      if (f_.n != want) {
        return reject("TAR announces " + std::to_string(n) + " targets (" + std::to_string(want) +
                      " fields), got " + std::to_string(f_.n) + " fields");
      }
      m.targets.resize(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        if (!cell(4 + 2 * static_cast<std::size_t>(k), &m.targets[static_cast<std::size_t>(k)])) {
          return false;
        }
      }
      body = std::move(m);
    } else if (cmd == "TARC") {
      ControlTarPart m;
      if (!tar_part(&m)) return false;
      body = std::move(m);
    } else if (cmd == "BEGIN" || cmd == "STOP" || cmd == "QUIT") {
      if (!count(3, cmd == "BEGIN" ? "BEGIN" : cmd == "STOP" ? "STOP" : "QUIT")) return false;
      if (cmd == "BEGIN")
        body = ControlBegin{};
      else if (cmd == "STOP")
        body = ControlStop{};
      else
        body = ControlQuit{};
    } else {
      out_->type = "CONTROL.?";
      return ignore("unknown CONTROL command " + quoted(cmd));
    }
    return true;
  }

  bool beacon() {
    out_->type = "BEACON";
    Beacon b;
    if (f_.n == 2) {
      out_->message.body = b;
      return true;
    }
    if (f_.n >= 3 && f_[2] != "LOC") {
      return reject("BEACON carries " + quoted(f_[2]) + " where only LOC may follow (field 2)");
    }
    ControlLoc l;
    if (!loc(&l.cell, &l.dir)) return false;
    b.loc = l;
    out_->message.body = b;
    return true;
  }

  bool query() {
    if (f_.n < 3) return reject("Q message without a query (field 2)");
    std::string_view q = f_[2];
    Body& body = out_->message.body;
    if (q == "WHERE" || q == "WHAT" || q == "LOC" || q == "PREF" || q == "XPREF" || q == "BID" ||
        q == "PREFC" || q == "XPREFC" || q == "DONE" || q == "IDLE" || q == "CBBA" || q == "VFC" ||
        q == "RELAY") {
      out_->type = "Q." + std::string(q);  // for counters, even when rejected
    }
    if (q == "WHERE") {
      if (!count(3, "WHERE")) return false;
      body = QueryWhere{};
    } else if (q == "WHAT") {
      if (!count(3, "WHAT")) return false;
      body = QueryWhat{};
    } else if (q == "LOC") {
      QueryLoc m;
      if (!loc(&m.cell, &m.dir)) return false;
      body = m;
    } else if (q == "PREF") {
      QueryPref m;
      if (f_.n < 4) return reject("PREF needs an entry count (field 3)");
      if (!entries(3, "PREF", &m.entries)) return false;
      body = std::move(m);
    } else if (q == "XPREF") {
      QueryIterPref m;
      if (f_.n < 5) return reject("XPREF needs an iteration and an entry count (fields 3, 4)");
      if (!integer(3, "iteration", 0, 1'000'000'000, &m.iteration) ||
          !entries(4, "XPREF", &m.entries)) {
        return false;
      }
      body = std::move(m);
    } else if (q == "PREFC" || q == "XPREFC") {
      QueryPrefPart m;
      if (!pref_part(q == "XPREFC", &m)) return false;
      body = std::move(m);
    } else if (q == "BID") {
      QueryBid m;
      int max_target =
          (ctx_.target_count > 0 ? ctx_.target_count : kMaxRowsCols * kMaxRowsCols) - 1;
      if (!count(6, "BID") || !integer(3, "round", 0, 1'000'000'000, &m.round) ||
          !integer(4, "bid target", -1, max_target, &m.target) ||
          !real(5, "bid amount", &m.amount)) {
        return false;
      }
      body = m;
    } else if (q == "DONE") {
      QueryDone m;
      if (!count(5, "DONE") || !cell(3, &m.cell)) return false;
      body = m;
    } else if (q == "IDLE") {
      QueryIdle m;
      if (!count(4, "IDLE") || !integer(3, "rounds", 0, 1'000'000'000, &m.rounds)) return false;
      body = m;
    } else if (q == "CBBA") {
      QueryCbba m;
      if (!cbba(&m)) return false;
      body = std::move(m);
    } else if (q == "VFC") {
      QueryVfc m;
      if (!count(4, "VFC") || !address(3, "fusion centre", &m.vfc)) return false;
      body = std::move(m);
    } else if (q == "RELAY") {
      QueryRelay m;
      if (!relay(&m)) return false;
      body = std::move(m);
    } else {
      out_->type = "Q.?";
      return ignore("unknown query " + quoted(q));
    }
    return true;
  }

 private:
  const Fields& f_;
  const ParseContext& ctx_;
  ParseResult* out_;
};

}  // namespace

const char* parse_status_name(ParseStatus s) {
  switch (s) {
    case ParseStatus::kOk:
      return "ok";
    case ParseStatus::kIgnoredUnknownType:
      return "ignored";
    case ParseStatus::kRejected:
      return "rejected";
  }
  return "?";
}

ParseResult parse_message(std::string_view bytes, const ParseContext& context) {
  ParseResult out;
  out.type = "?";
  if (bytes.size() > kMaxMessageBytes) {
    out.reason = "message of " + std::to_string(bytes.size()) + " bytes exceeds the " +
                 std::to_string(kMaxMessageBytes) + "-byte limit";
    return out;
  }
  std::size_t nul = bytes.find('\0');
  if (nul != std::string_view::npos) bytes = bytes.substr(0, nul);
  if (bytes.empty()) {
    out.reason = "empty message";
    return out;
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto c = static_cast<unsigned char>(bytes[i]);
    if (c < 0x20 || c > 0x7e) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "byte 0x%02x at offset %zu is not printable ASCII", c, i);
      out.reason = buf;
      return out;
    }
  }
  Fields fields;
  split(bytes, &fields);
  std::string_view type = fields[0];
  bool known = type == "CONTROL" || type == "BEACON" || type == "Q";
  if (fields.n < 2) {
    out.reason = "message " + quoted(bytes) + " has no sender field (field 1)";
    return out;
  }
  if (type.empty()) {
    out.reason = "message type (field 0) is empty";
    return out;
  }
  if (!known) {
    out.status = ParseStatus::kIgnoredUnknownType;
    out.reason = "unknown message type " + quoted(type);
    return out;
  }
  if (!parse_ipv4(fields[1])) {
    out.reason = "sender (field 1) " + quoted(fields[1]) + " is not a dotted IPv4 address";
    return out;
  }
  Parser p(fields, context, &out);
  bool ok = type == "CONTROL" ? p.control() : type == "BEACON" ? p.beacon() : p.query();
  if (!ok) return out;
  out.status = ParseStatus::kOk;
  out.message.sender.assign(fields[1]);
  out.type = qualified_type_name(out.message.body);
  return out;
}

}  // namespace garcia::net
