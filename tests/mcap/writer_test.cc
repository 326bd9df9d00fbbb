// Tests of src/mcap: CRC-32 check values, the exact bytes of records (MCAP specification,
// little-endian fields, length prefixes), and whole files read back here record by record:
// magic at both ends, every CRC (chunks, data section, summary), message indexes pointing at
// their messages, chunk indexes at their chunks, statistics, with and without zstd.
#include <gtest/gtest.h>
#include <zstd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "mcap/crc32.h"
#include "mcap/records.h"
#include "mcap/writer.h"

namespace garcia::mcap {
namespace {

std::uint64_t u64(const std::string& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b.at(at + i));
  return v;
}
std::uint32_t u32(const std::string& b, std::size_t at) {
  return static_cast<std::uint32_t>(u64(b.substr(at, 4) + std::string(4, '\0'), 0));
}
std::uint16_t u16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(u32(b.substr(at, 2) + std::string(2, '\0'), 0));
}

TEST(Crc32, MatchesTheStandardCheckValues) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(""), 0u);
  Crc32 c;
  c.update("1234");
  c.update("56789");
  EXPECT_EQ(c.value(), 0xCBF43926u);
}

TEST(Records, OpcodesAreTheSpecificationsNumbers) {
  EXPECT_EQ(static_cast<int>(Op::kChunkIndex), 0x08);
  EXPECT_EQ(static_cast<int>(Op::kStatistics), 0x0B);
  EXPECT_EQ(static_cast<int>(Op::kSummaryOffset), 0x0E);
  EXPECT_EQ(static_cast<int>(Op::kDataEnd), 0x0F);
  EXPECT_EQ(data_end_record(0x01020304u), std::string("\x0f\x04\0\0\0\0\0\0\0\x04\x03\x02\x01", 13));
}

TEST(Records, HeaderAndMessageBytesFollowTheSpecification) {
  const std::string h = header_record("", "lib");
  const std::string want_h("\x01\x0b\0\0\0\0\0\0\0\0\0\0\0\x03\0\0\0lib", 20);
  EXPECT_EQ(h, want_h);
  const std::string m = message_record(0x0102, 7, 0x1122334455667788ull, 9, "ab");
  ASSERT_EQ(m.size(), 9u + 2 + 4 + 8 + 8 + 2);
  EXPECT_EQ(m[0], '\x05');
  EXPECT_EQ(u64(m, 1), 24u);
  EXPECT_EQ(u16(m, 9), 0x0102);
  EXPECT_EQ(u32(m, 11), 7u);
  EXPECT_EQ(u64(m, 15), 0x1122334455667788ull);
  EXPECT_EQ(u64(m, 23), 9u);
  EXPECT_EQ(m.substr(31), "ab");
  EXPECT_EQ(std::string(magic()), std::string("\x89MCAP0\r\n", 8));
}

// A file read back: every record's opcode and offset, and the checks of the specification.
struct Parsed {
  std::vector<std::pair<std::uint8_t, std::size_t>> records;  // (opcode, offset) top level
  std::map<std::uint16_t, std::uint64_t> messages_per_channel;  // counted inside the chunks
  std::uint64_t statistics_messages = 0;
  int chunks = 0, chunk_indexes = 0, message_indexes = 0;
};

Parsed parse_and_check(const std::string& b) {
  Parsed p;
  EXPECT_EQ(b.substr(0, 8), std::string(magic()));
  EXPECT_EQ(b.substr(b.size() - 8), std::string(magic()));
  std::size_t at = 8;
  std::map<std::size_t, std::string> chunk_records;  // chunk offset -> uncompressed records
  while (at < b.size() - 8) {
    const auto op = static_cast<std::uint8_t>(b[at]);
    const std::uint64_t len = u64(b, at + 1);
    const std::size_t c = at + 9;
    p.records.emplace_back(op, at);
    if (op == 0x06) {  // Chunk
      ++p.chunks;
      const std::uint64_t usize = u64(b, c + 16);
      const std::uint32_t ucrc = u32(b, c + 24);
      const std::uint32_t clen = u32(b, c + 28);
      const std::string comp = b.substr(c + 32, clen);
      const std::size_t rl_at = c + 32 + clen;
      const std::string packed = b.substr(rl_at + 8, u64(b, rl_at));
      std::string raw = packed;
      if (comp == "zstd") {
        raw.assign(usize, '\0');
        EXPECT_EQ(ZSTD_decompress(raw.data(), raw.size(), packed.data(), packed.size()), usize);
      } else {
        EXPECT_EQ(comp, "");
      }
      EXPECT_EQ(raw.size(), usize);
      EXPECT_EQ(crc32(raw), ucrc) << "chunk CRC";
      for (std::size_t k = 0; k < raw.size(); k += 9 + u64(raw, k + 1)) {
        EXPECT_EQ(raw[k], '\x05');
        ++p.messages_per_channel[u16(raw, k + 9)];
      }
      chunk_records[at] = raw;
    } else if (op == 0x07) {  // Message Index: each entry names a message of that time
      ++p.message_indexes;
      const std::uint16_t ch = u16(b, c);
      const std::uint32_t n = u32(b, c + 2);
      const std::string& raw = chunk_records.rbegin()->second;
      for (std::uint32_t e = 0; e < n; e += 16) {
        const std::uint64_t time = u64(b, c + 6 + e), off = u64(b, c + 6 + e + 8);
        EXPECT_EQ(raw.at(off), '\x05');
        EXPECT_EQ(u16(raw, off + 9), ch);
        EXPECT_EQ(u64(raw, off + 15), time);
      }
    } else if (op == 0x0F) {  // Data End: CRC of everything before it
      EXPECT_EQ(u32(b, c), crc32(std::string_view(b).substr(0, at))) << "data section CRC";
    } else if (op == 0x08) {  // Chunk Index: points at a chunk record of the given length
      ++p.chunk_indexes;
      const std::uint64_t start = u64(b, c + 16), length = u64(b, c + 24);
      EXPECT_EQ(b.at(start), '\x06');
      EXPECT_EQ(9 + u64(b, start + 1), length);
    } else if (op == 0x0B) {  // Statistics
      p.statistics_messages = u64(b, c);
    } else if (op == 0x02) {  // Footer: summary CRC over summary start .. offset fields
      const std::uint64_t summary_start = u64(b, c);
      EXPECT_EQ(static_cast<std::uint8_t>(b.at(summary_start)), 0x03);  // schemas first
      EXPECT_EQ(u32(b, c + 16),
                crc32(std::string_view(b).substr(summary_start, c + 16 - summary_start)));
    }
    at = c + len;
  }
  EXPECT_EQ(at, b.size() - 8);
  return p;
}

std::string write_sample(Compression compression, std::size_t chunk_size) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "sample.mcap").string();
  {
    Writer::Options o;
    o.compression = compression;
    o.chunk_size = chunk_size;
    Writer w(path, o);
    const auto s = w.add_schema("garcia.Test", "jsonschema", R"({"type":"object"})");
    const auto a = w.add_channel(s, "/a", "json");
    const auto b = w.add_channel(s, "/b", "json", {{"robot", "1"}});
    for (int i = 0; i < 300; ++i) {
      w.write(i % 3 == 0 ? b : a, 1000ull * i, 1000ull * i, R"({"i":)" + std::to_string(i) + "}");
    }
    w.close();
    EXPECT_EQ(w.statistics().message_count, 300u);
  }
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Writer, UncompressedFileReadsBackWithEveryCrcAndIndex) {
  const Parsed p = parse_and_check(write_sample(Compression::kNone, 1024));
  EXPECT_GT(p.chunks, 3);  // 1 KiB chunks: several
  EXPECT_EQ(p.chunk_indexes, p.chunks);
  EXPECT_EQ(p.message_indexes, 2 * p.chunks);  // both channels in every chunk
  EXPECT_EQ(p.messages_per_channel.at(0), 200u);
  EXPECT_EQ(p.messages_per_channel.at(1), 100u);
  EXPECT_EQ(p.statistics_messages, 300u);
  ASSERT_FALSE(p.records.empty());
  EXPECT_EQ(p.records.front().first, 0x01);  // Header first
  EXPECT_EQ(p.records.back().first, 0x02);   // Footer last
}

TEST(Writer, ZstdChunksDecompressToTheirRecords) {
  const std::string plain = write_sample(Compression::kNone, 1 << 20);
  const std::string packed = write_sample(Compression::kZstd, 1 << 20);
  const Parsed p = parse_and_check(packed);
  EXPECT_EQ(p.chunks, 1);
  EXPECT_EQ(p.messages_per_channel.at(0) + p.messages_per_channel.at(1), 300u);
  EXPECT_LT(packed.size(), plain.size());
}

TEST(Writer, UnwritablePathThrowsNamingIt) {
  try {
    Writer w("/nonexistent-dir/x.mcap", {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.mcap"), std::string::npos);
  }
}

}  // namespace
}  // namespace garcia::mcap
