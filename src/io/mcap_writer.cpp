#include "leggo/io/mcap_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "leggo/io/output_file.hpp"

namespace leggo::io {
namespace {

constexpr std::uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
enum Op : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};
constexpr std::size_t kChunkSize = 1 << 20;  // bytes of records per chunk: a reader's unit of seeking

// Little-endian fields, as MCAP lays them out.
struct Fields {
  std::vector<std::uint8_t> b;
  template <typename T>
  Fields& num(T v) {
    const std::size_t at = b.size();
    b.resize(at + sizeof(T));
    std::memcpy(b.data() + at, &v, sizeof(T));  // the machines we run on are little-endian
    return *this;
  }
  Fields& str(const std::string& s) {
    num<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
  Fields& bytes(const std::vector<std::uint8_t>& v) {
    b.insert(b.end(), v.begin(), v.end());
    return *this;
  }
};

// <opcode><u64 length><content>, appended to `out`.
void appendRecord(std::vector<std::uint8_t>& out, std::uint8_t op, const Fields& content) {
  Fields head;
  head.num(op).num<std::uint64_t>(content.b.size());
  out.insert(out.end(), head.b.begin(), head.b.end());
  out.insert(out.end(), content.b.begin(), content.b.end());
}

std::vector<std::uint8_t> record(std::uint8_t op, const Fields& content) {
  std::vector<std::uint8_t> r;
  appendRecord(r, op, content);
  return r;
}

const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = crcTable()[(crc ^ data[i]) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(const std::filesystem::path& path, const std::string& profile, const std::string& library)
    : path_(path) {
  file_ = std::fopen(path.c_str(), "wbx");  // a new file in the folder being staged
  if (file_ == nullptr) throw OutputError(path.string() + ": cannot create the MCAP log: " + std::strerror(errno));
  put(std::vector<std::uint8_t>(kMagic, kMagic + sizeof kMagic));
  Fields h;
  h.str(profile).str(library);
  put(record(kHeader, h));
}

McapWriter::~McapWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void McapWriter::put(const std::vector<std::uint8_t>& bytes) {
  if (failed_ || file_ == nullptr) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    failed_ = true;
    error_ = std::strerror(errno);
  }
  offset_ += bytes.size();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
  Fields f;
  f.num(id).str(name).str(encoding).str(data);
  schemas_.push_back(record(kSchema, f));
  put(schemas_.back());
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema, const std::string& topic,
                                     const std::string& message_encoding) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  Fields f;
  f.num(id).num(schema).str(topic).str(message_encoding).num<std::uint32_t>(0);  // no metadata
  channels_.push_back(record(kChannel, f));
  put(channels_.back());
  counts_[id] = 0;
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::uint8_t* data, std::size_t size) {
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  if (messages_ == 0) first_time_ = last_time_ = log_time;
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  Fields f;
  f.num(channel).num(sequence_[channel]++).num(log_time).num(publish_time);
  f.b.insert(f.b.end(), data, data + size);
  appendRecord(chunk_, kMessage, f);
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  ++messages_;
  ++counts_[channel];
  if (chunk_.size() >= kChunkSize) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  ChunkIndexEntry e{chunk_start_, chunk_end_, offset_, 0, 0, chunk_.size(), {}};
  Fields c;
  c.num(chunk_start_).num(chunk_end_).num<std::uint64_t>(chunk_.size())
      .num(crc32(chunk_.data(), chunk_.size())).str("").num<std::uint64_t>(chunk_.size()).bytes(chunk_);
  put(record(kChunk, c));
  e.length = offset_ - e.offset;
  const std::uint64_t indexes = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    e.index_offsets[channel] = offset_;
    Fields m;
    m.num(channel).num<std::uint32_t>(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) m.num(time).num(at);
    put(record(kMessageIndex, m));
  }
  e.index_length = offset_ - indexes;
  chunks_.push_back(e);
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flushChunk();
  Fields end;
  end.num<std::uint32_t>(0);  // no CRC of the data section
  put(record(kDataEnd, end));
  // The summary: each group's records, and where each group starts.
  const std::uint64_t summary_start = offset_;
  std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;
  auto group = [&](std::uint8_t op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) put(r);
    groups.push_back({op, {start, offset_ - start}});
  };
  group(kSchema, schemas_);
  group(kChannel, channels_);
  Fields stats;
  stats.num(messages_).num<std::uint16_t>(static_cast<std::uint16_t>(schemas_.size()))
      .num<std::uint32_t>(static_cast<std::uint32_t>(channels_.size())).num<std::uint32_t>(0).num<std::uint32_t>(0)
      .num<std::uint32_t>(static_cast<std::uint32_t>(chunks_.size())).num(first_time_).num(last_time_)
      .num<std::uint32_t>(static_cast<std::uint32_t>(counts_.size() * 10));
  for (const auto& [channel, n] : counts_) stats.num(channel).num(n);
  group(kStatistics, {record(kStatistics, stats)});
  std::vector<std::vector<std::uint8_t>> indexes;
  for (const ChunkIndexEntry& e : chunks_) {
    Fields f;
    f.num(e.start_time).num(e.end_time).num(e.offset).num(e.length)
        .num<std::uint32_t>(static_cast<std::uint32_t>(e.index_offsets.size() * 10));
    for (const auto& [channel, at] : e.index_offsets) f.num(channel).num(at);
    f.num(e.index_length).str("").num(e.records_size).num(e.records_size);
    indexes.push_back(record(kChunkIndex, f));
  }
  group(kChunkIndex, indexes);
  const std::uint64_t offsets_start = offset_;
  for (const auto& [op, where] : groups) {
    Fields f;
    f.num(op).num(where.first).num(where.second);
    put(record(kSummaryOffset, f));
  }
  Fields footer;
  footer.num(summary_start).num(offsets_start).num<std::uint32_t>(0);  // no CRC of the summary
  put(record(kFooter, footer));
  put(std::vector<std::uint8_t>(kMagic, kMagic + sizeof kMagic));
  auto failed = [this] {
    if (!failed_) error_ = std::strerror(errno);
    failed_ = true;
  };
  if (file_ != nullptr && (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)) failed();
  if (file_ != nullptr && std::fclose(file_) != 0) failed();
  file_ = nullptr;
  if (failed_) throw OutputError("cannot write " + path_.string() + ": " + error_);
}

}  // namespace leggo::io
