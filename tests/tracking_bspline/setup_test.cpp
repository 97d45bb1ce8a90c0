// The automatic set-up of §4.4.2 on contours produced from reference splines (the §4.4.4
// benchmark) and on MPEG-7 silhouettes, for several desired accuracies.
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "agarre/tracking/bspline_setup.hpp"
#include "shapes.hpp"

namespace agarre::tracking {
namespace {

struct Reference {
  std::string name;
  ClosedBSpline spline;
};

std::vector<Reference> references() {
  return {
      {"3 lobes, 12 control points", test::lobed_spline({200, 200}, 110, 3, 0.3, 12)},
      {"5 lobes, 20 control points", test::lobed_spline({200, 200}, 120, 5, 0.35, 20)},
      {"disk, 8 control points", test::lobed_spline({200, 200}, 100, 1, 0.0, 8)},
      {"L, 12 control points", test::l_spline({200, 200}, 120)},
  };
}

vision::Contour contour_of(const ClosedBSpline& spline) {
  return test::describe(test::render(spline, {400, 400}, 255, 0)).external();
}

const std::vector<std::string> real_shapes{"apple-1", "Heart-1", "hammer-1", "device0-1",
                                           "bird-1",  "camel-1", "fork-1"};

SetupResult fit(const vision::Contour& contour, double accuracy_px, int max_iterations = 10) {
  SetupParams params;
  params.accuracy_px = accuracy_px;
  params.max_iterations = max_iterations;
  return set_up_bspline(contour, params);
}

void check(const SetupResult& result, const vision::Contour& contour, double accuracy_px) {
  REQUIRE(result.ok);
  CHECK(result.accuracy_reached);
  CHECK(result.accuracy_px <= accuracy_px);
  CHECK(result.normal_error_px <= accuracy_px);
  // The reported accuracy is what an independent measurement finds.
  CHECK(max_distance_to_spline(contour.points, result.spline, 32) == Approx(result.accuracy_px).margin(0.1));
  CHECK(result.spline.control_point_count() == static_cast<int>(result.knots.size()));
  CHECK(result.iterations <= 10);
}

}  // namespace

TEST_CASE("set-up reaches the desired accuracy on contours of reference splines", "[setup]") {
  for (const Reference& reference : references()) {
    const vision::Contour contour = contour_of(reference.spline);
    for (double accuracy_px : {1.5, 2.0, 3.0, 5.0}) {
      INFO(reference.name << ", desired accuracy " << accuracy_px << " px");
      const SetupResult result = fit(contour, accuracy_px);
      check(result, contour, accuracy_px);
      // A good initialisation needs few control points more than the reference has.
      CHECK(result.spline.control_point_count() <= 2 * reference.spline.control_point_count() + 4);
    }
  }
}

TEST_CASE("set-up reaches the desired accuracy on MPEG-7 silhouettes", "[setup][mpeg7]") {
  for (const std::string& name : real_shapes) {
    const vision::Contour contour = test::mpeg7(name).external();
    for (double accuracy_px : {2.0, 3.0, 5.0}) {
      INFO(name << " (" << contour.point_count() << " points), desired accuracy " << accuracy_px << " px");
      check(fit(contour, accuracy_px, 10), contour, accuracy_px);
    }
  }
}

TEST_CASE("set-up fits a plate whose corner tangents meet far outside an edge", "[setup]") {
  // A contour from the synthetic stereo sequence: the chords across the two corners of its lower
  // edge meet 40 px below it; taken as a control point, that intersection made a span the
  // refinement could not repair (each split was deleted by the failure cases) and the set-up
  // ended 28 px off. Such intersections are now refused (Fitter::tangent_intersection).
  std::ifstream file(std::string(AGARRE_TRACKING_TEST_DATA) + "/stereo_plate_contour.txt");
  REQUIRE(file);
  vision::Contour contour;
  std::string line;
  while (std::getline(file, line)) {
    double u = 0.0, v = 0.0;
    if (!line.empty() && line[0] != '#' && std::istringstream(line) >> u >> v) contour.points.emplace_back(u, v);
  }
  REQUIRE(contour.point_count() == 421);
  for (double accuracy_px : {1.0, 2.0, 3.0}) {
    INFO("desired accuracy " << accuracy_px << " px");
    check(fit(contour, accuracy_px), contour, accuracy_px);
  }
  // And a plate drawn at several angles.
  for (const double angle_deg : {0.0, 5.0, 33.0}) {
    cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(20));
    cv::Point2f corners[4];
    cv::RotatedRect(cv::Point2f(400, 260), cv::Size2f(80, 130), static_cast<float>(angle_deg)).points(corners);
    cv::fillConvexPoly(grey, std::vector<cv::Point>(corners, corners + 4), cv::Scalar(220), cv::LINE_AA);
    const vision::Contour drawn = test::describe(grey).external();
    INFO("plate turned " << angle_deg << " deg");
    const SetupResult result = fit(drawn, 1.0);
    check(result, drawn, 1.0);
    CHECK(result.spline.control_point_count() <= 32);  // 8 to 27 measured
  }
}

TEST_CASE("a lower desired accuracy needs no more control points", "[setup]") {
  const vision::Contour contour = test::mpeg7("camel-1").external();
  int previous = std::numeric_limits<int>::max();
  for (double accuracy_px : {1.5, 3.0, 6.0, 12.0}) {
    const SetupResult result = fit(contour, accuracy_px);
    INFO("desired accuracy " << accuracy_px << " px: " << result.spline.control_point_count() << " control points");
    REQUIRE(result.accuracy_reached);
    CHECK(result.spline.control_point_count() <= previous);
    previous = result.spline.control_point_count();
  }
}

TEST_CASE("without refinement the set-up reports the initial spline", "[setup]") {
  const vision::Contour contour = contour_of(references()[0].spline);
  const SetupResult result = fit(contour, 0.5, 0);
  REQUIRE(result.ok);
  CHECK(result.iterations == 0);
  CHECK(result.spline.control_point_count() == result.initial_control_points);
  CHECK(!result.accuracy_reached);
  CHECK(result.accuracy_px > 0.5);
}

TEST_CASE("set-up refuses invalid parameters and short contours with a sentence", "[setup]") {
  const vision::Contour contour = contour_of(references()[0].spline);
  SetupParams params;
  params.accuracy_px = 0.0;
  SetupResult result = set_up_bspline(contour, params);
  CHECK(!result.ok);
  CHECK_THAT(result.reason, Catch::Contains("accuracy_px must be > 0"));
  params = {};
  params.characteristic.k_fraction = 0.5;
  CHECK_THAT(set_up_bspline(contour, params).reason, Catch::Contains("k_fraction must be in (0, 0.25)"));

  vision::Contour tiny;
  tiny.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  result = set_up_bspline(tiny);
  CHECK(!result.ok);
  CHECK_THAT(result.reason, Catch::Contains("the contour has 4 points"));
}

// Prints the tables of docs/bspline.md (thesis tables 4.6 and 4.7); not a check, so hidden:
// run with  agarre_tracking_bspline_tests "[.table]" -s
TEST_CASE("benchmark tables 4.6 and 4.7", "[.table]") {
  std::printf(
      "\n| Reference contour | Contour points | Reference control points | Initial control points | Control points | "
      "Achieved accuracy (px) | Normal error (px) | Iterations | Deleted |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Reference& reference : references()) {
    const vision::Contour contour = contour_of(reference.spline);
    const SetupResult r = fit(contour, 3.0);
    std::printf("| %s | %d | %d | %d | %d | %.2f | %.2f | %d | %d |\n", reference.name.c_str(), contour.point_count(),
                reference.spline.control_point_count(), r.initial_control_points, r.spline.control_point_count(),
                r.accuracy_px, r.normal_error_px, r.iterations, r.deleted_control_points);
  }
  std::printf(
      "\n| Contour | Contour points | Desired accuracy (px) | Iterations | Achieved accuracy (px) | Normal error (px) "
      "| Control points | Initial | Deleted |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, vision::Contour>> contours;
  for (const Reference& reference : references()) contours.emplace_back(reference.name, contour_of(reference.spline));
  for (const std::string& name : real_shapes) contours.emplace_back(name, test::mpeg7(name).external());
  for (const auto& [name, contour] : contours)
    for (double accuracy_px : {1.0, 2.0, 3.0, 5.0, 7.0}) {
      const SetupResult r = fit(contour, accuracy_px);
      std::printf("| %s | %d | %.0f | %d | %.2f | %.2f | %d | %d | %d |%s\n", name.c_str(), contour.point_count(),
                  accuracy_px, r.iterations, r.accuracy_px, r.normal_error_px, r.spline.control_point_count(),
                  r.initial_control_points, r.deleted_control_points, r.accuracy_reached ? "" : " not reached");
    }
}

}  // namespace agarre::tracking

namespace agarre::tracking {

TEST_CASE("the refinement from a carried spline reaches the accuracy with few more control points", "[setup][refine]") {
  // A lobed shape seen 8 % larger (the camera approaching): its spline, scaled onto the larger
  // contour as the registration would, no longer fits everywhere at 1 px; refined, it does, with
  // about as many control points as a set-up on the larger contour.
  const vision::Contour before = contour_of(test::lobed_spline({200, 200}, 100, 5, 0.35, 20));
  const vision::Contour after = contour_of(test::lobed_spline({200, 200}, 108, 5, 0.35, 20));
  const SetupResult first = fit(before, 1.0);
  REQUIRE(first.ok);
  REQUIRE(first.accuracy_reached);
  ClosedBSpline carried = first.spline;
  const double scale = 1.08;
  carried.transform(cv::Matx22d(scale, 0, 0, scale), cv::Point2d(200, 200) * (1.0 - scale));
  SetupParams params;
  params.accuracy_px = 1.0;
  const SetupResult refined = refine_bspline(after, carried, params);
  REQUIRE(refined.ok);
  CHECK(refined.accuracy_reached);
  CHECK(max_distance_to_spline(after.points, refined.spline, 32) == Approx(refined.accuracy_px).margin(0.1));
  CHECK(refined.initial_control_points <= first.spline.control_point_count());
  const SetupResult fresh = fit(after, 1.0);
  CHECK(refined.spline.control_point_count() <= fresh.spline.control_point_count() + 8);
}

TEST_CASE("the local repair refines only the spans the contour moved away from", "[setup][refine]") {
  // A bump grows on one lobe: the spans far from it keep their control points, and the spline
  // fits the new contour at the desired accuracy again.
  const ClosedBSpline shape = test::lobed_spline({200, 200}, 108, 5, 0.35, 20);
  const SetupResult first = fit(contour_of(shape), 1.0);
  REQUIRE(first.accuracy_reached);
  cv::Mat image = test::render(shape, {400, 400}, 255, 0);
  const cv::Point2d bump = shape.point(0.0);
  cv::circle(image, cv::Point(bump), 6, 255, cv::FILLED);
  const vision::Contour after = test::describe(image).external();
  std::vector<double> distances;
  REQUIRE(distances_to_spline(after.points, first.spline, distances) > 3.0);
  SetupParams params;
  params.accuracy_px = 1.0;
  const SetupResult repaired = repair_bspline(after, first.spline, distances, 1.0, params);
  REQUIRE(repaired.ok);
  CHECK(repaired.accuracy_reached);
  CHECK(max_distance_to_spline(after.points, repaired.spline, 32) <= repaired.accuracy_px + 0.1);
  const std::vector<cv::Point2d>& kept = repaired.spline.control_points();
  int far = 0, unchanged = 0;
  for (const cv::Point2d& p : first.spline.control_points()) {
    if (cv::norm(p - bump) < 60.0) continue;
    ++far;
    unchanged += std::find(kept.begin(), kept.end(), p) != kept.end();
  }
  CHECK(far > 10);
  CHECK(unchanged == far);
}

TEST_CASE("the refinement drops the few knots of a carried spline that fall out of order", "[setup][refine]") {
  const vision::Contour contour = contour_of(test::lobed_spline({200, 200}, 110, 3, 0.3, 12));
  const SetupResult set_up = fit(contour, 1.0);
  REQUIRE(set_up.ok);
  std::vector<cv::Point2d> swapped = set_up.spline.control_points();
  REQUIRE(swapped.size() > 20);
  std::swap(swapped[5], swapped[7]);
  SetupParams params;
  params.accuracy_px = 1.0;
  const SetupResult refined = refine_bspline(contour, ClosedBSpline(swapped), params);
  REQUIRE(refined.ok);
  CHECK(refined.initial_control_points < static_cast<int>(swapped.size()));  // the swapped knot dropped
  CHECK(refined.accuracy_reached);
}

TEST_CASE("the refinement refuses a spline that runs the other way round the contour", "[setup][refine]") {
  const vision::Contour contour = contour_of(test::lobed_spline({200, 200}, 110, 3, 0.3, 12));
  const SetupResult set_up = fit(contour, 1.0);
  REQUIRE(set_up.ok);
  std::vector<cv::Point2d> reversed(set_up.spline.control_points().rbegin(), set_up.spline.control_points().rend());
  const SetupResult refined = refine_bspline(contour, ClosedBSpline(reversed));
  CHECK_FALSE(refined.ok);
  CHECK_THAT(refined.reason, Catch::Contains("in order"));
}

}  // namespace agarre::tracking
