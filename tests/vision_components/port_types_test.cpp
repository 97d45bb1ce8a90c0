// The vision port types travel into recordings: a value decodes to what was encoded, and a
// truncated or corrupt encoding is refused with DecodeError before anything large is allocated.
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/port_types.hpp"

namespace {
using namespace agarre;
using namespace agarre::vision;

template <class T>
std::vector<std::uint8_t> encode(const T& value) {
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  PortTraits<T>::serialize(value, w);
  return bytes;
}

template <class T>
T decode(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes.data(), bytes.size());
  T value;
  PortTraits<T>::deserialize(r, value);
  return value;
}

// Two objects, one with a hole, on a dark background.
ObjectList two_objects() {
  cv::Mat binary(120, 160, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, cv::Rect(10, 10, 60, 50), cv::Scalar(255), cv::FILLED);
  cv::rectangle(binary, cv::Rect(30, 25, 15, 12), cv::Scalar(0), cv::FILLED);
  cv::circle(binary, cv::Point(120, 80), 20, cv::Scalar(255), cv::FILLED);
  ObjectExtractor extractor;
  ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(objects.objects.size() == 2);
  return objects;
}

}  // namespace

TEST_CASE("an object list decodes to the list that was encoded", "[ports]") {
  const ObjectList list = two_objects();
  const ObjectList back = decode<ObjectList>(encode(list));
  CHECK(back.image_size == list.image_size);
  CHECK(back.region == list.region);
  REQUIRE(back.objects.size() == list.objects.size());
  for (std::size_t i = 0; i < list.objects.size(); ++i) {
    const ObjectDescription& a = list.objects[i];
    const ObjectDescription& b = back.objects[i];
    CHECK(b.touches_border == a.touches_border);
    CHECK(b.bounding_box == a.bounding_box);
    CHECK(b.moments.area_px2 == a.moments.area_px2);
    CHECK(b.moments.centroid == a.moments.centroid);
    CHECK(b.moments.min_inertia_angle_rad == a.moments.min_inertia_angle_rad);
    REQUIRE(b.contours.size() == a.contours.size());
    for (std::size_t k = 0; k < a.contours.size(); ++k) {
      CHECK(b.contours[k].internal == a.contours[k].internal);
      CHECK(b.contours[k].points == a.contours[k].points);
      CHECK(b.contours[k].reference_indices == a.contours[k].reference_indices);
    }
  }
}

TEST_CASE("a selected object decodes to the object that was encoded", "[ports]") {
  const ObjectDescription object = two_objects().objects[0];
  const ObjectDescription back = decode<ObjectDescription>(encode(object));
  CHECK(back.holes().size() == 1);
  CHECK(back.external().points == object.external().points);
  CHECK(back.moments.mu11 == object.moments.mu11);
}

TEST_CASE("an image keeps its region of interest through a recording", "[ports]") {
  Image image{cv::Mat(4, 6, CV_8UC1, cv::Scalar(7)), "left", cv::Rect(1, 2, 3, 2)};
  const Image back = decode<Image>(encode(image));
  CHECK(back.roi == image.roi);
  CHECK(back.camera == "left");
  CHECK(cv::countNonZero(back.pixels != image.pixels) == 0);
  CHECK(back.region() == cv::Rect(1, 2, 3, 2));
  CHECK(Image{cv::Mat(4, 6, CV_8UC1), "", cv::Rect(4, 3, 10, 10)}.region() == cv::Rect(4, 3, 2, 1));
  CHECK(Image{cv::Mat(4, 6, CV_8UC1), "", {}}.region() == cv::Rect(0, 0, 6, 4));
}

TEST_CASE("a truncated or corrupt object list is refused, not half-read", "[ports][bad input]") {
  const std::vector<std::uint8_t> bytes = encode(two_objects());
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, std::size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
    const std::vector<std::uint8_t> part(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut));
    CHECK_THROWS_AS(decode<ObjectList>(part), DecodeError);
  }
  // A point count of 2^32 - 1 must fail on the bytes left, not allocate 64 GB.
  std::vector<std::uint8_t> huge = bytes;
  const std::size_t first_point_count = 2 * 4 + 16 + 4 + 1 + 16 + 6 * 8 + 4 + 1;  // list and object headers
  for (std::size_t i = 0; i < 4; ++i) huge[first_point_count + i] = 0xff;
  CHECK_THROWS_AS(decode<ObjectList>(huge), DecodeError);
}
