// Rendered images of known objects against the analytic projection of their outline (issue 7,
// "Done when": within 1 px), the depth of their top faces and the ground-truth mask.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "agarre/vision/projection.hpp"
#include "test_scene.hpp"

namespace agarre::sim::test {
namespace {

// The projection of a convex solid is the convex hull of the projections of its points.
std::vector<cv::Point2f> projected_hull(const RenderCamera& camera, const Eigen::Isometry3d& world_from_object,
                                        const std::vector<Eigen::Vector3d>& points_object) {
  const Eigen::Isometry3d camera_from_object = camera.world_from_camera.inverse(Eigen::Isometry) * world_from_object;
  std::vector<cv::Point2f> projected;
  for (const Eigen::Vector3d& p : points_object) {
    const vision::Projection pr = vision::project(camera.intrinsics, camera_from_object * p);
    REQUIRE(pr.ok());
    projected.emplace_back(static_cast<float>(pr.pixel.u_px), static_cast<float>(pr.pixel.v_px));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(projected, hull);
  return hull;
}

// The true disk (not its 64-sided mesh): top and bottom circles.
std::vector<Eigen::Vector3d> disk_points(double radius_m, double height_m) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 720; ++i) {
    const double a = 2.0 * M_PI * i / 720.0;
    for (const double z : {0.0, height_m}) points.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), z);
  }
  return points;
}

float bilinear(const cv::Mat& grey, float u, float v) {
  cv::Mat patch;
  cv::getRectSubPix(grey, cv::Size(1, 1), cv::Point2f(u, v), patch, CV_32F);
  return patch.at<float>(0, 0);
}

struct EdgeOffsets {
  double max_abs_px = 0.0;
  double mean_abs_px = 0.0;
  int samples = 0;
};

// Along the outward normal of each hull edge, where the image crosses `threshold` (the mean of
// the two grey levels: the edge of an anti-aliased image), relative to the analytic edge.
EdgeOffsets edge_offsets(const cv::Mat& grey, const std::vector<cv::Point2f>& hull, float threshold) {
  EdgeOffsets out;
  cv::Point2f centre(0, 0);
  for (const cv::Point2f& p : hull) centre += p;
  centre *= 1.0F / static_cast<float>(hull.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2f a = hull[i];
    const cv::Point2f b = hull[(i + 1) % hull.size()];
    const cv::Point2f d = b - a;
    const float length = std::hypot(d.x, d.y);
    if (length < 1e-3F) continue;
    cv::Point2f n(d.y / length, -d.x / length);
    if ((a - centre).dot(n) < 0) n = -n;  // outward
    const int steps = length > 8.0F ? static_cast<int>(length / 2.0F) : 1;
    for (int k = 0; k < steps; ++k) {
      // Away from the corners, where the outline is not a straight edge.
      const float t = steps == 1 ? 0.5F : 0.1F + 0.8F * static_cast<float>(k) / static_cast<float>(steps - 1);
      const cv::Point2f p = a + t * d;
      float previous = bilinear(grey, p.x - 3.0F * n.x, p.y - 3.0F * n.y);  // inside: bright
      float crossing = 99.0F;
      for (float s = -2.95F; s <= 3.0F; s += 0.05F) {
        const float value = bilinear(grey, p.x + s * n.x, p.y + s * n.y);
        if (previous >= threshold && value < threshold) {
          const float at = s - 0.05F + 0.05F * (previous - threshold) / (previous - value);
          if (std::abs(at) < std::abs(crossing)) crossing = at;
        }
        previous = value;
      }
      out.max_abs_px = std::max(out.max_abs_px, static_cast<double>(std::abs(crossing)));
      sum += std::abs(crossing);
      ++out.samples;
    }
  }
  out.mean_abs_px = out.samples > 0 ? sum / out.samples : 0.0;
  return out;
}

// Pixels more than `margin` inside the outline must carry the object's id, pixels more than
// `margin` outside must not.
int mask_violations(const cv::Mat& mask, const std::vector<cv::Point2f>& hull, std::uint16_t id, double margin) {
  int violations = 0;
  const cv::Rect near_outline = cv::boundingRect(hull) + cv::Point(-3, -3) + cv::Size(6, 6);
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const bool is_object = mask.at<std::uint16_t>(v, u) == id;
      if (!near_outline.contains({u, v})) {
        violations += is_object ? 1 : 0;
        continue;
      }
      const double distance = cv::pointPolygonTest(hull, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), true);
      if ((distance > margin && !is_object) || (distance < -margin && is_object)) ++violations;
    }
  }
  return violations;
}

}  // namespace

TEST_CASE("the outlines of an extruded rectangle and disk match their analytic projection within 1 px") {
  // 4x multisampling locates edges to ~0.1 px; without it a pixel is all or nothing, so the
  // 50 % crossing is off by up to half a pixel (a quarter on average).
  const int msaa = GENERATE(4, 0);
  const double mean_bound_px = msaa > 0 ? 0.2 : 0.4;
  auto renderer = make_renderer(RenderBackend::automatic, msaa);
  const KnownScene scene = add_known_scene(*renderer);
  const float threshold = static_cast<float>(255.0 * (kTableAlbedo + kObjectAlbedo) / 2.0);
  for (const bool left : {true, false}) {
    const RenderCamera camera = left ? left_camera() : right_camera();
    RenderedImage image;
    REQUIRE(renderer->render(camera, {true, true}, image).ok());
    struct Case {
      const char* name;
      const KnownObject& object;
      std::vector<Eigen::Vector3d> outline;
    };
    for (const Case& c : {Case{"box", scene.box, scene.box.vertices_mesh},
                          Case{"disk", scene.disk, disk_points(0.02, kObjectThicknessM)}}) {
      const std::vector<cv::Point2f> hull = projected_hull(camera, c.object.world_from_mesh, c.outline);
      const EdgeOffsets offsets = edge_offsets(image.grey, hull, threshold);
      INFO("msaa " << msaa << ", " << (left ? "left" : "right") << " camera, " << c.name << ": " << offsets.samples << " samples, max "
                                     << offsets.max_abs_px << " px, mean " << offsets.mean_abs_px << " px");
      CHECK(offsets.samples > 50);
      CHECK(offsets.max_abs_px < 1.0);
      // A half-pixel error in the projection would show as a mean of 0.5 px (msaa 4: 0.3 px).
      CHECK(offsets.mean_abs_px < mean_bound_px);
      CHECK(mask_violations(image.mask, hull, c.object.mask_id, 0.75) == 0);
    }
  }
}

TEST_CASE("depth is the distance along the optical axis, 0 where nothing is seen") {
  auto renderer = make_renderer();
  const KnownScene scene = add_known_scene(*renderer);
  const RenderCamera camera = left_camera();
  RenderedImage image;
  REQUIRE(renderer->render(camera, {true, false}, image).ok());
  REQUIRE(image.depth_m.type() == CV_32FC1);
  CHECK(image.mask.empty());
  const Eigen::Isometry3d camera_from_world = camera.world_from_camera.inverse(Eigen::Isometry);
  for (const KnownObject* object : {&scene.box, &scene.disk}) {
    const Eigen::Vector3d top_centre = object->world_from_mesh * Eigen::Vector3d(0, 0, kObjectThicknessM);
    const vision::Projection p = vision::project(camera.intrinsics, camera_from_world * top_centre);
    REQUIRE(p.ok());
    const float depth = image.depth_m.at<float>(static_cast<int>(std::lround(p.pixel.v_px)), static_cast<int>(std::lround(p.pixel.u_px)));
    CHECK(depth == Approx(object->centre_depth_m).margin(1e-3));
  }
  CHECK(image.depth_m.at<float>(5, 5) == Approx(kCameraHeightM).margin(1e-3));  // the table

  REQUIRE(renderer->set_visible(scene.table, false).ok());
  REQUIRE(renderer->render(camera, {true, true}, image).ok());
  CHECK(image.depth_m.at<float>(5, 5) == 0.0F);
  CHECK(image.mask.at<std::uint16_t>(5, 5) == 0);
}

TEST_CASE("the mask holds exactly the ids of the visible meshes") {
  auto renderer = make_renderer();
  const KnownScene scene = add_known_scene(*renderer);
  RenderedImage image;
  REQUIRE(renderer->render(left_camera(), {false, true}, image).ok());
  REQUIRE(image.mask.type() == CV_16UC1);
  CHECK(image.depth_m.empty());
  auto ids = [&] {
    std::set<std::uint16_t> out;
    for (auto it = image.mask.begin<std::uint16_t>(); it != image.mask.end<std::uint16_t>(); ++it) out.insert(*it);
    return out;
  };
  CHECK(ids() == std::set<std::uint16_t>{kBoxId, kDiskId, kTableId});

  REQUIRE(renderer->set_visible(scene.disk.id, false).ok());
  REQUIRE(renderer->set_mask_id(scene.box.id, 7).ok());
  REQUIRE(renderer->render(left_camera(), {false, true}, image).ok());
  CHECK(ids() == std::set<std::uint16_t>{7, kTableId});
}

}  // namespace agarre::sim::test
