// sim.ground_truth: what the simulator knows and a real robot does not, for evaluation and
// tests only (docs/sim.md "Ground truth"): the pose of an object and of the end effector, and
// the true projections of any point of the object onto both images.
//
//   points ---> +-------------------+--> object_pose    vector<double> [x y z qx qy qz qw] (world)
//   (optional)  | sim.ground_truth  |--> tcp_pose       vector<double> [x y z qx qy qz qw] (world)
//               |                   |--> left_points    vector<double> [u1 v1 u2 v2 ...] px
//               |                   |--> right_points   vector<double> [u1 v1 ...] px
//               |                   |--> outline_left   vector<double> the object's top outline, left image
//               +-------------------+--> outline_right  vector<double> ... right image
#include <cmath>
#include <limits>

#include "sim_component.hpp"

namespace agarre::sim {

class GroundTruth final : public SimComponent {
 public:
  GroundTruth() {
    declare_parameter("object", object_name_, std::string(), "Name of the object to report; empty: the object to grasp (the first)");
  }

  Status attached() override {
    object_ = -1;
    for (int i = 0; i < world().object_count(); ++i)
      if (object_name_.empty() ? i == 0 : world().object_info(i).name == object_name_) object_ = i;
    if (object_ < 0) {
      std::string names;
      for (int i = 0; i < world().object_count(); ++i) names += (names.empty() ? "" : ", ") + world().object_info(i).name;
      return Status::refuse("parameter 'object': the scene has no object '" + object_name_ + "' (it has " + names + ")");
    }
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    SimWorld* w = sync(ctx);
    if (!w || object_ < 0) return;
    const Eigen::Isometry3d object = w->object_pose(object_);
    object_pose_.write() = pose_vector(object);
    tcp_pose_.write() = pose_vector(w->tcp_pose());
    if (const std::vector<double>* points = points_.get()) {
      std::vector<Eigen::Vector3d> p;
      for (std::size_t i = 0; i + 2 < points->size(); i += 3)
        p.emplace_back((*points)[i], (*points)[i + 1], (*points)[i + 2]);
      project(*w, object, p, left_points_, right_points_);
    }
    const SimObjectInfo& info = w->object_info(object_);
    std::vector<Eigen::Vector3d> outline;
    for (const auto& v : info.outline) outline.emplace_back(v.x(), v.y(), info.thickness_m);
    project(*w, object, outline, outline_left_, outline_right_);
  }

 private:
  static void project(const SimWorld& w, const Eigen::Isometry3d& object, const std::vector<Eigen::Vector3d>& points,
                      Output<std::vector<double>>& left, Output<std::vector<double>>& right) {
    auto& l = left.write();
    auto& r = right.write();
    l.clear();
    r.clear();
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& p : points) {
      const Eigen::Vector3d world_point = object * p;
      const auto pl = w.project(world_point, vision::CameraSide::left);
      const auto pr = w.project(world_point, vision::CameraSide::right);
      l.insert(l.end(), {pl ? pl->u_px : nan, pl ? pl->v_px : nan});
      r.insert(r.end(), {pr ? pr->u_px : nan, pr ? pr->v_px : nan});
    }
  }

  Input<std::vector<double>>& points_ = declare_input<std::vector<double>>(
      "points", "Points in the object's frame [x1 y1 z1 x2 ...] (m; bottom face z = 0) to project", Presence::optional);
  Output<std::vector<double>>& object_pose_ =
      declare_output<std::vector<double>>("object_pose", "Pose of the object in the world [x y z qx qy qz qw]");
  Output<std::vector<double>>& tcp_pose_ =
      declare_output<std::vector<double>>("tcp_pose", "Pose of the end effector in the world [x y z qx qy qz qw]");
  Output<std::vector<double>>& left_points_ = declare_output<std::vector<double>>(
      "left_points", "True projections of the input points on the left image [u1 v1 ...] px (NaN behind the camera)");
  Output<std::vector<double>>& right_points_ =
      declare_output<std::vector<double>>("right_points", "True projections of the input points on the right image");
  Output<std::vector<double>>& outline_left_ = declare_output<std::vector<double>>(
      "outline_left", "The object's top outline projected on the left image [u1 v1 ...] px");
  Output<std::vector<double>>& outline_right_ =
      declare_output<std::vector<double>>("outline_right", "The object's top outline projected on the right image");

  std::string object_name_;
  int object_ = -1;
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::GroundTruth, "sim.ground_truth",
                 "Ground truth for evaluation: object and end-effector poses, true projections of object points.")
