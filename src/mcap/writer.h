// An MCAP file writer, written against the public MCAP specification: magic, Header, Schema
// and Channel records, Chunks (optionally zstd) each followed by its Message Index records,
// Data End with the data section's CRC, a summary section (Schemas, Channels, Chunk Indexes,
// Statistics) with Summary Offset records, and the Footer with the summary's CRC.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mcap/compression.h"
#include "mcap/crc32.h"
#include "mcap/records.h"

namespace garcia::mcap {

class Writer {
 public:
  struct Options {
    Compression compression = Compression::kZstd;  // of every chunk
    std::size_t chunk_size = 1 << 20;  // uncompressed bytes after which a chunk is closed
    std::string profile;               // Header profile ("" = none)
    std::string library = "garcia-arena";  // Header library
  };
  // Creates `path` and writes the magic and the Header; throws std::runtime_error naming the
  // path if it cannot be written.
  Writer(const std::string& path, Options options);
  ~Writer();  // finishes the file if close() was not called (errors are swallowed there)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Registers a schema (ids from 1); written at once, and again in the summary.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  // Registers a channel on `schema_id` (0 = none); ids from 0.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Appends one message (times in nanoseconds) to the open chunk.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
             const std::string& data);
  // Flushes the last chunk and writes Data End, the summary, the Footer and the closing magic.
  void close();

  const Statistics& statistics() const { return stats_; }  // counts so far

 private:
  void emit(const std::string& bytes);  // to the file, counted in the data CRC and offset
  void flush_chunk();                   // the open chunk and its message indexes, if any

  std::string path_;
  Options options_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;  // bytes written so far
  Crc32 data_crc_;            // of every byte before Data End
  bool closed_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics stats_;
  std::vector<std::uint32_t> sequence_;  // next sequence number per channel
  // The open chunk: its uncompressed records, time range and per-channel index entries.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
};

}  // namespace garcia::mcap
