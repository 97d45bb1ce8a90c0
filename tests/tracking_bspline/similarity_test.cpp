// The similarity transform and its robust fit to normal displacements.
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "agarre/tracking/similarity.hpp"

namespace agarre::tracking {

namespace {

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Measurements of `motion` at points on a circle, along their radial and tilted normals.
std::vector<NormalMeasurement> measure(const Similarity& motion, int count) {
  std::vector<NormalMeasurement> ms;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * CV_PI * i / count;
    const cv::Point2d p(300 + 80 * std::cos(a), 200 + 50 * std::sin(a));
    const double tilt = a + 0.3 * std::sin(3 * a);
    const cv::Point2d n(std::cos(tilt), std::sin(tilt));
    ms.push_back({p, n, n.dot(motion.apply(p) - p)});
  }
  return ms;
}

}  // namespace

TEST_CASE("composition and application of similarities", "[similarity]") {
  const Similarity a = Similarity::about({10, 20}, 1.5, 0.3, {2, 3});
  const Similarity b{0.8, -1.1, {5, -7}};
  const cv::Point2d p(13, -4);
  CHECK(distance(b.after(a).apply(p), b.apply(a.apply(p))) < 1e-12);
  CHECK(distance(a.apply({10, 20}), {12, 23}) < 1e-12);  // the centre only shifts
}

TEST_CASE("the fit recovers an exact similarity from normal displacements", "[similarity]") {
  const Similarity motion = Similarity::about({300, 200}, 1.04, 0.05, {3.5, -2.0});
  std::vector<char> inlier;
  const SimilarityFit fit = fit_similarity(measure(motion, 60), {}, inlier);
  REQUIRE(fit.ok);
  CHECK(fit.inliers == 60);
  // The linearisation is exact for a similarity.
  CHECK(fit.motion.scale == Approx(1.04).epsilon(1e-9));
  CHECK(fit.motion.angle_rad == Approx(0.05).epsilon(1e-9));
  CHECK(distance(fit.motion.translation, motion.translation) < 1e-7);
  CHECK(fit.rms_residual_px < 1e-9);
}

TEST_CASE("the fit rejects gross outliers", "[similarity]") {
  const Similarity motion = Similarity::about({300, 200}, 0.97, -0.08, {-4.0, 6.0});
  std::vector<NormalMeasurement> ms = measure(motion, 80);
  cv::RNG rng(7);
  for (NormalMeasurement& m : ms) m.displacement_px += rng.gaussian(0.3);
  for (int i = 0; i < 80; i += 5) ms[i].displacement_px += (i % 2 ? 9.0 : -11.0);  // 20 % clutter edges
  std::vector<char> inlier;
  const SimilarityFit fit = fit_similarity(ms, {}, inlier);
  REQUIRE(fit.ok);
  for (int i = 0; i < 80; i += 5) CHECK(!inlier[i]);
  CHECK(fit.inliers >= 60);
  CHECK(fit.motion.scale == Approx(0.97).epsilon(2e-3));
  // Mostly radial normals observe the rotation weakly: its error is several times the scale's.
  CHECK(fit.motion.angle_rad == Approx(-0.08).margin(1e-2));
  CHECK(distance(fit.motion.apply({300, 200}), motion.apply({300, 200})) < 0.3);
}

TEST_CASE("the fit needs four measurements", "[similarity]") {
  std::vector<char> inlier;
  const std::vector<NormalMeasurement> three(3, NormalMeasurement{{0, 0}, {1, 0}, 1.0});
  CHECK(!fit_similarity(three, {}, inlier).ok);
}

}  // namespace agarre::tracking
