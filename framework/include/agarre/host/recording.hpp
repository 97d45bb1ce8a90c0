// Recording files (.agrec): the values of one connection, cycle by cycle, with their
// stamps, so that a filter chain can be regression-tested offline. Format: docs/recording-format.md.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "agarre/slot.hpp"

namespace agarre {

struct RecordingHeader {
  std::string type_name;
  std::uint32_t type_version = 0;
  std::uint32_t type_size = 0;
  std::string source;  // what was recorded, e.g. "camera.image"
};

struct RecordedValue {
  std::uint64_t cycle = 0;
  double time_s = 0.0;
  bool present = false;
  std::vector<std::uint8_t> bytes;
};

class RecordingWriter {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  RecordingWriter(const std::string& path, const RecordingHeader& header);
  void write(const RecordedValue& v);
  // Records the slot's current value (absent values are recorded as absent).
  void write(const SlotBase& slot, std::uint64_t cycle, double time_s);
  void flush() { out_.flush(); }

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<std::uint8_t> scratch_;
};

class RecordingReader {
 public:
  // Throws std::runtime_error naming the file on a missing file or a bad header.
  explicit RecordingReader(const std::string& path);
  const RecordingHeader& header() const { return header_; }
  // The next value, or nullopt at the end; throws on a truncated record.
  std::optional<RecordedValue> next();
  void rewind();

 private:
  std::string path_;
  std::ifstream in_;
  RecordingHeader header_;
  std::streampos first_record_;
  std::uint64_t file_size_ = 0;
};

}  // namespace agarre
