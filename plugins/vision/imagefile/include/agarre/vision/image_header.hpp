// The pixel size an image file declares, read from its header alone (PNG, JPEG, BMP, PGM/PPM/
// PBM, TIFF): what a decoder would allocate, known before decoding. OpenCV 4.6 has no public
// header-only read (its decoders are internal), so the few bytes each format needs are read here.
#pragma once

#include <cstdint>
#include <cstddef>
#include <optional>
#include <string>

namespace agarre::vision {

struct DeclaredSize {
  std::uint64_t width = 0, height = 0;
  std::string format;  // "PNG", "JPEG", ...
};

// The size, or nothing when the format is not one of these or the header is cut or malformed.
// Reads within [data, data + size) only.
std::optional<DeclaredSize> declared_image_size(const unsigned char* data, std::size_t size);

// For a PNG: a chunk whose length runs past the end of the bytes, or nothing. libpng allocates
// and clears a chunk's declared length before reading it (a 1 KB file whose tEXt chunk claims
// 1 GB took 21 s and 1 GB; found by tests/fuzz/image_file_fuzz.cpp).
std::optional<std::string> png_chunk_problem(const unsigned char* data, std::size_t size);

}  // namespace agarre::vision
