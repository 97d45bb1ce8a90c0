// One target-generator step (thesis §6.4, algorithms 6.2-6.4) on a grasp whose object contours
// have about 600 points per image: a new grasp (the target computed: reconstruction, grasp-
// aligned box, models, projection, feasibility) and a tracked one (the target held).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "agarre/control/target_generator.hpp"
#include "agarre/vision/projection.hpp"
#include "control_scene.hpp"

namespace {

using namespace agarre;
using namespace agarre::control;

struct Scene {
  vision::StereoHead head;
  LandmarkImage landmark;
  std::vector<cv::Point2d> left_contour;
  std::vector<cv::Point2d> right_contour;
  GraspView view;
};

vision::Pixel project_to(const vision::StereoHead& head, const Eigen::Vector3d& in_left, vision::CameraSide side) {
  return vision::project(head.camera(side), head.transfer(in_left, vision::CameraSide::left, side)).pixel;
}

// A 5 cm x 5 cm plate with a rounded side, 30 cm away and turned by 30 degrees, grasped across;
// the landmark 4 cm long, 20 cm away, near the bottom of the images.
const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    out.head = testing::sim_calibration().head;
    const Eigen::Vector3d l1{0.01, 0.06, 0.2};
    const Eigen::Vector3d l2{0.05, 0.06, 0.2};
    out.landmark = {{project_to(out.head, l1, vision::CameraSide::left), project_to(out.head, l2, vision::CameraSide::left)},
                    {project_to(out.head, l1, vision::CameraSide::right), project_to(out.head, l2, vision::CameraSide::right)},
                    ImageBorder::bottom};
    const double a = 0.5236;
    auto on_object = [&](double x, double y) {
      return Eigen::Vector3d(0.02 + std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y, 0.3);
    };
    for (int k = 0; k < 600; ++k) {
      const double t = 2.0 * 3.14159265358979 * k / 600.0;
      const double r = 0.025 * (1.0 + 0.15 * std::cos(3 * t));
      const Eigen::Vector3d p = on_object(r * std::cos(t), r * std::sin(t));
      const vision::Pixel pl = project_to(out.head, p, vision::CameraSide::left);
      const vision::Pixel pr = project_to(out.head, p, vision::CameraSide::right);
      out.left_contour.emplace_back(pl.u_px, pl.v_px);
      out.right_contour.emplace_back(pr.u_px, pr.v_px);
    }
    const Eigen::Vector3d g1 = on_object(-0.0145, 0.0);
    const Eigen::Vector3d g2 = on_object(0.0145, 0.0);
    out.view.g1 = {project_to(out.head, g1, vision::CameraSide::left), project_to(out.head, g1, vision::CameraSide::right)};
    out.view.g2 = {project_to(out.head, g2, vision::CameraSide::left), project_to(out.head, g2, vision::CameraSide::right)};
    out.view.left_contour = out.left_contour;
    out.view.right_contour = out.right_contour;
    return out;
  }();
  return s;
}

void BM_TargetGeneratorStep(benchmark::State& state) {
  const Scene& s = scene();
  TargetGenerator generator(s.head, s.landmark);
  const GraspTrackingStatus status = state.range(0) ? GraspTrackingStatus::new_grasp : GraspTrackingStatus::tracked;
  generator.step({s.view, GraspTrackingStatus::new_grasp});
  for (auto _ : state) {
    const TargetGeneratorOutput& out = generator.step({s.view, status});
    benchmark::DoNotOptimize(&out);
    if (!out.has_target || !out.feasibility.feasible()) {
      state.SkipWithError("the benchmark's target is not feasible");
      break;
    }
  }
  state.counters["contour_points"] = static_cast<double>(s.left_contour.size());
}
BENCHMARK(BM_TargetGeneratorStep)->Arg(1)->Arg(0)->ArgName("new_grasp")->Unit(benchmark::kMicrosecond);

}  // namespace
