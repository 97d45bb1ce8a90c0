// Port types of the vision package: the objects found in an image (thesis §4.2.4, §4.5) and
// the object selected among them (§4.2.3), with their encodings for recordings.
//
//   vision.ObjectList v1   every object of one image
//   vision.Object v1       one object (the selected one)
//
// Encoding (little-endian, ByteWriter): an object is  u8 touches_border, agarre.Rect bounding
// box, f64 area, f64 centroid u, f64 centroid v, f64 mu20, f64 mu11, f64 mu02, u32 contour
// count, then per contour  u8 internal, u32 n, n x (f64 u, f64 v), u32 r, r x i32 reference
// index. A list is  i32 width, i32 height, agarre.Rect searched region, u32 object count, then
// the objects. The principal axes are recomputed from the central moments when read.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "agarre/port_type.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::vision::detail {

// An object takes at least 69 bytes, so a count above this is a corrupt value, refused
// before anything is allocated for it.
inline constexpr std::uint32_t kMaxDecodedObjects = 1u << 20;
static_assert(sizeof(cv::Point2d) == 2 * sizeof(double), "points are decoded as packed pairs of doubles");

inline void write_object(const ObjectDescription& o, ByteWriter& w) {
  w.put<std::uint8_t>(o.touches_border ? 1 : 0);
  PortTraits<cv::Rect>::serialize(o.bounding_box, w);
  const SilhouetteMoments& m = o.moments;
  for (double x : {m.area_px2, m.centroid.x, m.centroid.y, m.mu20, m.mu11, m.mu02}) w.put<double>(x);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(o.contours.size()));
  for (const Contour& c : o.contours) {
    w.put<std::uint8_t>(c.internal ? 1 : 0);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(c.points.size()));
    for (const cv::Point2d& p : c.points) {
      w.put<double>(p.x);
      w.put<double>(p.y);
    }
    w.put<std::uint32_t>(static_cast<std::uint32_t>(c.reference_indices.size()));
    for (int r : c.reference_indices) w.put<std::int32_t>(r);
  }
}

inline void read_object(ByteReader& r, ObjectDescription& o) {
  o.touches_border = r.get<std::uint8_t>() != 0;
  PortTraits<cv::Rect>::deserialize(r, o.bounding_box);
  double v[6];
  for (double& x : v) x = r.get<double>();
  o.moments = silhouette_moments(v[0], {v[1], v[2]}, v[3], v[4], v[5]);
  const auto contours = r.get<std::uint32_t>();
  if (contours == 0) throw DecodeError("object without its external contour");
  o.contours.resize(contours);
  for (std::uint32_t k = 0; k < contours; ++k) {
    Contour& c = o.contours[k];
    c.internal = r.get<std::uint8_t>() != 0;
    // take() checks a count against the bytes left before anything is allocated for it.
    const auto n = r.get<std::uint32_t>();
    const std::uint8_t* points = r.take(std::size_t{n} * 2 * sizeof(double));
    c.points.resize(n);
    std::memcpy(c.points.data(), points, std::size_t{n} * 2 * sizeof(double));
    const auto refs = r.get<std::uint32_t>();
    const std::uint8_t* indices = r.take(std::size_t{refs} * sizeof(std::int32_t));
    c.reference_indices.resize(refs);
    std::memcpy(c.reference_indices.data(), indices, std::size_t{refs} * sizeof(std::int32_t));
    if (!has_valid_references(c)) throw DecodeError("contour with reference indices out of order or range");
  }
}

}  // namespace agarre::vision::detail

template <>
struct agarre::PortTraits<agarre::vision::ObjectDescription> {
  static constexpr std::string_view name = "vision.Object";
  static constexpr std::uint32_t version = 1;
  static void serialize(const agarre::vision::ObjectDescription& v, ByteWriter& w) { agarre::vision::detail::write_object(v, w); }
  static void deserialize(ByteReader& r, agarre::vision::ObjectDescription& v) { agarre::vision::detail::read_object(r, v); }
};

template <>
struct agarre::PortTraits<agarre::vision::ObjectList> {
  static constexpr std::string_view name = "vision.ObjectList";
  static constexpr std::uint32_t version = 1;
  static void serialize(const agarre::vision::ObjectList& v, ByteWriter& w) {
    w.put<std::int32_t>(v.image_size.width);
    w.put<std::int32_t>(v.image_size.height);
    PortTraits<cv::Rect>::serialize(v.region, w);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(v.objects.size()));
    for (const auto& o : v.objects) agarre::vision::detail::write_object(o, w);
  }
  static void deserialize(ByteReader& r, agarre::vision::ObjectList& v) {
    v.image_size.width = r.get<std::int32_t>();
    v.image_size.height = r.get<std::int32_t>();
    if (v.image_size.width < 0 || v.image_size.height < 0) throw DecodeError("object list of an image with a negative size");
    PortTraits<cv::Rect>::deserialize(r, v.region);
    const auto n = r.get<std::uint32_t>();
    if (n > agarre::vision::detail::kMaxDecodedObjects) throw DecodeError("object list of " + std::to_string(n) + " objects");
    v.objects.resize(n);
    for (auto& o : v.objects) agarre::vision::detail::read_object(r, o);
  }
};
