#include "agarre/grasp_trials/grasp_trial.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "agarre/sim/object_body.hpp"
#include "agarre/sim/physics_world.hpp"
#include "agarre/vision/object_extractor.hpp"

namespace agarre::grasp_trials {

namespace {

struct Raster {
  cv::Mat binary;
  Eigen::Vector2d origin_px;  // pixel of the object frame's origin
  double metres_per_pixel = 0.0;
  cv::Point to_px(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::lround(origin_px.x() + p.x() / metres_per_pixel)),
            static_cast<int>(std::lround(origin_px.y() - p.y() / metres_per_pixel))};
  }
  Eigen::Vector2d to_m(const cv::Point2d& px) const {
    return {(px.x - origin_px.x()) * metres_per_pixel, -(px.y - origin_px.y()) * metres_per_pixel};
  }
};

// The silhouette as the camera would see it from straight above, on a canvas of 18 cm (the
// library's objects and the 10 cm silhouettes fit with a margin).
Raster rasterise(const sim::PolygonWithHoles& shape, double metres_per_pixel) {
  const int size = static_cast<int>(0.18 / metres_per_pixel);
  Raster r{cv::Mat::zeros(size, size, CV_8UC1), {size / 2.0, size / 2.0}, metres_per_pixel};
  const auto ring_px = [&](const sim::Ring& ring) {
    std::vector<cv::Point> out;
    for (const auto& p : ring) out.push_back(r.to_px(p));
    return out;
  };
  cv::fillPoly(r.binary, std::vector<std::vector<cv::Point>>{ring_px(shape.outer)}, cv::Scalar(255), cv::LINE_8);
  for (const auto& hole : shape.holes)
    cv::fillPoly(r.binary, std::vector<std::vector<cv::Point>>{ring_px(hole)}, cv::Scalar(0), cv::LINE_8);
  return r;
}

}  // namespace

grasp::SearchParams search_params_at(const OutlineView& view, grasp::SearchParams base) {
  base.evaluation.gripper.finger_width_px = view.finger_width_m / view.metres_per_pixel;
  base.evaluation.gripper.max_opening_px = view.max_grasp_width_m / view.metres_per_pixel;
  return base;
}

std::optional<OutlineSearch> search_true_outline(const sim::ObjectModel& model, const OutlineView& view,
                                                 const grasp::SearchParams& base) {
  const Raster r = rasterise(model.shape, view.metres_per_pixel);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  if (!extractor.extract(r.binary, objects).ok || objects.objects.empty()) return std::nullopt;
  OutlineSearch out;
  out.object = objects.objects.front();
  out.params = search_params_at(view, base);
  grasp::GraspSearcher searcher(out.params);
  searcher.search(out.object, out.result);
  for (std::size_t i = 0; i < out.result.candidates.size(); ++i) {
    const grasp::GraspCandidate& c = out.result.candidates[i];
    if (c.evaluation.type != grasp::GraspType::squeezing) continue;
    if (c.first.contour != 0 || c.second.contour != 0) continue;
    if (c.evaluation.opening_px > out.params.evaluation.gripper.max_opening_px) continue;
    out.candidates.push_back({static_cast<int>(i), r.to_m(c.point1), r.to_m(c.point2), c.evaluation});
  }
  return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> perturbed_points(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                                                              const TrialPerturbation& perturbation) {
  const Eigen::Vector2d mid = 0.5 * (p1 + p2);
  const Eigen::Rotation2Dd turn(perturbation.yaw_error_rad);
  Eigen::Vector2d a = mid + turn * (p1 - mid);
  Eigen::Vector2d b = mid + turn * (p2 - mid);
  const Eigen::Vector2d line = b - a;
  if (line.norm() > 0.0) {
    const Eigen::Vector2d across = Eigen::Vector2d(-line.y(), line.x()).normalized();
    a += perturbation.lateral_offset_m * across;
    b += perturbation.lateral_offset_m * across;
  }
  return {a, b};
}

std::optional<sim::ScriptedGraspOutcome> run_grasp_trial(const sim::ObjectModel& model, const Eigen::Vector2d& point1_m,
                                                         const Eigen::Vector2d& point2_m,
                                                         const TrialPerturbation& perturbation, const TrialSetup& setup,
                                                         std::string* error) {
  auto world = sim::PhysicsWorld::create(sim::PhysicsSettings{}, error);
  if (!world) return std::nullopt;
  sim::RobotSpec robot;
  robot.urdf_path = setup.urdf_path;
  robot.mode = sim::RobotMode::floating_gripper;
  robot.initial_tcp_pose =
      sim::RobotSpec::tool_down(Eigen::Vector3d(setup.object_xy_m.x(), setup.object_xy_m.y(), setup.start_tcp_height_m));
  if (!world->load_robot(robot, error)) return std::nullopt;

  sim::RigidObjectSpec spec = sim::body_of(model);
  spec.friction = perturbation.friction;
  spec.pose = Eigen::Isometry3d(Eigen::Translation3d(setup.object_xy_m.x(), setup.object_xy_m.y(), 0.0));
  sim::GraspTarget target;
  target.object = world->add_object(spec, error);
  if (target.object < 0) return std::nullopt;
  world->step(setup.settle_s);

  const auto [a, b] = perturbed_points(point1_m, point2_m, perturbation);
  const Eigen::Isometry3d pose = world->object_pose(target.object);
  target.point_a_world = pose * Eigen::Vector3d(a.x(), a.y(), 0.0);
  target.point_b_world = pose * Eigen::Vector3d(b.x(), b.y(), 0.0);
  sim::ScriptedGraspParams script = setup.script;
  script.fingertip_height_m = std::min(0.004, 0.4 * model.thickness_m);
  return sim::run_scripted_grasp(*world, target, script);
}

}  // namespace agarre::grasp_trials
