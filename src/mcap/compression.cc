#include "mcap/compression.h"

#include <zstd.h>

#include <stdexcept>

namespace garcia::mcap {

const char* compression_name(Compression c) {
  return c == Compression::kZstd ? "zstd" : "";
}

bool parse_compression(std::string_view text, Compression* out) {
  if (text == "none") {
    *out = Compression::kNone;
  } else if (text == "zstd") {
    *out = Compression::kZstd;
  } else {
    return false;
  }
  return true;
}

std::string compress(Compression c, std::string_view bytes) {
  if (c == Compression::kNone) return std::string(bytes);
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  // Level 3, zstd's default: fast, and the JSON messages shrink about tenfold.
  const std::size_t n = ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), 3);
  if (ZSTD_isError(n)) {
    throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  }
  out.resize(n);
  return out;
}

}  // namespace garcia::mcap
