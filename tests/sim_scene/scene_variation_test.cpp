// Random scene variation: deterministic for a seed, different across seeds, within its ranges,
// distractors apart from each other and on the table.
#include <catch2/catch.hpp>

#include "agarre/sim/scene_variation.hpp"

using namespace agarre::sim;

namespace {

Scene varied_base() {
  Scene s;
  SceneObject target;
  target.file = "target.xml";
  target.xy_m = {0.45, 0.0};
  s.objects.push_back(target);
  s.variation.position_m = 0.03;
  s.variation.yaw_rad = 1.0;
  s.variation.distractors_min = 2;
  s.variation.distractors_max = 4;
  s.variation.distractor_files = {"a.xml", "b.xml"};
  s.variation.light_intensity = {-0.3, 0.3};
  s.variation.light_tilt_rad = {0.0, 0.4};
  s.variation.noise_sigma = {0.0, 2.0};
  s.variation.friction_scale = {0.5, 1.5};
  return s;
}

double radius(const std::filesystem::path& file) { return file == "a.xml" ? 0.04 : 0.06; }

}  // namespace

TEST_CASE("the same seed gives the same varied scene; another seed another one") {
  const Scene base = varied_base();
  const auto a = vary_scene(base, 7, radius);
  const auto b = vary_scene(base, 7, radius);
  const auto c = vary_scene(base, 8, radius);
  REQUIRE(a.scene.objects.size() == b.scene.objects.size());
  for (std::size_t i = 0; i < a.scene.objects.size(); ++i) {
    CHECK(a.scene.objects[i].xy_m == b.scene.objects[i].xy_m);
    CHECK(a.scene.objects[i].yaw_rad == b.scene.objects[i].yaw_rad);
  }
  CHECK(a.scene.light.intensity == b.scene.light.intensity);
  CHECK(a.scene.objects[0].xy_m != c.scene.objects[0].xy_m);
  CHECK_FALSE(a.scene.variation.any());
}

TEST_CASE("varied values stay within their ranges and distractors keep apart") {
  const Scene base = varied_base();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const auto v = vary_scene(base, seed, radius);
    const Scene& s = v.scene;
    CHECK((s.objects[0].xy_m - base.objects[0].xy_m).norm() <= 0.03 + 1e-12);
    CHECK(std::abs(s.objects[0].yaw_rad) <= 1.0);
    CHECK(s.light.intensity >= base.light.intensity - 0.3 - 1e-12);
    CHECK(s.light.intensity <= base.light.intensity + 0.3 + 1e-12);
    CHECK(std::acos(std::clamp(s.light.direction.dot(base.light.direction.normalized()), -1.0, 1.0)) <= 0.4 + 1e-9);
    CHECK(s.friction_scale >= 0.5);
    CHECK(s.friction_scale < 1.5);
    const auto n = s.objects.size() - 1;
    CHECK(n + v.notes.size() >= 2);
    CHECK(n <= 4);
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      for (std::size_t j = i + 1; j < s.objects.size(); ++j) {
        const double gap = (s.objects[i].xy_m - s.objects[j].xy_m).norm() - radius(s.objects[i].file) -
                           radius(s.objects[j].file);
        CHECK(gap >= base.variation.distractor_clearance_m - 1e-12);
      }
  }
}

TEST_CASE("a scene without variation comes back unchanged") {
  Scene s;
  SceneObject o;
  o.file = "x.xml";
  o.xy_m = {0.3, 0.1};
  s.objects.push_back(o);
  const auto v = vary_scene(s, 99, radius);
  CHECK(v.scene.objects.size() == 1);
  CHECK(v.scene.objects[0].xy_m == o.xy_m);
  CHECK(v.scene.light.intensity == s.light.intensity);
}

TEST_CASE("the portable generator is uniform enough and reproducible") {
  SceneRandom a(5), b(5);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = a.uniform();
    CHECK(u == b.uniform());
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  CHECK(sum / 10000 == Approx(0.5).margin(0.02));
}
