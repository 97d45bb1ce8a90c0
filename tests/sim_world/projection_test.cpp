// Rendered images of a known object against the analytic projection of its outline (issue 7,
// "Done when": within 1 px). An 80 x 40 mm block lies under the stereo head with both cameras'
// nadirs inside its footprint, so no side wall is seen and the silhouette on each image is the
// projection of the top outline: SimWorld::project() of the four top corners. Every pixel of the
// true mask and of the thresholded grey image more than 1 px from that polygon's boundary must
// be on the right side of it; pixels where the fingers hide the block are left out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "world_fixture.hpp"

namespace agarre::sim::test {
namespace {

using vision::CameraSide;

// `msaa`: the stereo head's multisampling.
std::string scene_xml(int msaa) {
  return R"(<?xml version="1.0"?>
<scene version="1" name="projection test" seed="3">
  <physics time_step_s="0.004" solver_iterations="50"/>
  <table grey="0.3" texture="none"/>
  <light direction="0 0 1" intensity="0.6" ambient="0.3"/>
  <robot mode="floating" start_tcp_m="0.45 0 0.2"/>
  <gripper start_opening_m="0.09"/>
  <stereo_head noise_sigma="0" depth="true" msaa=")" +
         std::to_string(msaa) + R"("/>
  <object file=")" + object_file("rectangle_80x40") + R"(" x_m="0.45" y_m="0.05" yaw_rad="0.1" grey="0.9"/>
</scene>)";
}

struct Polygon {
  std::vector<Eigen::Vector2d> corners;  // pixels, in order around the polygon

  bool contains(const Eigen::Vector2d& p) const {  // even-odd rule
    bool in = false;
    for (std::size_t i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
      const auto &a = corners[i], &b = corners[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
        in = !in;
    }
    return in;
  }
  double distance_to_boundary(const Eigen::Vector2d& p) const {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
      const Eigen::Vector2d ab = corners[i] - corners[j];
      const double t = std::clamp((p - corners[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (corners[j] + t * ab - p).norm());
    }
    return d;
  }
};

// The top outline of object 0 projected on one image.
Polygon projected_top_outline(const SimWorld& world, CameraSide side) {
  const SimObjectInfo& info = world.object_info(0);
  const Eigen::Isometry3d pose = world.object_pose(0);
  Polygon out;
  for (const Eigen::Vector2d& v : info.outline) {
    const auto px = world.project(pose * Eigen::Vector3d(v.x(), v.y(), info.thickness_m), side);
    REQUIRE(px);
    out.corners.emplace_back(px->u_px, px->v_px);
  }
  return out;
}

struct Disagreement {
  int far_from_edge = 0;  // pixels more than 1 px from the boundary on the wrong side
  int near_edge = 0;      // within 1 px: allowed
  double worst_px = 0.0;  // distance to the boundary of the worst wrong pixel
};

// Compares `inside(u, v)` with the polygon over the image, leaving out pixels near occluders
// (`visible` false within 1 px).
template <typename Inside>
Disagreement compare(const Polygon& polygon, const cv::Mat& visible, Inside inside) {
  Disagreement d;
  for (int v = 0; v < visible.rows; ++v)
    for (int u = 0; u < visible.cols; ++u) {
      if (!visible.at<std::uint8_t>(v, u)) continue;
      const Eigen::Vector2d p(u, v);
      if (inside(u, v) == polygon.contains(p)) continue;
      const double dist = polygon.distance_to_boundary(p);
      d.worst_px = std::max(d.worst_px, dist);
      (dist > 1.0 ? d.far_from_edge : d.near_edge)++;
    }
  return d;
}

}  // namespace

TEST_CASE("the rendered block lies where its outline projects, within 1 px", "[projection]") {
  const int msaa = GENERATE(4, 0);  // anti-aliased, and the cheaper images without
  INFO("msaa " << msaa);
  auto world = build_world(scene_from_text(scene_xml(msaa)), 3);
  REQUIRE(world->can_render());
  world->advance(0.2);  // let the block settle on the table

  // The precondition of the analytic silhouette: both nadirs inside the block's footprint.
  const Eigen::Isometry3d block = world->object_pose(0);
  for (CameraSide side : {CameraSide::left, CameraSide::right}) {
    const Eigen::Vector3d nadir = block.inverse() * world->camera_pose(side).translation();
    CHECK(std::abs(nadir.x()) < 0.038);
    CHECK(std::abs(nadir.y()) < 0.018);
  }

  StereoFrame frame;
  REQUIRE(world->render_stereo(0, true, frame).empty());
  for (CameraSide side : {CameraSide::left, CameraSide::right}) {
    INFO("camera " << vision::to_string(side));
    const bool left = side == CameraSide::left;
    const cv::Mat& grey = left ? frame.left : frame.right;
    const cv::Mat& mask = left ? frame.left_mask : frame.right_mask;
    const cv::Mat& depth = left ? frame.left_depth : frame.right_depth;
    REQUIRE(grey.size() == cv::Size(640, 480));
    REQUIRE(mask.size() == grey.size());
    REQUIRE(depth.size() == grey.size());

    const Polygon polygon = projected_top_outline(*world, side);
    // The fingers hang between the cameras and the block: nearer than the block's top.
    const double top_depth =
        (world->camera_pose(side).inverse() * (block * Eigen::Vector3d(0, 0, world->object_info(0).thickness_m))).z();
    cv::Mat occluder = (depth > 0.0f) & (depth < static_cast<float>(top_depth - 0.005));
    cv::Mat visible;
    cv::dilate(occluder, visible, cv::Mat::ones(3, 3, CV_8U));
    visible = visible == 0;
    const int seen = cv::countNonZero(mask & visible);
    INFO("block pixels seen: " << seen);
    REQUIRE(seen > 5000);  // the block (~190 x 95 px) is mostly in view

    const Disagreement by_mask = compare(polygon, visible, [&](int u, int v) { return mask.at<std::uint8_t>(v, u) == 255; });
    INFO("mask: " << by_mask.far_from_edge << " pixels off by more than 1 px (worst " << by_mask.worst_px << " px), "
                  << by_mask.near_edge << " within 1 px");
    CHECK(by_mask.far_from_edge == 0);

    // The anti-aliased grey image, thresholded halfway between the table and the block's top
    // (the medians of the visible pixels more than 3 px outside and inside the outline).
    std::vector<std::uint8_t> outside, inside;
    for (int v = 0; v < grey.rows; v += 2)
      for (int u = 0; u < grey.cols; u += 2) {
        const Eigen::Vector2d p(u, v);
        if (!visible.at<std::uint8_t>(v, u) || polygon.distance_to_boundary(p) < 3.0) continue;
        (polygon.contains(p) ? inside : outside).push_back(grey.at<std::uint8_t>(v, u));
      }
    REQUIRE(inside.size() > 100);
    REQUIRE(outside.size() > 100);
    const auto median = [](std::vector<std::uint8_t> g) {
      std::nth_element(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(g.size() / 2), g.end());
      return static_cast<double>(g[g.size() / 2]);
    };
    const double table_grey = median(outside), block_grey = median(inside);
    INFO("table grey " << table_grey << ", block grey " << block_grey);
    REQUIRE(block_grey - table_grey > 60);
    const double threshold = (table_grey + block_grey) / 2;
    const Disagreement by_grey =
        compare(polygon, visible, [&](int u, int v) { return grey.at<std::uint8_t>(v, u) > threshold; });
    INFO("grey: " << by_grey.far_from_edge << " pixels off by more than 1 px (worst " << by_grey.worst_px << " px), "
                  << by_grey.near_edge << " within 1 px");
    CHECK(by_grey.far_from_edge == 0);
    // Multisampled edges put the threshold within half a pixel; without, a pixel is the block's
    // when its centre is inside (the rasterisation rule), so the same bound holds.
    CHECK(by_grey.worst_px < 0.5);
  }
}

TEST_CASE("a point's true projection moves with the stereo head as the calibration says", "[projection]") {
  auto world = build_world(scene_from_text(scene_xml(4)), 3, /*render=*/false);
  // A point on the left camera's optical axis, 0.25 m in front, projects on its principal point;
  // on the right image it is shifted by f * baseline / Z = 666.67 * 0.06 / 0.25 = 160 px to the left.
  const Eigen::Isometry3d left = world->camera_pose(CameraSide::left);
  const Eigen::Vector3d point = left * Eigen::Vector3d(0, 0, 0.25);
  const auto l = world->project(point, CameraSide::left);
  const auto r = world->project(point, CameraSide::right);
  REQUIRE(l);
  REQUIRE(r);
  CHECK(l->u_px == Approx(319.5).margin(1e-9));
  CHECK(l->v_px == Approx(239.5).margin(1e-9));
  CHECK(r->u_px == Approx(319.5 - 0.004 / 6e-6 * 0.06 / 0.25).margin(1e-6));
  CHECK(r->v_px == Approx(239.5).margin(1e-9));
  // Behind the camera: no pixel.
  CHECK_FALSE(world->project(left * Eigen::Vector3d(0, 0, -0.1), CameraSide::left));
}

}  // namespace agarre::sim::test
