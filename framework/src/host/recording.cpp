#include "agarre/host/recording.hpp"

#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace agarre {

namespace {
constexpr char kMagic[8] = {'A', 'G', 'R', 'E', 'C', '\0', '\0', '\1'};
constexpr std::uint32_t kMaxHeader = 1u << 16;
constexpr std::uint32_t kMaxValue = 1u << 30;

template <class T>
void put(std::ofstream& o, T v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
bool get(std::ifstream& i, T& v) {
  return static_cast<bool>(i.read(reinterpret_cast<char*>(&v), sizeof(T)));
}
}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const RecordingHeader& h) : path_(path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create recording file '" + path + "'");
  const std::string json = nlohmann::json{{"format", 1},
                                          {"type", h.type_name},
                                          {"type_version", h.type_version},
                                          {"type_size", h.type_size},
                                          {"source", h.source}}
                               .dump();
  out_.write(kMagic, sizeof kMagic);
  put<std::uint32_t>(out_, static_cast<std::uint32_t>(json.size()));
  out_.write(json.data(), static_cast<std::streamsize>(json.size()));
}

void RecordingWriter::write(const RecordedValue& v) {
  put<std::uint64_t>(out_, v.cycle);
  put<double>(out_, v.time_s);
  put<std::uint8_t>(out_, v.present ? 1 : 0);
  put<std::uint32_t>(out_, static_cast<std::uint32_t>(v.bytes.size()));
  out_.write(reinterpret_cast<const char*>(v.bytes.data()), static_cast<std::streamsize>(v.bytes.size()));
  if (!out_) throw std::runtime_error("cannot write recording file '" + path_ + "' (disk full?)");
}

void RecordingWriter::write(const SlotBase& slot, std::uint64_t cycle, double time_s) {
  scratch_.clear();
  const bool present = slot.present();
  if (present) {
    ByteWriter w(scratch_);
    slot.serialize(w);
  }
  put<std::uint64_t>(out_, cycle);
  put<double>(out_, present ? slot.stamp().time_s : time_s);
  put<std::uint8_t>(out_, present ? 1 : 0);
  put<std::uint32_t>(out_, static_cast<std::uint32_t>(scratch_.size()));
  out_.write(reinterpret_cast<const char*>(scratch_.data()), static_cast<std::streamsize>(scratch_.size()));
  if (!out_) throw std::runtime_error("cannot write recording file '" + path_ + "' (disk full?)");
}

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  in_.open(path, std::ios::binary | std::ios::ate);
  if (!in_) throw std::runtime_error("cannot open recording file '" + path + "'");
  file_size_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  char magic[8];
  if (!in_.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error("'" + path + "' is not an agarre recording (bad magic bytes)");
  std::uint32_t n = 0;
  if (!get(in_, n) || n > kMaxHeader) throw std::runtime_error("'" + path + "': recording header is truncated or too large");
  std::string json(n, '\0');
  if (!in_.read(json.data(), n)) throw std::runtime_error("'" + path + "': recording header is truncated");
  try {
    const auto j = nlohmann::json::parse(json);
    if (j.at("format").get<int>() != 1)
      throw std::runtime_error("unsupported recording format " + std::to_string(j.at("format").get<int>()));
    header_.type_name = j.at("type").get<std::string>();
    header_.type_version = j.at("type_version").get<std::uint32_t>();
    header_.type_size = j.at("type_size").get<std::uint32_t>();
    header_.source = j.value("source", "");
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + path + "': bad recording header: " + e.what());
  }
  first_record_ = in_.tellg();
}

std::optional<RecordedValue> RecordingReader::next() {
  RecordedValue v;
  if (!get(in_, v.cycle)) {
    if (in_.gcount() == 0) return std::nullopt;  // clean end of file
    throw std::runtime_error("'" + path_ + "': truncated record header at the end of the file");
  }
  std::uint8_t present = 0;
  std::uint32_t n = 0;
  if (!get(in_, v.time_s) || !get(in_, present) || !get(in_, n) || n > kMaxValue)
    throw std::runtime_error("'" + path_ + "': truncated record after cycle " + std::to_string(v.cycle));
  v.present = present != 0;
  // Checked against what the file still holds before anything is allocated (a corrupt length
  // would otherwise reserve up to 1 GiB per record).
  const auto left = file_size_ - static_cast<std::uint64_t>(in_.tellg());
  if (n > left)
    throw std::runtime_error("'" + path_ + "': the value at cycle " + std::to_string(v.cycle) + " claims " + std::to_string(n) +
                             " bytes, and the file has " + std::to_string(left) + " left (truncated or corrupt)");
  v.bytes.resize(n);
  if (n && !in_.read(reinterpret_cast<char*>(v.bytes.data()), n))
    throw std::runtime_error("'" + path_ + "': truncated value at cycle " + std::to_string(v.cycle));
  return v;
}

void RecordingReader::rewind() {
  in_.clear();
  in_.seekg(first_record_);
}

}  // namespace agarre
