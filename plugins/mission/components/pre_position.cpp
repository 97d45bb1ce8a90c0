// mission.pre_position: the control action before the grasp approach, which the thesis assumes
// (§6.3.1: the object fully in view of both cameras): bring the object seen in both images to
// near the images' centre with the tool at the approach height; when an image shows no object,
// a search motion (a square spiral at the search height) until both do.
//
//   left_object  --->+-----------------------+--> velocity  vector<double> [vx vy vz wx wy wz] (e frame)
//   right_object --->|  mission.pre_position |--> status    string
//   tcp_pose     --->+-----------------------+
// Signal: positioned (once per visit), when the object has stayed within tolerance_px of the
// image target in both images and the height within height_tolerance_m for settle_cycles cycles.
#include <array>
#include <cmath>

#include "agarre/vision/port_types.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

class PrePosition final : public Component {
 public:
  PrePosition() {
    declare_parameter("approach_height_m", approach_height_m_, 0.22, "Height of the tcp above the table to end at")
        .range(0.02, 2.0).units("m");
    declare_parameter("table_z_m", table_z_m_, 0.0, "Height of the table top in the world frame").range(-10.0, 10.0).units("m");
    declare_parameter("target_u_px", target_u_, 319.5, "Column the mean of the two centroids is brought to").range(0.0, 1e5).units("px");
    declare_parameter("target_v_px", target_v_, 239.5, "Row the mean of the two centroids is brought to").range(0.0, 1e5).units("px");
    declare_parameter("tolerance_px", tolerance_px_, 25.0, "Largest centroid offset that counts as centred").range(0.1, 1e4).units("px");
    declare_parameter("height_tolerance_m", height_tolerance_m_, 0.01, "Largest height error that counts as there")
        .range(1e-4, 1.0).units("m");
    declare_parameter("settle_cycles", settle_cycles_, 3, "Cycles in a row within the tolerances before 'positioned'").range(1, 1000);
    declare_parameter("gain", gain_, 1.5, "Proportional gain of the centring and height motions").range(0.01, 100.0).units("1/s");
    declare_parameter("max_linear_m_s", max_linear_, 0.06, "Speed limit of the tcp").range(0.001, 2.0).units("m/s");
    declare_parameter("focal_px", focal_px_, 666.67, "Focal length of the cameras, for the pixel-to-metre scale").range(1.0, 1e6).units("px");
    declare_parameter("camera_behind_tcp_m", camera_offset_m_, 0.1, "Distance of the cameras behind the tcp along Z_e")
        .range(0.0, 2.0).units("m");
    declare_parameter("search_height_m", search_height_m_, 0.30, "Height of the tcp above the table while searching")
        .range(0.02, 2.0).units("m");
    declare_parameter("search_step_m", search_step_m_, 0.08, "Spacing of the search spiral").range(0.001, 1.0).units("m");
    declare_parameter("search_rings", search_rings_, 2, "Rings of the square search spiral").range(1, 20);
  }

  Status configure() override {
    // The spiral: the start, then the corners of rings 1..n around it (one step apart).
    waypoints_.assign(1, Eigen::Vector2d::Zero());
    for (int ring = 1; ring <= search_rings_; ++ring) {
      const double s = ring * search_step_m_;
      for (const auto& [x, y] : std::array<std::array<double, 2>, 8>{{{s, 0}, {s, s}, {0, s}, {-s, s}, {-s, 0}, {-s, -s}, {0, -s}, {s, -s}}})
        waypoints_.emplace_back(x, y);
    }
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const auto pose = read_tcp_pose(tcp_pose_, status_);
    if (!pose) return;
    if (visit_.begin(ctx.cycle())) {
      settled_ = 0;
      raised_ = false;
      next_waypoint_ = 0;
      origin_ = pose->translation().head<2>();
    }
    const vision::ObjectDescription* left = left_.get();
    const vision::ObjectDescription* right = right_.get();
    if (left && right) centre(ctx, *pose, *left, *right);
    else search(*pose, left ? "right" : right ? "left" : "both");
  }

 private:
  void centre(const StepContext& ctx, const Eigen::Isometry3d& pose, const vision::ObjectDescription& left,
              const vision::ObjectDescription& right) {
    const cv::Point2d c = 0.5 * (left.moments.centroid + right.moments.centroid);
    const double du = c.x - target_u_, dv = c.y - target_v_;
    const double height = pose.translation().z() - table_z_m_;
    const double dz = approach_height_m_ - height;
    // The object moves in the image against the cameras: moving e by +X_e moves it by -u.
    const double metres_per_px = (height + camera_offset_m_) / focal_px_;
    Eigen::Vector3d v = gain_ * Eigen::Vector3d(du * metres_per_px, dv * metres_per_px, 0.0);
    v += pose.linear().transpose() * Eigen::Vector3d(0.0, 0.0, gain_ * dz);
    if (const double n = v.norm(); n > max_linear_) v *= max_linear_ / n;
    Screw s = Screw::Zero();
    s.head<3>() = v;
    velocity_.write() = to_vector(s);
    const bool there = std::abs(du) <= tolerance_px_ && std::abs(dv) <= tolerance_px_ && std::abs(dz) <= height_tolerance_m_;
    settled_ = there ? settled_ + 1 : 0;
    const std::string detail = "object at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") px, tcp " +
                               millimetres(height) + " above the table";
    if (settled_ >= settle_cycles_ && !raised_) {
      ctx.raise("positioned", detail);
      raised_ = true;
    }
    status_.write() = std::string(there ? "positioned: " : "centring: ") + detail;
  }

  void search(const Eigen::Isometry3d& pose, const char* missing) {
    settled_ = 0;
    const Eigen::Vector2d xy = origin_ + waypoints_[next_waypoint_ % waypoints_.size()];
    const Eigen::Isometry3d goal = tool_down({xy.x(), xy.y(), table_z_m_ + search_height_m_}, tool_yaw(pose));
    if (reached(pose, goal, 0.005, 0.05)) ++next_waypoint_;
    velocity_.write() = to_vector(screw_towards(pose, goal, {gain_, gain_, max_linear_, 0.5}));
    status_.write() = std::string("searching: no object in the ") + missing + " image" + (missing[0] == 'b' ? "s" : "") +
                      "; waypoint " + std::to_string(next_waypoint_ % waypoints_.size() + 1) + " of " +
                      std::to_string(waypoints_.size());
  }

  Input<vision::ObjectDescription>& left_ =
      declare_input<vision::ObjectDescription>("left_object", "The object selected in the left image", Presence::optional);
  Input<vision::ObjectDescription>& right_ =
      declare_input<vision::ObjectDescription>("right_object", "The object selected in the right image", Presence::optional);
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world (sim.arm's tcp_pose)");
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The tcp screw [vx vy vz wx wy wz] in the end-effector frame");
  Output<std::string>& status_ = declare_output<std::string>("status", "centring, positioned, searching or no_pose, then ': ' and a sentence");

  double approach_height_m_, table_z_m_, target_u_, target_v_, tolerance_px_, height_tolerance_m_;
  int settle_cycles_;
  double gain_, max_linear_, focal_px_, camera_offset_m_, search_height_m_, search_step_m_;
  int search_rings_;
  std::vector<Eigen::Vector2d> waypoints_;
  VisitTracker visit_;
  int settled_ = 0;
  bool raised_ = false;
  std::size_t next_waypoint_ = 0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::PrePosition, "mission.pre_position",
                 "Brings the object into view of both cameras, roughly centred, at the approach height; searches when it is not seen.")
