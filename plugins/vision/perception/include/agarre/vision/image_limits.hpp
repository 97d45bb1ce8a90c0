// The largest image the perception accepts, shared by binarizers and extractors.
#pragma once

#include <cstdint>

namespace agarre::vision {

// 2^26 pixels (8192 x 8192): far beyond any camera of the stereo head, and it bounds the
// working buffers (a few bytes per pixel) to a few hundred megabytes. Larger images are
// refused with a status rather than risking an out-of-memory abort mid-cycle.
inline constexpr std::int64_t default_max_pixels = std::int64_t{1} << 26;

}  // namespace agarre::vision
