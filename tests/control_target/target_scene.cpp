#include "target_scene.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "agarre/vision/projection.hpp"
#include "control_scene.hpp"

namespace agarre::control::testing {

const vision::StereoHead& sim_head() {
  static const vision::StereoHead head = sim_calibration().head;
  return head;
}

namespace {

vision::Pixel pixel(const Eigen::Vector3d& in_left, vision::CameraSide side) {
  const vision::Projection p = vision::project(sim_head().camera(side), sim_head().transfer(in_left, vision::CameraSide::left, side));
  if (!p.has_pixel()) throw std::logic_error("test scene point behind a camera");
  return p.pixel;
}

}  // namespace

LandmarkImage landmark_image(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, ImageBorder border) {
  return {{pixel(p1, vision::CameraSide::left), pixel(p2, vision::CameraSide::left)},
          {pixel(p1, vision::CameraSide::right), pixel(p2, vision::CameraSide::right)},
          border};
}

LandmarkImage scene_landmark() { return landmark_image({0.01, 0.06, 0.2}, {0.05, 0.06, 0.2}); }

Eigen::Vector3d PlanarObject::in_left(const Eigen::Vector2d& p) const {
  const double a = angle_deg * std::numbers::pi / 180.0;
  return origin_left_m + Eigen::Vector3d(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(), 0.0);
}

PlanarObject rectangle(double x_min, double x_max, double y_min, double y_max) {
  PlanarObject o;
  o.outline = {{x_min, y_min}, {x_max, y_min}, {x_max, y_max}, {x_min, y_max}};
  return o;
}

PlanarObject scene_object() { return rectangle(-0.02, 0.03, -0.01, 0.04); }

std::unique_ptr<ObjectViews> observe(const PlanarObject& object) {
  auto views = std::make_unique<ObjectViews>();
  const std::size_t n = object.outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = object.outline[i];
    const Eigen::Vector2d& b = object.outline[(i + 1) % n];
    const int steps = 60;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector3d p = object.in_left(a + (b - a) * (static_cast<double>(k) / steps));
      const vision::Pixel l = pixel(p, vision::CameraSide::left);
      const vision::Pixel r = pixel(p, vision::CameraSide::right);
      views->left_contour.emplace_back(l.u_px, l.v_px);
      views->right_contour.emplace_back(r.u_px, r.v_px);
    }
  }
  const Eigen::Vector3d g1 = object.in_left(object.g1);
  const Eigen::Vector3d g2 = object.in_left(object.g2);
  views->view.g1 = {pixel(g1, vision::CameraSide::left), pixel(g1, vision::CameraSide::right)};
  views->view.g2 = {pixel(g2, vision::CameraSide::left), pixel(g2, vision::CameraSide::right)};
  views->view.left_contour = views->left_contour;
  views->view.right_contour = views->right_contour;
  return views;
}

std::vector<Eigen::Vector3d> template_corners(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d bottom_left{0.01, 0.06, 0.2};
  const Eigen::Vector3d along{std::cos(a), std::sin(a), 0.0};
  const Eigen::Vector3d up{std::sin(a), -std::cos(a), 0.0};
  return {bottom_left, bottom_left + 0.04 * along, bottom_left + 0.04 * along + 0.03 * up, bottom_left + 0.03 * up};
}

cv::Mat render_template(const std::vector<Eigen::Vector3d>& polygon_left_m, vision::CameraSide side) {
  const vision::StereoHead& head = sim_head();
  cv::Mat image(head.camera(side).height_px, head.camera(side).width_px, CV_8UC1, cv::Scalar(210));
  std::vector<cv::Point2f> vertices;
  for (const Eigen::Vector3d& p : polygon_left_m) {
    const vision::Projection q = vision::project(head.camera(side), head.transfer(p, vision::CameraSide::left, side));
    vertices.emplace_back(static_cast<float>(q.pixel.u_px), static_cast<float>(q.pixel.v_px));
  }
  const cv::Rect box = cv::boundingRect(vertices) & cv::Rect(0, 0, image.cols, image.rows);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u)
      if (cv::pointPolygonTest(vertices, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), false) > 0)
        image.at<std::uint8_t>(v, u) = 40;
  return image;
}

}  // namespace agarre::control::testing
