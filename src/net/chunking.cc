// format_wire cuts a TAR / PREF / XPREF that does not fit into TARC / PREFC / XPREFC parts;
// Reassembler puts parts back together; parse_wire does both ends for an agent's self-check.
#include "net/chunking.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace garcia::net {
namespace {

constexpr int kKindTar = 0, kKindPref = 1, kKindXPref = 2;
const char* const kKindName[] = {"TARC", "PREFC", "XPREFC"};

std::size_t digits(std::size_t v) {
  std::size_t d = 1;
  while (v >= 10) {
    v /= 10;
    ++d;
  }
  return d;
}

// The '|'-separated fields of `s`.
std::vector<std::string_view> fields_of(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t bar = s.find('|', start);
    out.push_back(s.substr(start, bar == std::string_view::npos ? bar : bar - start));
    if (bar == std::string_view::npos) return out;
    start = bar + 1;
  }
}

// A part of `whole` holding items [from, to), with numbering filled in.
Body make_part(const Body& whole, std::uint32_t id, int part, int parts, std::size_t from,
               std::size_t to) {
  if (const auto* tar = std::get_if<ControlTar>(&whole)) {
    ControlTarPart p{id, part, parts, static_cast<int>(tar->targets.size()), static_cast<int>(from),
                     {}};
    p.targets.assign(tar->targets.begin() + static_cast<long>(from),
                     tar->targets.begin() + static_cast<long>(to));
    return p;
  }
  const std::vector<PrefEntry>* entries = nullptr;
  int iteration = -1;
  if (const auto* pref = std::get_if<QueryPref>(&whole)) entries = &pref->entries;
  if (const auto* x = std::get_if<QueryIterPref>(&whole)) {
    entries = &x->entries;
    iteration = x->iteration;
  }
  QueryPrefPart p{id, iteration, part, parts, static_cast<int>(entries->size()), {}};
  p.entries.assign(entries->begin() + static_cast<long>(from),
                   entries->begin() + static_cast<long>(to));
  return p;
}

}  // namespace

std::uint32_t fnv1a32(std::string_view bytes) {
  std::uint32_t h = 2166136261u;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619u;
  }
  return h;
}

std::vector<std::string> format_wire(const Message& m, const FormatOptions& options,
                                     std::size_t limit) {
  std::string whole = format_message(m, options);
  if (whole.size() <= limit) return {whole};
  std::size_t header_fields = 0, items = 0;  // fields before the pairs; pair count
  if (const auto* tar = std::get_if<ControlTar>(&m.body)) {
    header_fields = 4;
    items = tar->targets.size();
  } else if (const auto* pref = std::get_if<QueryPref>(&m.body)) {
    header_fields = 4;
    items = pref->entries.size();
  } else if (const auto* x = std::get_if<QueryIterPref>(&m.body)) {
    header_fields = 5;
    items = x->entries.size();
  } else {
    return {whole};  // nothing else is cut; the endpoint refuses it as too long
  }
  if (items > static_cast<std::size_t>(kMaxChunkedEntries)) {
    throw std::invalid_argument(std::string(type_name(m.body)) + " of " + std::to_string(items) +
                                " entries: the chunked form carries at most " +
                                std::to_string(kMaxChunkedEntries));
  }
  const std::uint32_t id = fnv1a32(whole);
  // Each pair's bytes ("|v|tj" or "|r|c"), read off the thesis form, which the parts repeat.
  std::vector<std::string_view> f = fields_of(whole);
  // The largest header any part can have: every number as wide as n (a part's k is at most n).
  const int n = static_cast<int>(items);
  Body empty = make_part(m.body, id, n, n, 0, 0);
  if (auto* t = std::get_if<ControlTarPart>(&empty)) t->first = n;
  const std::size_t header =
      format_message(Message{m.sender, empty}, options).size() - 1 + digits(items);
  const std::size_t budget = limit - header;
  std::vector<std::size_t> starts{0};
  std::size_t used = 0;
  for (std::size_t k = 0; k < items; ++k) {
    std::size_t len = 2 + f[header_fields + 2 * k].size() + f[header_fields + 2 * k + 1].size();
    if (used + len > budget && used > 0) {
      starts.push_back(k);
      used = 0;
    }
    used += len;
  }
  starts.push_back(items);
  const int parts = static_cast<int>(starts.size()) - 1;
  std::vector<std::string> out;
  for (int p = 0; p < parts; ++p) {
    Body part = make_part(m.body, id, p, parts, starts[static_cast<std::size_t>(p)],
                          starts[static_cast<std::size_t>(p) + 1]);
    out.push_back(format_message(Message{m.sender, std::move(part)}, options));
  }
  return out;
}

std::string Reassembler::missing(const Key& key, const Set& set) {
  std::string gaps;
  for (int p = 0; p < set.parts; ++p) {
    if (set.have.count(p)) continue;
    if (gaps.size() > 40) {
      gaps += ",...";
      break;
    }
    gaps += (gaps.empty() ? "" : ",") + std::to_string(p);
  }
  char id[12];
  std::snprintf(id, sizeof id, "%08x", static_cast<unsigned>(std::get<3>(key)));
  return std::string(kKindName[std::get<1>(key)]) + " " + id + " from " + std::get<0>(key) +
         " given up with " + std::to_string(set.have.size()) + " of " + std::to_string(set.parts) +
         " parts (missing " + gaps + ")";
}

std::optional<Message> Reassembler::assemble(const Key& key, const Set& set,
                                             std::string* problem) const {
  Message whole;
  whole.sender = std::get<0>(key);
  const int kind = std::get<1>(key);
  if (kind == kKindTar) {
    ControlTar tar;
    for (const auto& [p, body] : set.have) {
      const auto& part = std::get<ControlTarPart>(body);
      if (part.first != static_cast<int>(tar.targets.size())) {
        *problem = "TARC part " + std::to_string(p) + " from " + whole.sender + " starts at " +
                   std::to_string(part.first) + ", expected " + std::to_string(tar.targets.size());
        return std::nullopt;
      }
      tar.targets.insert(tar.targets.end(), part.targets.begin(), part.targets.end());
    }
    if (static_cast<int>(tar.targets.size()) != set.total) {
      *problem = "TARC parts from " + whole.sender + " hold " + std::to_string(tar.targets.size()) +
                 " targets, announced " + std::to_string(set.total);
      return std::nullopt;
    }
    whole.body = std::move(tar);
    return whole;
  }
  std::vector<PrefEntry> entries;
  std::vector<bool> seen(static_cast<std::size_t>(set.total), false);
  for (const auto& [p, body] : set.have) {
    for (const PrefEntry& e : std::get<QueryPrefPart>(body).entries) {
      // The parser keeps keys below the announced total, so `seen` is indexed safely.
      if (e.target < 0 || e.target >= set.total || seen[static_cast<std::size_t>(e.target)]) {
        *problem = std::string(kKindName[kind]) + " parts from " + whole.sender +
                   " name target key " + e.key + " twice";
        return std::nullopt;
      }
      seen[static_cast<std::size_t>(e.target)] = true;
      entries.push_back(e);
    }
  }
  if (static_cast<int>(entries.size()) != set.total) {
    *problem = std::string(kKindName[kind]) + " parts from " + whole.sender + " hold " +
               std::to_string(entries.size()) + " entries, announced " + std::to_string(set.total);
    return std::nullopt;
  }
  if (kind == kKindPref) {
    whole.body = QueryPref{std::move(entries)};
  } else {
    whole.body = QueryIterPref{std::get<2>(key), std::move(entries)};
  }
  return whole;
}

Reassembler::Outcome Reassembler::add(const Message& m) {
  Outcome out;
  int kind = kKindTar, iteration = -1, part = 0, parts = 0, total = 0;
  std::uint32_t id = 0;
  if (const auto* t = std::get_if<ControlTarPart>(&m.body)) {
    id = t->id, part = t->part, parts = t->parts, total = t->total;
  } else if (const auto* q = std::get_if<QueryPrefPart>(&m.body)) {
    kind = q->iteration < 0 ? kKindPref : kKindXPref;
    iteration = q->iteration;
    id = q->id, part = q->part, parts = q->parts, total = q->total;
  } else {
    out.problems.push_back(std::string(type_name(m.body)) + " is not a part");
    return out;
  }
  const Key key{m.sender, kind, iteration, id};
  auto it = sets_.find(key);
  if (it == sets_.end()) {
    // A new set: keep at most max_sets_ per sender, giving up the oldest.
    std::vector<std::map<Key, Set>::iterator> mine;
    for (auto s = sets_.lower_bound(Key{m.sender, -1, -1, 0});
         s != sets_.end() && std::get<0>(s->first) == m.sender; ++s) {
      mine.push_back(s);
    }
    if (!mine.empty() && mine.size() >= max_sets_) {
      auto oldest = *std::min_element(
          mine.begin(), mine.end(), [](auto a, auto b) { return a->second.born < b->second.born; });
      out.problems.push_back(missing(oldest->first, oldest->second));
      sets_.erase(oldest);
    } else if (sets_.size() >= kMaxSets) {
      // Many senders at once (or forged field-1 addresses): give up the oldest set of all.
      auto oldest = std::min_element(sets_.begin(), sets_.end(), [](const auto& a, const auto& b) {
        return a.second.born < b.second.born;
      });
      out.problems.push_back(missing(oldest->first, oldest->second));
      sets_.erase(oldest);
    }
    it = sets_.emplace(key, Set{parts, total, counter_++, {}}).first;
  } else if (it->second.parts != parts || it->second.total != total) {
    out.problems.push_back(std::string(kKindName[kind]) + " part " + std::to_string(part) +
                           " from " + m.sender + " says " + std::to_string(parts) + " parts of " +
                           std::to_string(total) + ", its set " + std::to_string(it->second.parts) +
                           " of " + std::to_string(it->second.total) + "; refused");
    return out;
  }
  Set& set = it->second;
  if (!set.have.emplace(part, m.body).second) return out;  // a repeat: nothing new
  if (static_cast<int>(set.have.size()) < set.parts) return out;
  std::string problem;
  out.whole = assemble(key, set, &problem);
  if (!problem.empty()) out.problems.push_back(problem);
  const std::uint64_t born = set.born;
  sets_.erase(it);
  // Older incomplete sets of the same sender and kind are superseded: report what they lack.
  for (auto s = sets_.begin(); s != sets_.end();) {
    const Key& k = s->first;
    if (std::get<0>(k) == m.sender && std::get<1>(k) == kind && std::get<2>(k) == iteration &&
        s->second.born < born) {
      out.problems.push_back(missing(k, s->second));
      s = sets_.erase(s);
    } else {
      ++s;
    }
  }
  return out;
}

ParseResult parse_wire(const std::vector<std::string>& bytes, const ParseContext& context) {
  ParseResult out;
  if (bytes.empty()) {
    out.reason = "no bytes";
    return out;
  }
  Reassembler parts(1);
  for (const std::string& b : bytes) {
    ParseResult r = parse_message(b, context);
    if (!r.ok() || bytes.size() == 1) return r;
    if (!is_part(r.message.body)) {
      out.reason = std::string("part list holds a whole ") + r.type;
      return out;
    }
    Reassembler::Outcome o = parts.add(r.message);
    if (!o.problems.empty()) {
      out.reason = o.problems.front();
      return out;
    }
    if (o.whole) {
      out.status = ParseStatus::kOk;
      out.message = std::move(*o.whole);
      out.type = qualified_type_name(out.message.body);
    }
  }
  if (!out.ok()) out.reason = "parts do not make a whole message";
  return out;
}

}  // namespace garcia::net
