#include "mcap/writer.h"

#include <algorithm>
#include <stdexcept>

namespace garcia::mcap {

Writer::Writer(const std::string& path, Options options)
    : path_(path), options_(std::move(options)) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw std::runtime_error("cannot write the MCAP file '" + path +
                             "': check that its directory exists and is writable");
  }
  emit(std::string(magic()));
  emit(header_record(options_.profile, options_.library));
}

Writer::~Writer() {
  if (closed_) return;
  try {
    close();
  } catch (...) {  // a destructor must not throw; close() reports errors to explicit callers
  }
}

void Writer::emit(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("error writing the MCAP file '" + path_ + "'");
  data_crc_.update(bytes);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  if (schemas_.size() >= 0xFFFEu) throw std::runtime_error("MCAP: too many schemas");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  emit(schema_record(s));
  schemas_.push_back(std::move(s));
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (channels_.size() >= 0xFFFFu) throw std::runtime_error("MCAP: too many channels");
  if (schema_id > schemas_.size()) throw std::runtime_error("MCAP: unknown schema id");
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, message_encoding,
            metadata};
  emit(channel_record(c));
  channels_.push_back(std::move(c));
  sequence_.push_back(0);
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                   const std::string& data) {
  if (closed_) throw std::runtime_error("MCAP: write after close");
  if (channel >= channels_.size()) throw std::runtime_error("MCAP: unknown channel id");
  if (chunk_.empty()) {
    chunk_start_ = chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  chunk_ += message_record(channel, sequence_[channel]++, log_time, publish_time, data);
  if (stats_.message_count == 0) stats_.start = stats_.end = log_time;
  stats_.start = std::min(stats_.start, log_time);
  stats_.end = std::max(stats_.end, log_time);
  ++stats_.message_count;
  ++stats_.channel_counts[channel];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkInfo info;
  info.start = chunk_start_;
  info.end = chunk_end_;
  info.uncompressed_size = chunk_.size();
  info.uncompressed_crc = crc32(chunk_);
  info.compression = compression_name(options_.compression);
  const std::string packed = compress(options_.compression, chunk_);
  ChunkIndex ci;
  ci.start = info.start;
  ci.end = info.end;
  ci.chunk_start_offset = offset_;
  ci.compression = info.compression;
  ci.compressed_size = packed.size();
  ci.uncompressed_size = chunk_.size();
  const std::string rec = chunk_record(info, packed);
  ci.chunk_length = rec.size();
  emit(rec);
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ci.message_index_offsets[channel] = offset_;
    emit(message_index_record(channel, entries));
  }
  ci.message_index_length = offset_ - index_start;
  chunk_indexes_.push_back(std::move(ci));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  emit(data_end_record(data_crc_.value()));
  // The summary: one group per record kind, each located by a Summary Offset record.
  const std::uint64_t summary_start = offset_;
  Crc32 summary_crc;
  std::vector<std::string> offsets;
  auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& r : records) {
      emit(r);
      summary_crc.update(r);
    }
    offsets.push_back(summary_offset_record(op, start, offset_ - start));
  };
  std::vector<std::string> recs;
  for (const Schema& s : schemas_) recs.push_back(schema_record(s));
  group(Op::kSchema, recs);
  recs.clear();
  for (const Channel& c : channels_) recs.push_back(channel_record(c));
  group(Op::kChannel, recs);
  recs.clear();
  for (const ChunkIndex& c : chunk_indexes_) recs.push_back(chunk_index_record(c));
  group(Op::kChunkIndex, recs);
  group(Op::kStatistics, {statistics_record(stats_)});
  const std::uint64_t summary_offset_start = offset_;
  for (const std::string& r : offsets) {
    emit(r);
    summary_crc.update(r);
  }
  const std::string head = footer_head(summary_start, summary_offset_start);
  summary_crc.update(head);
  std::string footer = head;
  put_u32(footer, summary_crc.value());
  emit(footer);
  emit(std::string(magic()));
  out_.flush();
  if (!out_) throw std::runtime_error("error writing the MCAP file '" + path_ + "'");
  out_.close();
}

}  // namespace garcia::mcap
