// Issue 7's scripted grasp over the object library: no vision, ground-truth grasp points. The
// points are the best squeezing grasp the thesis's grasp search (§5.2, algorithm 5.1) finds on
// the object's true outline, drawn at 0.25 mm per pixel; an object "fits the gripper" when the
// search finds a feasible squeezing grasp on its external contour within the opening. Every object that fits must be
// held after descend, close, lift 10 cm, hold 2 s and carry 10 cm sideways (floating gripper).
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>
#include <set>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/sim/object_body.hpp"
#include "agarre/sim/object_file.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "physics_fixture.hpp"

using namespace agarre;
using namespace agarre::sim;

namespace {

constexpr double kMetresPerPixel = 0.00025;
constexpr double kFingerWidthM = 0.02;      // the finger pads of sim/robots/agarre_arm.urdf
constexpr double kMaxGraspWidthM = 0.07;    // 10 cm opening less the script's 1.5 cm margins

struct Raster {
  cv::Mat binary;
  Eigen::Vector2d origin_px;  // pixel of the object frame's origin
  cv::Point to_px(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround(origin_px.x() + p.x() / kMetresPerPixel)),
            static_cast<int>(std::lround(origin_px.y() - p.y() / kMetresPerPixel))};
  }
  Eigen::Vector2d to_m(const cv::Point2d& px) const {
    return {(px.x - origin_px.x()) * kMetresPerPixel, -(px.y - origin_px.y()) * kMetresPerPixel};
  }
};

// The silhouette as the camera would see it from straight above (y up in the object frame is
// up in the image).
Raster rasterise(const PolygonWithHoles& shape) {
  const int size = static_cast<int>(0.18 / kMetresPerPixel);
  Raster r{cv::Mat::zeros(size, size, CV_8UC1), {size / 2.0, size / 2.0}};
  const auto ring_px = [&](const Ring& ring) {
    std::vector<cv::Point> out;
    for (const auto& p : ring) out.push_back(r.to_px(p));
    return out;
  };
  cv::fillPoly(r.binary, std::vector<std::vector<cv::Point>>{ring_px(shape.outer)}, cv::Scalar(255), cv::LINE_8);
  for (const auto& hole : shape.holes)
    cv::fillPoly(r.binary, std::vector<std::vector<cv::Point>>{ring_px(hole)}, cv::Scalar(0), cv::LINE_8);
  return r;
}

// The best squeezing candidate of the thesis's search, if any.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> thesis_grasp(const ObjectModel& model) {
  const Raster r = rasterise(model.shape);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  if (!extractor.extract(r.binary, objects).ok || objects.objects.empty()) return std::nullopt;
  grasp::SearchParams params;
  params.evaluation.gripper.finger_width_px = kFingerWidthM / kMetresPerPixel;
  params.evaluation.gripper.max_opening_px = kMaxGraspWidthM / kMetresPerPixel;
  grasp::GraspSearcher searcher(params);
  grasp::SearchResult result;
  searcher.search(objects.objects.front(), result);
  for (const auto& c : result.candidates) {
    if (c.evaluation.type != grasp::GraspType::squeezing) continue;
    // Fingers closing from outside touch only the external contour (contour 0): a contact on a
    // hole's edge would need a finger inside the hole.
    if (c.first.contour != 0 || c.second.contour != 0) continue;
    if (c.evaluation.opening_px > params.evaluation.gripper.max_opening_px) continue;
    return std::make_pair(r.to_m(c.point1), r.to_m(c.point2));
  }
  return std::nullopt;
}

// Known, explained exceptions (docs/sim.md "Object library"); the test fails when one goes away
// too, so that the list stays true.
// - gear_12: the best squeezing grasp runs between two tooth tips off the centre line; the pads
//   touch single teeth and the gear turns in the hand.
const std::set<std::string> kKnownMisses = {"gear_12"};
// - cross, t_shape: the thesis's evaluation (table 5.2) does not check that a 2 cm pad clears the
//   object's other parts; the grasp across the stem next to the bar lands a pad on the bar, which
//   the fingers press into on the way down (the object is held nonetheless).
const std::set<std::string> kKnownPadCollisions = {"cross", "t_shape"};

}  // namespace

TEST_CASE("every library object that fits the gripper is held at the thesis's grasp", "[grasp][library]") {
  const ObjectLibrary library = load_object_library(AGARRE_SIM_DIR_FOR_TESTS "/objects");
  INFO(library.errors.size() << " library errors");
  REQUIRE(library.errors.empty());
  REQUIRE(library.objects.size() >= 30);
  int fitted = 0, held = 0;
  std::string misses, unfit, deep, unexpected;
  for (const ObjectModel& model : library.objects) {
    const auto grasp = thesis_grasp(model);
    if (!grasp) {
      unfit += " " + model.name;
      continue;
    }
    ++fitted;
    auto world = test::make_world(RobotMode::floating_gripper, RobotSpec::tool_down(Eigen::Vector3d(0.5, 0.05, 0.12)));
    RigidObjectSpec spec = body_of(model);
    spec.pose = Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.05, 0.0));
    GraspTarget target;
    target.object = test::add_settled(*world, spec);
    const Eigen::Isometry3d pose = world->object_pose(target.object);
    target.point_a_world = pose * Eigen::Vector3d(grasp->first.x(), grasp->first.y(), 0.0);
    target.point_b_world = pose * Eigen::Vector3d(grasp->second.x(), grasp->second.y(), 0.0);
    ScriptedGraspParams params;
    params.fingertip_height_m = std::min(0.004, 0.4 * model.thickness_m);
    const ScriptedGraspOutcome out = run_scripted_grasp(*world, target, params);
    if ((out.max_penetration_mm >= 1.5) != (kKnownPadCollisions.count(model.name) > 0))
      deep += " " + model.name + " (" + std::to_string(out.max_penetration_mm) + " mm)";
    if (out.held != (kKnownMisses.count(model.name) == 0)) unexpected += " " + model.name;
    if (out.held) {
      ++held;
    } else {
      misses += " " + model.name + " (" + out.reason + ", slip " + std::to_string(out.slip_mm) + " mm, grasp (" +
                std::to_string(grasp->first.x()) + ", " + std::to_string(grasp->first.y()) + ") (" +
                std::to_string(grasp->second.x()) + ", " + std::to_string(grasp->second.y()) + "), penetration " +
                std::to_string(out.max_penetration_mm) + " mm, width " + std::to_string(out.closed_width_m) + ")";
    }
  }
  INFO(held << " of " << fitted << " fitting objects held; not held:" << misses << "; no squeezing grasp within the opening:" << unfit);
  INFO("penetration other than expected (deeper than 1.5 mm exactly for the known pad collisions):" << deep);
  INFO("held or not held other than expected:" << unexpected);
  CHECK(deep.empty());
  CHECK(unexpected.empty());
  CHECK(fitted >= 35);
  CHECK(held == fitted - static_cast<int>(kKnownMisses.size()));
}
