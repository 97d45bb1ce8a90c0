#include "agarre/mission/grasp_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agarre/mission/tcp_motion.hpp"

namespace agarre::mission {

namespace {
// A top estimated this far below the table is a wrong reconstruction, not a thin object.
constexpr double kLowestBelievableTop_m = -0.02;
}  // namespace

GraspPlan plan_grasp(const Eigen::Vector3d& p1_world, const Eigen::Vector3d& p2_world, double current_yaw_rad,
                     const GraspPlanParams& params) {
  GraspPlan plan;
  if (!p1_world.allFinite() || !p2_world.allFinite()) {
    plan.error = "the grasp points are not finite";
    return plan;
  }
  const Eigen::Vector2d line = (p2_world - p1_world).head<2>();
  plan.grasp_width_m = line.norm();
  if (plan.grasp_width_m < 1e-4) {
    plan.error = "the two grasp points coincide";
    return plan;
  }
  const double required = plan.grasp_width_m + 2.0 * params.opening_margin_m;
  if (required > params.max_opening_m) {
    plan.error = "the grasp is " + std::to_string(plan.grasp_width_m * 1e3) + " mm wide: with the margins it needs " +
                 std::to_string(required * 1e3) + " mm, more than the gripper's " +
                 std::to_string(params.max_opening_m * 1e3) + " mm";
    return plan;
  }
  plan.opening_m = std::min(required + 2.0 * std::max(params.lateral_error_m, 0.0), params.max_opening_m);
  plan.top_z_m = 0.5 * (p1_world.z() + p2_world.z());
  const double thickness = plan.top_z_m - params.table_z_m;
  if (thickness < kLowestBelievableTop_m) {
    plan.error = "the object's top is estimated " + std::to_string(-thickness * 1e3) +
                 " mm below the table: the grasp points' reconstruction is wrong";
    return plan;
  }
  // The fingertips close at a fixed height above the table, whatever the estimated thickness: with
  // a rough calibration the stereo estimate of a thin object's top is off by millimetres (it even
  // falls below the table), while any object thicker than the fingertip height is met there.
  plan.top_z_m = std::max(plan.top_z_m, params.table_z_m + params.fingertip_height_m);
  const double grasp_z = params.table_z_m + params.fingertip_height_m;
  // The grasp line's direction is defined up to a half turn: take the one nearer the tool's yaw.
  double yaw = std::atan2(line.y(), line.x());
  while (yaw - current_yaw_rad > std::numbers::pi / 2) yaw -= std::numbers::pi;
  while (yaw - current_yaw_rad < -std::numbers::pi / 2) yaw += std::numbers::pi;
  const Eigen::Vector3d mid = 0.5 * (p1_world + p2_world);
  plan.above = tool_down({mid.x(), mid.y(), plan.top_z_m + params.clearance_m}, yaw);
  plan.at_grasp = tool_down({mid.x(), mid.y(), grasp_z}, yaw);
  return plan;
}

}  // namespace agarre::mission
