// Grasp translation (thesis §5.3.1, §5.3.2, §5.3.3) against ground truth: the grasp found on one view
// carried by each method to another view, compared with the grasp points mapped by the true
// transform. Errors in px; the bounds are about twice the errors measured (docs/tracking.md).
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/homography_translator.hpp"
#include "agarre/tracking/moments_translator.hpp"
#include "scenes.hpp"

namespace agarre::tracking::test {

namespace {

std::string last_failure;  // the reason of the last failed translation, for the report

// Translates the grasp found on view `from` of the mask to view `to`; the error against the
// grasp points mapped by to * from^-1. -1 when the translation fails.
double translation_error(GraspTranslator& translator, const cv::Mat& mask, const cv::Matx33d& from,
                         const cv::Matx33d& to, double noise_sigma, int seed) {
  const vision::ObjectDescription a = view(mask, from, noise_sigma, seed);
  const vision::ObjectDescription b = view(mask, to, noise_sigma, seed + 1);
  const grasp::GraspDescription grasp = best_grasp(a);
  const TranslationResult result = translator.translate(grasp, b);
  if (!result.ok()) {
    last_failure = result.reason;
    return -1.0;
  }
  const cv::Matx33d truth = to * from.inv();
  return point_error({result.grasp->point1(), result.grasp->point2()},
                     {apply(truth, grasp.point1()), apply(truth, grasp.point2())});
}

struct Motion {
  const char* name;
  cv::Matx33d to;
};

std::vector<Motion> similarities() {
  return {{"turn 20 deg", similarity(20, 1.0, {10, -5})},
          {"turn -35 deg, scale 1.3", similarity(-35, 1.3, {-20, 10})},
          {"turn 120 deg, scale 0.8", similarity(120, 0.8, {30, 20})},
          {"turn 200 deg", similarity(200, 1.0, {0, 0})}};
}

double worst_error(GraspTranslator& translator, const cv::Mat& mask, const std::vector<Motion>& motions,
                   const cv::Matx33d& from, double noise) {
  double worst = 0.0;
  int seed = 10;
  for (const Motion& motion : motions) {
    const double e = translation_error(translator, mask, from, motion.to, noise, seed += 2);
    INFO(translator.name() << ", " << motion.name << ": error " << e << " px");
    if (e < 0.0) FAIL_CHECK(translator.name() << ", " << motion.name << ": " << last_failure);
    worst = std::max(worst, e < 0.0 ? 1e9 : e);
  }
  return worst;
}

}  // namespace

TEST_CASE("the three methods translate a grasp under similarities, with contour noise", "[translation]") {
  MomentsTranslator moments;
  HomographyTranslator homography;
  BSplineTranslator bspline;
  const cv::Mat mask = plate_mask();
  const cv::Matx33d from = similarity(0, 1.0, {});
  // The plate is too symmetric for its skewness to orient Imin: the moments translation takes
  // the axis's sign by continuity, which holds for turns below 90 deg.
  const std::vector<Motion> all = similarities();
  const std::vector<Motion> small_turns(all.begin(), all.begin() + 2);
  for (double noise : {0.0, 25.0}) {
    const double e_moments = worst_error(moments, mask, small_turns, from, noise);
    const double e_homography = worst_error(homography, mask, similarities(), from, noise);
    const double e_bspline = worst_error(bspline, mask, similarities(), from, noise);
    std::printf("plate, similarities, noise %.0f: worst error moments (turns < 90 deg) %.2f px, homography %.2f px, "
                "bspline %.2f px\n", noise, e_moments, e_homography, e_bspline);
    CHECK(e_moments < 3.0);
    CHECK(e_homography < 3.0);
    CHECK(e_bspline < 3.0);
  }
}

TEST_CASE("the moments translation by continuity fails beyond a 90 deg turn, and says how it chose", "[translation]") {
  const cv::Mat mask = plate_mask();
  const vision::ObjectDescription a = view(mask, similarity(0, 1.0, {}));
  const grasp::GraspDescription grasp = best_grasp(a);
  MomentsTranslator moments;
  const cv::Matx33d turned = similarity(120, 1.0, {});
  const TranslationResult result = moments.translate(grasp, view(mask, turned));
  REQUIRE(result.ok());
  CHECK_THAT(result.note, Catch::Contains("continuity"));
  CHECK(point_error({result.grasp->point1(), result.grasp->point2()},
                    {apply(turned, grasp.point1()), apply(turned, grasp.point2())}) > 30.0);
}

TEST_CASE("on MPEG-7 shapes the three translations hold under similarities", "[translation][mpeg7]") {
  // Shapes skewed along Imin for the moments; shapes with four or more corners for the homography
  // (apple-1 and Heart-1, smooth, give too_few_corners; apple-1 is isotropic: axes_undefined);
  // any shape for the B-spline, smooth ones included.
  MomentsTranslator moments;
  HomographyTranslator homography;
  BSplineTranslator bspline;
  const auto check = [](GraspTranslator& translator, const char* name, double bound) {
    const cv::Mat mask = mpeg7_mask(name);
    INFO("MPEG-7 folder (data/mpeg7-dev): " << AGARRE_MPEG7_DIR << ", shape " << name);
    REQUIRE(!mask.empty());
    const double e = worst_error(translator, mask, similarities(), similarity(0, 1.0, {}), 25.0);
    std::printf("%s, similarities, noise 25: worst error %s %.2f px\n", name, std::string(translator.name()).c_str(), e);
    CHECK(e < bound);
  };
  for (const char* name : {"hammer-1", "Bone-1", "spoon-1"}) check(moments, name, 3.0);
  for (const char* name : {"hammer-1", "Glas-1", "bird-1"}) check(homography, name, 6.0);
  for (const char* name : {"hammer-1", "Heart-1", "apple-1", "bird-1", "Glas-1"}) check(bspline, name, 4.0);
}

TEST_CASE("under perspective tilt the homography holds and the 4-d.o.f. translations do not", "[translation]") {
  MomentsTranslator moments;
  HomographyTranslator homography;
  BSplineTranslationParams tolerant;
  tolerant.max_rms_residual_px = 50.0;  // to measure its error instead of refusing the fit
  BSplineTranslator bspline(tolerant);
  const cv::Mat mask = plate_mask();
  const cv::Matx33d from = plane_view(0, 0, 0.5);
  const std::vector<Motion> tilts{{"tilt 40 deg about x", plane_view(40, 0, 0.5)},
                                  {"tilt 35 deg about y", plane_view(0, 35, 0.55)},
                                  {"tilt 30 deg about x and y", plane_view(30, 30, 0.5)}};
  const double e_moments = worst_error(moments, mask, tilts, from, 25.0);
  const double e_homography = worst_error(homography, mask, tilts, from, 25.0);
  const double e_bspline = worst_error(bspline, mask, tilts, from, 25.0);
  std::printf("plate, tilted plane, noise 25: worst error moments %.2f px, homography %.2f px, bspline %.2f px\n",
              e_moments, e_homography, e_bspline);
  CHECK(e_homography < 8.0);
  CHECK(e_moments > 2.0 * e_homography);
  CHECK(e_bspline > 1.5 * e_homography);
}

TEST_CASE("the B-spline translation refuses a view in perspective it cannot fit, with a sentence", "[translation]") {
  const cv::Mat mask = plate_mask();
  const vision::ObjectDescription a = view(mask, plane_view(0, 0, 0.5));
  BSplineTranslationParams strict;
  strict.max_rms_residual_px = 0.5;
  BSplineTranslator bspline(strict);
  const TranslationResult result = bspline.translate(best_grasp(a), view(mask, plane_view(45, 0, 0.5)));
  CHECK(result.status == TranslationStatus::spline_failed);
  CHECK_THAT(result.reason, Catch::Contains("max_rms_residual_px"));
}

TEST_CASE("the B-spline translation refuses a spline that does not describe the old contour", "[translation]") {
  // The spline is set up to 1 px; asking for less than the contour's own resolution makes the
  // set-up fall short, and grasp points carried on such a spline would be off by as much.
  const cv::Mat mask = plate_mask();
  const vision::ObjectDescription a = view(mask, similarity(0, 1.0, {}), 25.0, 16);
  BSplineTranslationParams strict;
  strict.max_setup_error_px = 0.05;
  BSplineTranslator bspline(strict);
  const TranslationResult result = bspline.translate(best_grasp(a), view(mask, similarity(20, 1.0, {}), 25.0, 17));
  CHECK(result.status == TranslationStatus::spline_failed);
  CHECK_THAT(result.reason, Catch::Contains("max_setup_error_px"));
}

TEST_CASE("the B-spline translation handles a disk, which has no corners and no axes", "[translation]") {
  cv::Mat disk = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::circle(disk, cv::Point(320, 240), 80, 255, cv::FILLED);
  const vision::ObjectDescription object = describe(disk);
  const grasp::GraspDescription grasp = best_grasp(object);
  const cv::Matx33d moved = similarity(0, 1.2, {40, -25});
  BSplineTranslator bspline;
  const TranslationResult result = bspline.translate(grasp, view(disk, moved, 25.0, 3));
  REQUIRE(result.ok());
  // A disk's rotation is unobservable: only the points' distance to the truth along the circle
  // is arbitrary, their distance to the centre is not; the grasp stays a diameter.
  const cv::Point2d centre = apply(moved, {320, 240});
  for (const cv::Point2d p : {result.grasp->point1(), result.grasp->point2()})
    CHECK(std::abs(cv::norm(p - centre) - 96.0) < 2.5);
  CHECK(cv::norm(result.grasp->point1() - result.grasp->point2()) > 185.0);
}

TEST_CASE("the moments translation refuses nearly isotropic objects with a sentence", "[translation]") {
  cv::Mat square = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::rectangle(square, cv::Rect(270, 190, 100, 100), 255, cv::FILLED);
  const vision::ObjectDescription object = describe(square);
  const grasp::GraspDescription grasp = best_grasp(object);
  MomentsTranslator moments;
  const TranslationResult result = moments.translate(grasp, object);
  CHECK(result.status == TranslationStatus::axes_undefined);
  CHECK_THAT(result.reason, Catch::Contains("min_anisotropy"));
  // The homography has the square's four corners and handles it.
  HomographyTranslator homography;
  const vision::ObjectDescription turned = view(square, similarity(10, 1.0, {5, 5}));
  const TranslationResult by_homography = homography.translate(grasp, turned);
  REQUIRE(by_homography.ok());
  const cv::Matx33d truth = similarity(10, 1.0, {5, 5});
  CHECK(point_error({by_homography.grasp->point1(), by_homography.grasp->point2()},
                    {apply(truth, grasp.point1()), apply(truth, grasp.point2())}) < 3.0);
}

TEST_CASE("the homography translation says why when a contour has no corners", "[translation]") {
  cv::Mat disk = cv::Mat::zeros(480, 640, CV_8UC1);
  cv::circle(disk, cv::Point(320, 240), 80, 255, cv::FILLED);
  const vision::ObjectDescription object = describe(disk);
  HomographyTranslator homography;
  const TranslationResult result = homography.translate(best_grasp(object), object);
  CHECK(result.status == TranslationStatus::too_few_corners);
  CHECK_THAT(result.reason, Catch::Contains("curvature peaks"));
}

TEST_CASE("translator parameters out of range are refused naming the parameter", "[translation]") {
  HomographyTranslationParams h;
  h.corner_count = 3;
  CHECK_THROWS_WITH(HomographyTranslator(h), Catch::Contains("corner_count"));
  MomentsTranslationParams m;
  m.min_anisotropy = 1.5;
  CHECK_THROWS_WITH(MomentsTranslator(m), Catch::Contains("min_anisotropy"));
  BSplineTranslationParams b;
  b.registration.samples = 2;
  CHECK_THROWS_WITH(BSplineTranslator(b), Catch::Contains("samples"));
  b = {};
  b.setup.accuracy_px = -1.0;
  CHECK_THROWS_WITH(BSplineTranslator(b), Catch::Contains("accuracy"));
}

namespace {

struct SequenceErrors {
  double worst_px = 0.0;
  int failures = 0;         // translations refused (the grasp is then searched again, as the tracker does)
  int tracked_splines = 0;  // translations whose old spline was carried, not set up
  bool searched = false;    // a grasp was found on the first view
};

// A grasp tracked along a short sequence (each frame turned 2 deg, scaled 3 %, shifted 3 px:
// an approach), each frame's grasp translated from the last one's, against the true points.
SequenceErrors sequence_errors(const cv::Mat& mask, const BSplineTranslationParams& params) {
  BSplineTranslator translator(params);
  SequenceErrors out;
  const auto search = [](const vision::ObjectDescription& object) -> std::optional<grasp::GraspDescription> {
    grasp::GraspSearcher searcher(search_params());
    grasp::SearchResult found;
    if (searcher.search(object, found) != grasp::SearchStatus::ok) return std::nullopt;
    return *found.best;
  };
  cv::Matx33d reference_pose = similarity(0, 1.0, {});
  const auto first = search(view(mask, reference_pose, 25.0, 1));
  if (!first) return out;  // no grasp on this view (device4-1 at this scale): nothing to track
  out.searched = true;
  grasp::GraspDescription reference = *first, grasp = *first;
  for (int frame = 1; frame <= 8; ++frame) {
    const cv::Matx33d pose = similarity(2.0 * frame, std::pow(1.03, frame), {3.0 * frame, -2.0 * frame});
    const vision::ObjectDescription next = view(mask, pose, 25.0, 1 + frame);
    const TranslationResult result = translator.translate(grasp, next);
    if (!result.ok()) {
      ++out.failures;
      const auto again = search(next);
      if (!again) break;  // nothing to track from here
      grasp = reference = *again;
      reference_pose = pose;
      continue;
    }
    const cv::Matx33d truth = pose * reference_pose.inv();
    out.worst_px = std::max(out.worst_px, point_error({result.grasp->point1(), result.grasp->point2()},
                                                      {apply(truth, reference.point1()), apply(truth, reference.point2())}));
    out.tracked_splines += result.note.find("tracked on the old object") != std::string::npos;
    grasp = *result.grasp;
  }
  return out;
}

}  // namespace

TEST_CASE("tracking the spline from frame to frame keeps the translation as accurate as a set-up on every frame",
          "[translation][mpeg7]") {
  // The object library's MPEG-7 silhouettes (sim/objects/silhouettes) and two complex outlines.
  const std::vector<std::string> shapes{"Bone-1",  "Heart-1", "apple-1",        "cellular_phone-1", "cup-7",
                                        "device2-1", "device4-1", "fork-1",      "hammer-2",         "jar-1",
                                        "personal_car-1", "spoon-1", "tree-1",   "turtle-1",         "octopus-1",
                                        "beetle-1"};
  BSplineTranslationParams set_up_always;
  set_up_always.reuse_max_error_px = 0.0;
  int tracked = 0, compared = 0;
  double reused_sum = 0.0, fresh_sum = 0.0;
  for (const std::string& name : shapes) {
    const cv::Mat mask = mpeg7_mask(name);
    INFO("shape " << name << " (MPEG-7 folder " << AGARRE_MPEG7_DIR << ")");
    REQUIRE(!mask.empty());
    const SequenceErrors reused = sequence_errors(mask, {});
    const SequenceErrors fresh = sequence_errors(mask, set_up_always);
    if (!reused.searched) continue;
    std::printf("%s, 8-frame sequence: worst error %.2f px, %d refused, with the spline tracked (%d of 8 carried); "
                "%.2f px, %d refused, with a set-up on every frame\n",
                name.c_str(), reused.worst_px, reused.failures, reused.tracked_splines, fresh.worst_px, fresh.failures);
    CHECK(fresh.tracked_splines == 0);
    CHECK(reused.failures <= fresh.failures);
    CHECK(reused.worst_px <= fresh.worst_px + 1.5);  // within the contour noise on any one shape
    reused_sum += reused.worst_px, fresh_sum += fresh.worst_px, ++compared;
    tracked += reused.tracked_splines;
  }
  std::printf("mean worst error: %.2f px tracked, %.2f px set up on every frame\n", reused_sum / compared,
              fresh_sum / compared);
  CHECK(reused_sum <= fresh_sum + 0.25 * compared);  // and no worse on average
  CHECK(tracked >= 4 * compared);                    // mostly tracked: the set-up is the exception
}

}  // namespace agarre::tracking::test
