// Image port type: an OpenCV matrix plus the camera it came from.
// Producers should write into the slot's matrix with copyTo/create of the same size and
// type, so that the buffer is reused and steady-state cycles allocate nothing.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "agarre/port_type.hpp"

namespace agarre {

struct Image {
  cv::Mat pixels;       // CV_8UC1 (grey) or CV_8UC3 (BGR) in the thesis's set-up
  std::string camera;   // frame name, e.g. "left" or "right"
};

}  // namespace agarre

template <>
struct agarre::PortTraits<agarre::Image> {
  static constexpr std::string_view name = "agarre.Image";
  static constexpr std::uint32_t version = 1;
  static void copy(const agarre::Image& from, agarre::Image& to) {
    from.pixels.copyTo(to.pixels);  // reuses to.pixels when size and type match
    to.camera = from.camera;
  }
  static void serialize(const agarre::Image& v, ByteWriter& w) {
    const cv::Mat m = v.pixels.isContinuous() ? v.pixels : v.pixels.clone();
    w.put<std::int32_t>(m.rows);
    w.put<std::int32_t>(m.cols);
    w.put<std::int32_t>(m.type());
    w.put_string(v.camera);
    w.put_bytes(m.data, m.total() * m.elemSize());
  }
  static void deserialize(ByteReader& r, agarre::Image& v) {
    const auto rows = r.get<std::int32_t>();
    const auto cols = r.get<std::int32_t>();
    const auto type = r.get<std::int32_t>();
    v.camera = r.get_string();
    if (rows < 0 || cols < 0 || rows > 1 << 15 || cols > 1 << 15 || CV_MAT_DEPTH(type) > CV_16F)
      throw DecodeError("image header out of range");
    v.pixels.create(rows, cols, type);
    const auto n = v.pixels.total() * v.pixels.elemSize();
    std::memcpy(v.pixels.data, r.take(n), n);
  }
};
