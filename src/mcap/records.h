// The MCAP record layouts (public specification, format version 0): each record is an opcode
// byte, a uint64 little-endian content length and the content. These functions return a whole
// record's bytes; the writer (writer.h) puts them in order.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace garcia::mcap {

// The opcodes of the records this project writes.
enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// The 8 bytes that open and close every MCAP file: 0x89 "MCAP0" CR LF.
std::string_view magic();

// Little-endian field encoders, appending to `out`.
void put_u8(std::string& out, std::uint8_t v);
void put_u16(std::string& out, std::uint16_t v);
void put_u32(std::string& out, std::uint32_t v);
void put_u64(std::string& out, std::uint64_t v);
void put_string(std::string& out, std::string_view s);  // uint32 length + bytes
// Map<string,string>: uint32 byte length, then key/value strings in key order.
void put_string_map(std::string& out, const std::map<std::string, std::string>& m);

// A whole record: opcode, uint64 length of `content`, content.
std::string record(Op op, std::string_view content);

struct Schema {
  std::uint16_t id = 0;  // > 0
  std::string name;      // e.g. "foxglove.PoseInFrame"
  std::string encoding;  // "jsonschema"
  std::string data;      // the schema text
};
struct Channel {
  std::uint16_t id = 0;         // unique in the file
  std::uint16_t schema_id = 0;  // 0 = schemaless
  std::string topic;            // e.g. "/robot0/pose"
  std::string message_encoding;                 // "json"
  std::map<std::string, std::string> metadata;  // free key/value pairs
};
struct ChunkInfo {  // the fields of a Chunk record besides its records
  std::uint64_t start = 0, end = 0;    // earliest and latest message log_time (ns)
  std::uint64_t uncompressed_size = 0;  // bytes of the records before compression
  std::uint32_t uncompressed_crc = 0;   // CRC-32 of those bytes
  std::string compression;              // "" or "zstd"
};
struct ChunkIndex {  // where a chunk and its message indexes are in the file
  std::uint64_t start = 0, end = 0;        // its messages' log_time range (ns)
  std::uint64_t chunk_start_offset = 0;    // file offset of the chunk record's opcode
  std::uint64_t chunk_length = 0;          // bytes of the whole chunk record
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> record offset
  std::uint64_t message_index_length = 0;  // bytes of the message index records after it
  std::string compression;                 // as in the chunk
  std::uint64_t compressed_size = 0;       // bytes of the chunk's records field
  std::uint64_t uncompressed_size = 0;     // bytes before compression
};
struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t start = 0, end = 0;                       // log_time range of all messages
  std::map<std::uint16_t, std::uint64_t> channel_counts;  // messages per channel
};

std::string header_record(std::string_view profile, std::string_view library);
std::string schema_record(const Schema& s);
std::string channel_record(const Channel& c);
std::string message_record(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time,
                           std::uint64_t publish_time, std::string_view data);
std::string chunk_record(const ChunkInfo& c, std::string_view records);
// entries: (log_time, offset of the message record inside the uncompressed chunk)
std::string message_index_record(std::uint16_t channel,
                                 const std::vector<std::pair<std::uint64_t, std::uint64_t>>& e);
std::string chunk_index_record(const ChunkIndex& c);
std::string data_end_record(std::uint32_t data_crc);
std::string statistics_record(const Statistics& s);
std::string summary_offset_record(Op group, std::uint64_t start, std::uint64_t length);
// The Footer's content up to (not including) its CRC: opcode, length, both offsets. The CRC of
// the summary covers these bytes too, so the writer appends the CRC itself.
std::string footer_head(std::uint64_t summary_start, std::uint64_t summary_offset_start);

}  // namespace garcia::mcap
