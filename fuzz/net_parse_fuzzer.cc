// libFuzzer target for the protocol parser (src/net/codec_parse.cc). Invariants checked on
// every input: parsing never crashes or trips a sanitizer; a verdict other than ok carries a
// reason; an accepted message formats (exact float format) back to bytes that parse to the
// same message. The first byte chooses the parse context (known map size / target count).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "net/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace garcia::net;
  ParseContext ctx;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (size > 0 && (data[0] & 0x80) != 0) {  // high bit set: a known map and target count
    ctx.map_rows = 1 + (data[0] & 0x0f);
    ctx.map_cols = 1 + ((data[0] >> 4) & 0x07);
    ctx.target_count = 1 + (data[0] & 0x07);
    bytes.remove_prefix(1);
  }
  ParseResult r = parse_message(bytes, ctx);
  if (!r.ok()) {
    if (r.reason.empty()) {
      std::fprintf(stderr, "verdict %s without a reason\n", parse_status_name(r.status));
      std::abort();
    }
    return 0;
  }
  FormatOptions exact;
  exact.float_format = FloatFormat::kRoundTrip;
  std::string again = format_message(r.message, exact);
  ParseResult r2 = parse_message(again, ctx);
  if (!r2.ok() || !(r2.message == r.message)) {
    std::fprintf(stderr, "round trip failed: '%s' -> %s\n", again.c_str(), r2.reason.c_str());
    std::abort();
  }
  return 0;
}
