// Little-endian byte encoding of port values, used by the recorder, replay and (later)
// the DDS bridge. Port types opt in by giving PortTraits<T> serialize/deserialize.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace agarre {

// Values are copied in the machine's byte order; the formats are specified little-endian.
static_assert(std::endian::native == std::endian::little, "agarre's encodings assume a little-endian machine");

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  template <class T>
    requires std::is_arithmetic_v<T>
  void put(T v) {
    put_bytes(&v, sizeof(T));
  }
  // resize + memcpy rather than insert: g++ 12 warns falsely (stringop-overflow) on insert.
  void put_bytes(const void* data, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = out_.size();
    out_.resize(at + n);
    std::memcpy(out_.data() + at, data, n);
  }
  void put_string(std::string_view s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    put_bytes(s.data(), s.size());
  }

 private:
  std::vector<std::uint8_t>& out_;
};

// Thrown on truncated or malformed input; callers turn it into a message naming the file.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
    requires std::is_arithmetic_v<T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  const std::uint8_t* take(std::size_t n) {
    if (size_ - pos_ < n) throw DecodeError("truncated value: wanted " + std::to_string(n) +
                                            " more bytes, " + std::to_string(size_ - pos_) + " left");
    const auto* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  std::string get_string() {
    const auto n = get<std::uint32_t>();
    const auto* p = take(n);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  std::size_t remaining() const { return size_ - pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace agarre
