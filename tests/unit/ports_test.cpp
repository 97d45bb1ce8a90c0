// Ports and slots: values read in place, absence, stamps, delays, type identity.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "agarre/component.hpp"
#include "agarre/types/image.hpp"
#include "test_support.hpp"

using namespace agarre;

namespace {
struct Version2 {
  double x;
};
}  // namespace
template <>
struct agarre::PortTraits<Version2> {
  static constexpr std::string_view name = "double";  // same name as double, other version
  static constexpr std::uint32_t version = 2;
};

TEST_CASE("an input reads the connected output's value in place", "[ports]") {
  Stamp clock{7, 0.28};
  Output<double> out("out", "", &clock);
  Input<double> in("in", "", Presence::required);
  in.bind(out.slot(), 0);
  CHECK_FALSE(in.present());
  CHECK(in.get() == nullptr);
  out.set(3.5);
  REQUIRE(in.present());
  CHECK(in.get() == &out.last());  // same object: no copy
  CHECK(in.value() == 3.5);
  CHECK(in.stamp() == Stamp{7, 0.28});
  out.clear();
  CHECK_FALSE(in.present());
  CHECK_THROWS_WITH(in.value(), "input 'in' has no value this cycle");
}

TEST_CASE("write_at stamps a sensor's own acquisition time", "[ports]") {
  Stamp clock{3, 1.0};
  Output<double> out("out", "", &clock);
  out.write_at(0.95) = 1.0;
  CHECK(out.slot()->stamp() == Stamp{3, 0.95});
}

TEST_CASE("a delayed input sees the value of N cycles before", "[ports]") {
  Stamp clock{0, 0.0};
  Output<double> out("out", "", &clock);
  Input<double> in("in", "", Presence::required);
  in.bind(out.slot(), 2);
  CHECK(in.delay() == 2);
  std::vector<double> seen;
  for (int cycle = 0; cycle < 5; ++cycle) {
    clock.cycle = static_cast<std::uint64_t>(cycle);
    out.set(cycle * 10.0);
    seen.push_back(in.present() ? in.value() : -1.0);
    in.latch();
  }
  CHECK(seen == std::vector<double>{-1, -1, 0, 10, 20});
}

TEST_CASE("a delayed image is a deep copy, not an alias of the producer's buffer", "[ports]") {
  Stamp clock{0, 0.0};
  Output<Image> out("image", "", &clock);
  Input<Image> in("image", "", Presence::required);
  in.bind(out.slot(), 1);
  out.write().pixels = cv::Mat(4, 4, CV_8UC1, cv::Scalar(10));
  in.latch();
  cv::Mat& producer = out.write().pixels;
  producer.setTo(99);  // the producer overwrites its buffer the next cycle
  REQUIRE(in.present());
  CHECK(in.value().pixels.at<std::uint8_t>(0, 0) == 10);
  CHECK(in.value().pixels.data != producer.data);
}

TEST_CASE("type tags compare name, version and size", "[ports]") {
  CHECK(type_tag<double>() == type_tag<double>());
  CHECK_FALSE(type_tag<double>() == type_tag<Version2>());
  CHECK(type_tag<double>().str() == "double v1 (8 bytes)");
  CHECK(type_tag<Version2>().str() == "double v2 (8 bytes)");
  CHECK(type_tag<Image>().name == "agarre.Image");
}

TEST_CASE("built-in types serialize and deserialize to the same value", "[ports]") {
  TypedSlot<std::vector<double>> a;
  a.value = {1.5, -2.0, 3.25};
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  a.serialize(w);
  TypedSlot<std::vector<double>> b;
  ByteReader r(bytes.data(), bytes.size());
  b.deserialize(r);
  CHECK(b.value == a.value);

  TypedSlot<Image> img;
  img.value.pixels = cv::Mat(3, 5, CV_8UC3, cv::Scalar(1, 2, 3));
  img.value.camera = "left";
  bytes.clear();
  ByteWriter w2(bytes);
  img.serialize(w2);
  TypedSlot<Image> img2;
  ByteReader r2(bytes.data(), bytes.size());
  img2.deserialize(r2);
  CHECK(img2.value.camera == "left");
  CHECK(img2.value.pixels.size() == cv::Size(5, 3));
  CHECK(cv::norm(img2.value.pixels, img.value.pixels, cv::NORM_INF) == 0);
}

TEST_CASE("truncated bytes raise DecodeError instead of reading past the end", "[ports]") {
  std::vector<std::uint8_t> bytes{1, 0, 0};
  TypedSlot<double> s;
  ByteReader r(bytes.data(), bytes.size());
  CHECK_THROWS_AS(s.deserialize(r), DecodeError);
  CHECK_FALSE(s.present());
}

TEST_CASE("a dynamic output uses the slot its consumer made", "[ports]") {
  Stamp clock{1, 0.5};
  DynamicOutput out("out", "", &clock);
  CHECK(out.is_dynamic());
  CHECK(out.slot() == nullptr);
  out.declare_type("double", 1, 8);
  CHECK(out.declared_type() == type_tag<double>());
  Input<double> in("in", "", Presence::required);
  out.adopt_slot(in.make_slot());
  in.bind(out.slot(), 0);
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  w.put<double>(4.25);
  ByteReader r(bytes.data(), bytes.size());
  REQUIRE(out.write_encoded(r, Stamp{1, 0.4}));
  CHECK(in.value() == 4.25);
  CHECK(in.stamp() == Stamp{1, 0.4});
}

TEST_CASE("the plugin tutorial's sample output names the image type as it is now", "[ports][docs]") {
  std::ifstream in(agarre::test::source_dir() + "/docs/writing-a-plugin.md");
  const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE_FALSE(doc.empty());
  CHECK(doc.find("image : " + type_tag<Image>().str()) != std::string::npos);
}
