#include "mcap/records.h"

namespace garcia::mcap {

std::string_view magic() {
  static constexpr char kMagic[] = "\x89MCAP0\r\n";
  return {kMagic, 8};
}

void put_u8(std::string& out, std::uint8_t v) {
  out.push_back(static_cast<char>(v));
}

void put_u16(std::string& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

void put_string(std::string& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

void put_string_map(std::string& out, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    put_string(body, k);
    put_string(body, v);
  }
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  out += body;
}

namespace {

// Map<uint16, uint64>: uint32 byte length, then key/value pairs in key order.
void put_u16_u64_map(std::string& out, const std::map<std::uint16_t, std::uint64_t>& m) {
  put_u32(out, static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    put_u16(out, k);
    put_u64(out, v);
  }
}

}  // namespace

std::string record(Op op, std::string_view content) {
  std::string r;
  r.reserve(9 + content.size());
  put_u8(r, static_cast<std::uint8_t>(op));
  put_u64(r, content.size());
  r.append(content);
  return r;
}

std::string header_record(std::string_view profile, std::string_view library) {
  std::string c;
  put_string(c, profile);
  put_string(c, library);
  return record(Op::kHeader, c);
}

std::string schema_record(const Schema& s) {
  std::string c;
  put_u16(c, s.id);
  put_string(c, s.name);
  put_string(c, s.encoding);
  put_string(c, s.data);  // bytes: uint32 length prefix, like a string
  return record(Op::kSchema, c);
}

std::string channel_record(const Channel& ch) {
  std::string c;
  put_u16(c, ch.id);
  put_u16(c, ch.schema_id);
  put_string(c, ch.topic);
  put_string(c, ch.message_encoding);
  put_string_map(c, ch.metadata);
  return record(Op::kChannel, c);
}

std::string message_record(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time,
                           std::uint64_t publish_time, std::string_view data) {
  std::string c;
  c.reserve(22 + data.size());
  put_u16(c, channel);
  put_u32(c, sequence);
  put_u64(c, log_time);
  put_u64(c, publish_time);
  c.append(data);  // the rest of the record, no length prefix
  return record(Op::kMessage, c);
}

std::string chunk_record(const ChunkInfo& ch, std::string_view records) {
  std::string c;
  c.reserve(40 + ch.compression.size() + records.size());
  put_u64(c, ch.start);
  put_u64(c, ch.end);
  put_u64(c, ch.uncompressed_size);
  put_u32(c, ch.uncompressed_crc);
  put_string(c, ch.compression);
  put_u64(c, records.size());  // the records field has a uint64 length prefix
  c.append(records);
  return record(Op::kChunk, c);
}

std::string message_index_record(std::uint16_t channel,
                                 const std::vector<std::pair<std::uint64_t, std::uint64_t>>& e) {
  std::string c;
  put_u16(c, channel);
  put_u32(c, static_cast<std::uint32_t>(e.size() * 16));
  for (const auto& [time, offset] : e) {
    put_u64(c, time);
    put_u64(c, offset);
  }
  return record(Op::kMessageIndex, c);
}

std::string chunk_index_record(const ChunkIndex& ci) {
  std::string c;
  put_u64(c, ci.start);
  put_u64(c, ci.end);
  put_u64(c, ci.chunk_start_offset);
  put_u64(c, ci.chunk_length);
  put_u16_u64_map(c, ci.message_index_offsets);
  put_u64(c, ci.message_index_length);
  put_string(c, ci.compression);
  put_u64(c, ci.compressed_size);
  put_u64(c, ci.uncompressed_size);
  return record(Op::kChunkIndex, c);
}

std::string data_end_record(std::uint32_t data_crc) {
  std::string c;
  put_u32(c, data_crc);
  return record(Op::kDataEnd, c);
}

std::string statistics_record(const Statistics& s) {
  std::string c;
  put_u64(c, s.message_count);
  put_u16(c, s.schema_count);
  put_u32(c, s.channel_count);
  put_u32(c, 0);  // attachment_count
  put_u32(c, 0);  // metadata_count
  put_u32(c, s.chunk_count);
  put_u64(c, s.start);
  put_u64(c, s.end);
  put_u16_u64_map(c, s.channel_counts);
  return record(Op::kStatistics, c);
}

std::string summary_offset_record(Op group, std::uint64_t start, std::uint64_t length) {
  std::string c;
  put_u8(c, static_cast<std::uint8_t>(group));
  put_u64(c, start);
  put_u64(c, length);
  return record(Op::kSummaryOffset, c);
}

std::string footer_head(std::uint64_t summary_start, std::uint64_t summary_offset_start) {
  std::string r;
  put_u8(r, static_cast<std::uint8_t>(Op::kFooter));
  put_u64(r, 20);  // two uint64 offsets and the uint32 CRC
  put_u64(r, summary_start);
  put_u64(r, summary_offset_start);
  return r;
}

}  // namespace garcia::mcap
