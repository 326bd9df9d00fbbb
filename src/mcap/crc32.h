// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, zlib's), the checksum the MCAP
// specification uses for chunks, the data section and the summary section.
#pragma once

#include <cstdint>
#include <string_view>

namespace garcia::mcap {

// Incremental CRC-32: feed bytes in any number of pieces, read value() at any time.
class Crc32 {
 public:
  void update(std::string_view bytes);  // add bytes to the checksum
  std::uint32_t value() const { return ~state_; }  // CRC of everything fed so far

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;  // running register, pre-inverted
};

// CRC-32 of one buffer.
std::uint32_t crc32(std::string_view bytes);

}  // namespace garcia::mcap
