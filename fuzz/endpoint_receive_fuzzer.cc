// libFuzzer target for the endpoint's receive path (Endpoint::handle_bytes and the delivering
// half of drain(), src/net/endpoint.cc), without sockets. An endpoint 10.0.0.5 that takes
// CONTROL from 10.0.0.2 only gets a series of messages, as drain() would hand them over.
//
// Input: byte 0 sets up the endpoint (bit 0 fault injection, bit 1 delays too, bit 2 a known
// map 10x8 and 4 targets, bits 3-7 the fault seed); the rest is split on '\n' into messages,
// each one flag byte (bits 0-1 source: stray 10.0.0.66, allowed 10.0.0.2, own 10.0.0.5, robot
// 10.0.0.7; bit 2 TCP; bit 3 a truncated UDP datagram; bit 4 a cut TCP read) and its bytes.
//
// Invariants, per message: every message has exactly one fate (own, rejected, ignored,
// dropped, held or delivered) and the counters say which; nothing truncated, cut or over
// kMaxMessageBytes is delivered; CONTROL is delivered only when both its source and field 1
// are allowed; delivered messages carry their source, size and field 1 as parsed, are never
// our own UDP, and are numbered in arrival order per (sender, transport). TARC / PREFC /
// XPREFC parts are held for reassembly: a call that handled one checks the delivery
// invariants only.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string_view>
#include <utility>

#include "net/endpoint.h"

namespace garcia::net {

// The friend of Endpoint that reaches its private receive() (the fuzzing seam).
struct EndpointReceiveProbe {
  static std::vector<Incoming> receive(Endpoint& e, std::string_view bytes, std::size_t size,
                                       bool truncated, Transport t, std::uint32_t source,
                                       const std::string& cut, SimNanos now) {
    return e.receive(bytes, size, truncated, t, source, cut, now);
  }
};

}  // namespace garcia::net

namespace {

using namespace garcia;
using namespace garcia::net;

[[noreturn]] void fail(const char* what, std::string_view message) {
  std::fprintf(stderr, "endpoint invariant broken: %s (message '%.*s')\n", what,
               static_cast<int>(message.size()), message.data());
  std::abort();
}

void check(bool ok, const char* what, std::string_view message) {
  if (!ok) fail(what, message);
}

constexpr std::uint32_t kAllowed = 0x0a000002;  // 10.0.0.2
constexpr std::uint32_t kOwn = 0x0a000005;      // 10.0.0.5
const std::uint32_t kSources[4] = {0x0a000042, kAllowed, kOwn, 0x0a000007};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t setup = data[0];
  EndpointConfig c;
  c.address = "10.0.0.5";
  c.broadcast_address = "10.0.0.255";
  c.open_udp = false;  // no sockets: receive() is fed directly
  c.open_tcp = false;
  c.allow_control = AllowList::parse("10.0.0.2/32");
  if (setup & 1) {
    c.faults.seed = 1 + (setup >> 3);
    c.faults.all.udp_drop = 0.25;
    c.faults.all.tcp_drop = 0.25;
    c.faults.all.duplicate = 0.25;
    if (setup & 2) {
      c.faults.all.delay_s = 0.5;
      c.faults.all.delay_jitter_s = 0.5;  // always due before the next message (1000 s later)
    }
  }
  Endpoint e(c);
  if (setup & 4) {
    ParseContext ctx;
    ctx.map_rows = 10;
    ctx.map_cols = 8;
    ctx.target_count = 4;
    e.set_parse_context(ctx);
  }
  const bool faulty = (setup & 1) != 0;
  std::map<std::pair<std::uint32_t, Transport>, std::uint64_t> next_seq;  // next number expected
  std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  SimNanos now = 0;
  bool saw_parts = false;  // a TARC / PREFC / XPREFC part reached reassembly
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view record = rest.substr(0, nl);
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (record.empty()) continue;
    const std::uint8_t flags = static_cast<std::uint8_t>(record[0]);
    const std::string_view bytes = record.substr(1);
    const std::uint32_t source = kSources[flags & 3];
    const Transport t = (flags & 4) ? Transport::kTcp : Transport::kUdp;
    const bool truncated = t == Transport::kUdp && (flags & 8);
    const std::string cut = t == Transport::kTcp && (flags & 16) ? "read timeout" : "";
    const std::size_t wire = bytes.size() + (truncated ? 1 + (flags >> 5) * 97u : 0u);
    now += from_seconds(1000);

    const EndpointStats before = e.stats();
    const std::size_t held_before = e.held();
    const std::vector<Incoming> out =
        EndpointReceiveProbe::receive(e, bytes, wire, truncated, t, source, cut, now);
    const EndpointStats after = e.stats();
    const auto d = [&](std::uint64_t EndpointStats::*f) { return after.*f - before.*f; };

    // Exactly one fate, and the counters agree with what came out.
    check(d(&EndpointStats::received) == out.size(), "received != delivered", bytes);
    check(d(&EndpointStats::reassembled) <= d(&EndpointStats::parts), "whole without parts", bytes);
    saw_parts = saw_parts || d(&EndpointStats::parts) > 0;
    if (d(&EndpointStats::parts) > 0) {
      // TARC / PREFC / XPREFC parts (this one, a copy, or held ones now due) are kept for
      // reassembly, so a part's fate is "held for its set" until the set completes: only the
      // per-delivery checks below apply.
      check(d(&EndpointStats::reassembled) <= out.size(), "reassembled but not delivered", bytes);
    } else {
      check(d(&EndpointStats::duplicated) <= 1 && d(&EndpointStats::delayed) <= 1,
            "more than one copy counted", bytes);
      check(d(&EndpointStats::refused) <= d(&EndpointStats::ignored), "refused but not ignored",
            bytes);
      check(d(&EndpointStats::sent_udp) + d(&EndpointStats::sent_tcp) +
                    d(&EndpointStats::send_failed) ==
                0,
            "receiving sent something", bytes);
      // Everything held before is due now (delays < 1000 s), so it all came out.
      const std::size_t copies = 1 + d(&EndpointStats::duplicated);
      const bool held_now = d(&EndpointStats::delayed) == 1;
      check(e.held() == (held_now ? copies : 0), "held count wrong", bytes);
      check(out.size() >= held_before, "a due held message stayed held", bytes);
      const std::size_t fresh = out.size() - held_before;  // delivered from this message
      const bool delivered = fresh > 0;
      check(fresh == 0 || fresh == copies, "delivered copies differ from duplicated", bytes);
      check(!(held_now && delivered), "held and delivered at once", bytes);
      const std::uint64_t fates = d(&EndpointStats::own) + d(&EndpointStats::rejected) +
                                  d(&EndpointStats::ignored) + d(&EndpointStats::dropped) +
                                  d(&EndpointStats::auth_refused) + d(&EndpointStats::delayed) +
                                  (delivered ? 1 : 0);
      check(fates == 1, "not exactly one fate", bytes);
      if (d(&EndpointStats::duplicated) == 1) {
        check(held_now || delivered, "duplicated but neither held nor delivered", bytes);
      }
      if (wire > kMaxMessageBytes || truncated || !cut.empty()) {
        check(delivered == false && !held_now, "oversize, truncated or cut message accepted",
              bytes);
      }
    }

    for (const Incoming& m : out) {
      check(m.bytes <= kMaxMessageBytes, "oversize message delivered", bytes);
      check(m.delivered_at == now, "delivered_at is not now", bytes);
      check(!m.counted, "counted without a gate", bytes);
      const std::optional<std::uint32_t> sender = parse_ipv4(m.message.sender);
      check(sender.has_value() && *sender == m.sender, "field 1 and sender differ", bytes);
      check(!(m.transport == Transport::kUdp && (m.sender == kOwn || m.source == kOwn)),
            "own UDP delivered", bytes);
      if (is_control(m.message.body)) {
        check(m.source == kAllowed && m.sender == kAllowed, "CONTROL from outside delivered",
              bytes);
      }
      // Dropped and refused-later messages use up numbers too, so without faults the numbers
      // are 0, 1, 2...; with them they only increase. A duplicate follows its original.
      auto& seq = next_seq[{m.sender, m.transport}];
      if (m.duplicate) {
        check(seq > 0 && m.sequence + 1 == seq, "duplicate of an unseen message", bytes);
      } else {
        // Parts held for reassembly use up numbers too: once any came, numbers only increase.
        check(faulty || saw_parts ? m.sequence >= seq : m.sequence == seq, "sequence out of order",
              bytes);
        seq = m.sequence + 1;
      }
    }
  }
  return 0;
}
