// Chunk compression for the MCAP writer: none, or zstd through Debian's libzstd.
#pragma once

#include <string>
#include <string_view>

namespace garcia::mcap {

enum class Compression { kNone, kZstd };

// The name the MCAP Chunk record carries: "" for none, "zstd".
const char* compression_name(Compression c);
// Parses "none" or "zstd"; false for anything else.
bool parse_compression(std::string_view text, Compression* out);
// `bytes` compressed with `c` (kNone: returned unchanged); throws std::runtime_error if the
// library fails.
std::string compress(Compression c, std::string_view bytes);

}  // namespace garcia::mcap
