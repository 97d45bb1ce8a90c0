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
  // Active sensing (thesis §7.3): the window of the image that is current and meant to be
  // processed, in pixels of `pixels`. Empty (the default) means the whole image. A sensor
  // sets it from the region of interest it was asked for; consumers process only this part.
  cv::Rect roi;

  // The window to process: roi clipped to the image, or the whole image when roi is empty.
  cv::Rect region() const {
    const cv::Rect all(0, 0, pixels.cols, pixels.rows);
    return roi.empty() ? all : (roi & all);
  }
};

}  // namespace agarre

// A rectangle of pixels (a region of interest, a bounding box): x, y of the top-left pixel,
// width, height.
template <>
struct agarre::PortTraits<cv::Rect> {
  static constexpr std::string_view name = "agarre.Rect";
  static constexpr std::uint32_t version = 1;
  static void serialize(const cv::Rect& v, ByteWriter& w) {
    w.put<std::int32_t>(v.x);
    w.put<std::int32_t>(v.y);
    w.put<std::int32_t>(v.width);
    w.put<std::int32_t>(v.height);
  }
  static void deserialize(ByteReader& r, cv::Rect& v) {
    v.x = r.get<std::int32_t>();
    v.y = r.get<std::int32_t>();
    v.width = r.get<std::int32_t>();
    v.height = r.get<std::int32_t>();
    if (v.width < 0 || v.height < 0) throw DecodeError("rectangle with a negative size");
  }
};

// A point in image space (u, v) in pixels, e.g. the centroid of the object seen last cycle.
template <>
struct agarre::PortTraits<cv::Point2d> {
  static constexpr std::string_view name = "agarre.Point2d";
  static constexpr std::uint32_t version = 1;
  static void serialize(const cv::Point2d& v, ByteWriter& w) {
    w.put<double>(v.x);
    w.put<double>(v.y);
  }
  static void deserialize(ByteReader& r, cv::Point2d& v) {
    v.x = r.get<double>();
    v.y = r.get<double>();
  }
};

template <>
struct agarre::PortTraits<agarre::Image> {
  static constexpr std::string_view name = "agarre.Image";
  static constexpr std::uint32_t version = 2;  // 2: the region of interest
  static void copy(const agarre::Image& from, agarre::Image& to) {
    from.pixels.copyTo(to.pixels);  // reuses to.pixels when size and type match
    to.camera = from.camera;
    to.roi = from.roi;
  }
  static void serialize(const agarre::Image& v, ByteWriter& w) {
    const cv::Mat m = v.pixels.isContinuous() ? v.pixels : v.pixels.clone();
    w.put<std::int32_t>(m.rows);
    w.put<std::int32_t>(m.cols);
    w.put<std::int32_t>(m.type());
    w.put_string(v.camera);
    agarre::PortTraits<cv::Rect>::serialize(v.roi, w);
    w.put_bytes(m.data, m.total() * m.elemSize());
  }
  static void deserialize(ByteReader& r, agarre::Image& v) {
    const auto rows = r.get<std::int32_t>();
    const auto cols = r.get<std::int32_t>();
    const auto type = r.get<std::int32_t>();
    v.camera = r.get_string();
    agarre::PortTraits<cv::Rect>::deserialize(r, v.roi);
    if (rows < 0 || cols < 0 || rows > 1 << 15 || cols > 1 << 15 || CV_MAT_DEPTH(type) > CV_16F)
      throw DecodeError("image header out of range");
    v.pixels.create(rows, cols, type);
    const auto n = v.pixels.total() * v.pixels.elemSize();
    std::memcpy(v.pixels.data, r.take(n), n);
  }
};
