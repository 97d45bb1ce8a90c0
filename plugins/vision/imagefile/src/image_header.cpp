#include "agarre/vision/image_header.hpp"

#include <array>
#include <cctype>
#include <cstring>

namespace agarre::vision {
namespace {

// The file's bytes, read only where they exist: every accessor checks its range.
struct Bytes {
  const unsigned char* p;
  std::size_t n;
  bool has(std::size_t at, std::size_t len) const { return at <= n && len <= n - at; }
  std::uint32_t be16(std::size_t at) const { return (std::uint32_t{p[at]} << 8) | p[at + 1]; }
  std::uint32_t be32(std::size_t at) const { return (be16(at) << 16) | be16(at + 2); }
  std::uint32_t le16(std::size_t at) const { return (std::uint32_t{p[at + 1]} << 8) | p[at]; }
  std::uint32_t le32(std::size_t at) const { return (le16(at + 2) << 16) | le16(at); }
};

std::optional<DeclaredSize> png(const Bytes& b) {
  // The signature, then the IHDR chunk: length, "IHDR", width, height (big-endian).
  if (!b.has(12, 12) || std::memcmp(b.p + 12, "IHDR", 4) != 0) return std::nullopt;
  return DeclaredSize{b.be32(16), b.be32(20), "PNG"};
}

std::optional<DeclaredSize> bmp(const Bytes& b) {
  if (!b.has(18, 8)) return std::nullopt;
  const auto height = static_cast<std::int32_t>(b.le32(22));  // negative: rows top-down
  return DeclaredSize{b.le32(18), static_cast<std::uint64_t>(height < 0 ? -static_cast<std::int64_t>(height) : height), "BMP"};
}

// P1-P6: the magic, then width and height as text, with comments from '#' to the end of a line.
std::optional<DeclaredSize> pnm(const Bytes& b) {
  std::size_t i = 2;
  std::array<std::uint64_t, 2> v{};
  for (auto& x : v) {
    while (i < b.n && (std::isspace(b.p[i]) || b.p[i] == '#')) {
      if (b.p[i] == '#')
        while (i < b.n && b.p[i] != '\n') ++i;
      else
        ++i;
    }
    if (i >= b.n || !std::isdigit(b.p[i])) return std::nullopt;
    while (i < b.n && std::isdigit(b.p[i]) && x < (1ull << 40)) x = x * 10 + (b.p[i++] - '0');
  }
  return DeclaredSize{v[0], v[1], "PNM"};
}

// JPEG: segments until a start of frame (SOF0-SOF15 but DHT, JPG and DAC), whose payload holds
// the height and width; linear in the file's size.
std::optional<DeclaredSize> jpeg(const Bytes& b) {
  std::size_t i = 2;
  while (b.has(i, 2)) {
    if (b.p[i] != 0xFF) return std::nullopt;
    const unsigned char m = b.p[i + 1];
    if (m == 0xFF) {  // a fill byte
      ++i;
      continue;
    }
    if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7)) {  // no payload
      i += 2;
      continue;
    }
    if (!b.has(i + 2, 2)) return std::nullopt;
    const std::uint32_t len = b.be16(i + 2);
    if (len < 2) return std::nullopt;
    if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
      if (!b.has(i + 4, 5)) return std::nullopt;
      return DeclaredSize{b.be16(i + 7), b.be16(i + 5), "JPEG"};
    }
    i += 2 + len;
  }
  return std::nullopt;
}

// TIFF: the first image file directory's ImageWidth (256) and ImageLength (257) tags.
std::optional<DeclaredSize> tiff(const Bytes& b, bool little) {
  const auto u16 = [&](std::size_t at) { return little ? b.le16(at) : b.be16(at); };
  const auto u32 = [&](std::size_t at) { return little ? b.le32(at) : b.be32(at); };
  if (!b.has(4, 4)) return std::nullopt;
  const std::size_t ifd = u32(4);
  if (!b.has(ifd, 2)) return std::nullopt;
  const std::uint32_t entries = u16(ifd);
  std::uint64_t w = 0, h = 0;
  for (std::uint32_t k = 0; k < entries; ++k) {
    const std::size_t e = ifd + 2 + 12 * std::size_t{k};
    if (!b.has(e, 12)) return std::nullopt;
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    const std::uint64_t value = type == 3 ? u16(e + 8) : u32(e + 8);
    if (tag == 256) w = value;
    if (tag == 257) h = value;
  }
  if (w == 0 || h == 0) return std::nullopt;
  return DeclaredSize{w, h, "TIFF"};
}

}  // namespace

std::optional<std::string> png_chunk_problem(const unsigned char* data, std::size_t size) {
  const Bytes b{data, size};
  if (!b.has(0, 8) || std::memcmp(data, "\x89PNG\r\n\x1a\n", 8) != 0) return std::nullopt;
  std::size_t at = 8;
  while (b.has(at, 8)) {
    const std::uint64_t length = b.be32(at);
    const std::string type(reinterpret_cast<const char*>(data + at + 4), 4);
    if (!b.has(at + 8, length + 4))  // the data and its CRC
      return "its PNG chunk '" + type + "' claims " + std::to_string(length) + " bytes and the file has " +
             std::to_string(size - at - 8) + " left (cut or corrupt)";
    if (type == "IEND") return std::nullopt;
    at += 12 + length;
  }
  return std::nullopt;  // cut between chunks: the decoder tells
}

std::optional<DeclaredSize> declared_image_size(const unsigned char* data, std::size_t size) {
  const Bytes b{data, size};
  if (b.has(0, 8) && std::memcmp(data, "\x89PNG\r\n\x1a\n", 8) == 0) return png(b);
  if (b.has(0, 2) && data[0] == 'B' && data[1] == 'M') return bmp(b);
  if (b.has(0, 3) && data[0] == 'P' && data[1] >= '1' && data[1] <= '6') return pnm(b);
  if (b.has(0, 3) && data[0] == 0xFF && data[1] == 0xD8) return jpeg(b);
  if (b.has(0, 4) && std::memcmp(data, "II*\0", 4) == 0) return tiff(b, true);
  if (b.has(0, 4) && std::memcmp(data, "MM\0*", 4) == 0) return tiff(b, false);
  return std::nullopt;
}

}  // namespace agarre::vision
