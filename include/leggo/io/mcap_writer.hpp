#pragma once
// An MCAP file (the public MCAP format specification, major version 0), the
// container rosbag2 and Foxglove read: schemas, channels and messages in
// chunks, each chunk followed by one message index per channel, then a
// summary section (schemas, channels, statistics, chunk indexes) and its
// offsets, so that a reader seeks to any channel and time without reading
// the whole file. Messages are stored uncompressed; each chunk carries the
// CRC-32 of its records.
//
// Written into a file leggo is staging (a run folder being made): errors
// are OutputError naming the file; close() must succeed for the file to be
// whole.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace leggo::io {

class McapWriter {
 public:
  /// Creates `path` with MCAP's magic and header (`profile`: "ros2" for ROS 2 messages).
  McapWriter(const std::filesystem::path& path, const std::string& profile, const std::string& library);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema (e.g. "sensor_msgs/msg/Imu", encoding "ros2msg", the .msg text); its id.
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, const std::string& data);
  /// A channel (a topic, its message encoding, e.g. "cdr"); its id.
  std::uint16_t addChannel(std::uint16_t schema, const std::string& topic, const std::string& message_encoding);
  /// One message, times in nanoseconds.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time, const std::uint8_t* data,
             std::size_t size);
  /// The last chunk, the summary and the footer; the file is whole after it.
  void close();
  bool ok() const { return file_ != nullptr && !failed_; }
  /// Bytes written so far.
  std::uint64_t size() const { return offset_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time, end_time, offset, length, index_length, records_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void put(const std::vector<std::uint8_t>& bytes);
  void flushChunk();
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  bool failed_ = false, closed_ = false;
  std::string error_;  // the first write's failure, as the system said it
  std::uint64_t offset_ = 0;
  std::vector<std::vector<std::uint8_t>> schemas_, channels_;  // their records, for the summary
  std::vector<std::uint8_t> chunk_;  // the open chunk's records
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // time, offset
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndexEntry> chunks_;
  std::map<std::uint16_t, std::uint64_t> counts_;  // messages per channel
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
};

/// CRC-32 (ISO-HDLC, as zlib's crc32), the checksum MCAP uses.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace leggo::io
