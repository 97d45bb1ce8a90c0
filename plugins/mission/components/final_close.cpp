// mission.final_close: completes the grasp from the target position of the approach, which stops
// short of the grasp (thesis §6.3.2), with the last visual estimate and the finger contact
// sensors (§7.3, future work): the two grasp points reconstructed from both images at the end of
// the approach (tracking.stereo_translate's `points`, in the left camera frame, with the tool
// pose they were seen from) give the grasp in the world (mission::plan_grasp); then
//   open   the fingers to the grasp width plus margins,
//   above  the tool over the grasp centre, X_e along the grasp line, clearance_m above the top,
//   descend to the fingertip height; a finger touching the table stops it there,
//   close  with the gripper's force limit until both fingers press the object (holding) and
//          the fingers have stopped: signal `grasped`.
// A grasp that cannot be planned, or fingers that close on nothing: signal `missed`.
//
//   points, view_pose --->+----------------------+--> velocity        [vx vy vz wx wy wz] (e frame)
//   tcp_pose          --->| mission.final_close  |--> gripper         open/width/close command
//   holding           --->|                      |--> gripper_width_m the width for 'width'
//   table_contact     --->|                      |--> status
//   width_m           --->+----------------------+
// Connect `points` and `view_pose` (the tcp pose) with delay="1": the approach's behavior stops
// being stepped when this state begins, and a delayed input keeps its last cycle's values.
#include <cmath>

#include "agarre/control/calibration_choice.hpp"
#include "agarre/mission/grasp_plan.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

enum class Phase { open, above, descend, close, done, failed };

class FinalClose final : public Component {
 public:
  FinalClose() {
    declare_parameter("calibration", calibration_file_, std::string(),
                      "Stereo head calibration with the cameras' configurations (^lT_e); empty: the simulated head");
    declare_parameter("table_z_m", plan_params_.table_z_m, 0.0, "Height of the table top in the world frame").range(-10.0, 10.0).units("m");
    declare_parameter("fingertip_height_m", plan_params_.fingertip_height_m, 0.0025,
                      "Height of the fingertips above the table when closing (above the guard's lowest tcp, 2 mm)")
        .range(0.0, 0.1).units("m");
    declare_parameter("clearance_m", plan_params_.clearance_m, 0.03, "Height of the tcp above the object's top before the descent")
        .range(0.0, 0.5).units("m");
    declare_parameter("opening_margin_m", plan_params_.opening_margin_m, 0.004, "Opening beyond each grasp point")
        .range(0.0, 0.05).units("m");
    declare_parameter("max_opening_m", plan_params_.max_opening_m, 0.10, "The gripper's largest opening").range(0.001, 1.0).units("m");
    declare_parameter("max_linear_m_s", fast_.max_linear_m_s, 0.05, "Speed limit above the table").range(0.001, 2.0).units("m/s");
    declare_parameter("descent_m_s", slow_.max_linear_m_s, 0.015, "Speed limit of the descent").range(0.001, 1.0).units("m/s");
    declare_parameter("table_backoff_m", table_backoff_m_, 0.0015, "Rise after a finger touches the table").range(0.0, 0.05).units("m");
    declare_parameter("open_wait_s", open_wait_s_, 0.6, "Longest wait for the fingers to open").range(0.0, 10.0).units("s");
    declare_parameter("close_timeout_s", close_timeout_s_, 2.5, "Longest wait for both fingers to press the object")
        .range(0.1, 60.0).units("s");
    declare_parameter("min_width_m", min_width_m_, 0.002, "Fingers closed below this width hold nothing").range(0.0, 0.1).units("m");
    slow_.linear_gain = 3.0;
  }

  Status configure() override {
    const control::CalibrationChoice choice = control::choose_calibration(calibration_file_, true);
    if (!choice.calibration) return Status::refuse("parameter 'calibration': " + choice.error);
    const vision::RigidTransform e_T_l = choice.calibration->left_configuration->end_effector_from_camera();
    e_T_left_ = Eigen::Isometry3d::Identity();
    e_T_left_.linear() = e_T_l.rotation();
    e_T_left_.translation() = e_T_l.apply(Eigen::Vector3d::Zero());
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const auto pose = read_tcp_pose(tcp_pose_, status_);
    if (!pose) return;
    if (visit_.begin(ctx.cycle())) begin_visit(ctx, *pose);
    const double t = ctx.time_s() - phase_start_s_;
    const bool table = table_contact_.get() && *table_contact_.get();
    const double width = width_in_.get() ? *width_in_.get() : std::nan("");
    Screw command = Screw::Zero();
    switch (phase_) {
      case Phase::open:
        gripper_.write() = "width";
        gripper_width_.write() = plan_.opening_m;
        if (std::abs(width - plan_.opening_m) < 0.002 || t >= open_wait_s_) enter(ctx, Phase::above);
        break;
      case Phase::above:
        command = screw_towards(*pose, plan_.above, fast_);
        if (reached(*pose, plan_.above, 0.002, 0.02)) enter(ctx, Phase::descend);
        break;
      case Phase::descend:
        if (table && !touched_table_) {
          // The table is higher than the plan thought: close from just above it.
          touched_table_ = true;
          plan_.at_grasp.translation().z() = pose->translation().z() + table_backoff_m_;
        }
        command = screw_towards(*pose, plan_.at_grasp, slow_);
        if (reached(*pose, plan_.at_grasp, 0.0008, 0.02)) enter(ctx, Phase::close);
        break;
      case Phase::close: {
        command = screw_towards(*pose, plan_.at_grasp, slow_);
        gripper_.write() = "close";
        const bool holding = holding_.get() && *holding_.get();
        stable_ = std::abs(width - last_width_) < 2e-4 ? stable_ + 1 : 0;
        if (holding && stable_ >= 3) {
          ctx.raise("grasped", "both fingers press the object, " + millimetres(width) + " apart");
          enter(ctx, Phase::done);
        } else if (width < min_width_m_ || t >= close_timeout_s_) {
          fail(ctx, width < min_width_m_ ? "the fingers closed on nothing"
                                         : "the fingers did not press the object from both sides within the timeout");
        }
        break;
      }
      case Phase::done:
        command = screw_towards(*pose, plan_.at_grasp, slow_);
        break;
      case Phase::failed:
        break;
    }
    last_width_ = width;
    velocity_.write() = to_vector(command);
    status_.write() = phase_name() + ": " + (phase_ == Phase::failed ? why_ : detail_);
  }

 private:
  void begin_visit(const StepContext& ctx, const Eigen::Isometry3d& pose) {
    touched_table_ = false;
    stable_ = 0;
    last_width_ = std::nan("");
    const std::vector<double>* p = points_.get();
    const std::vector<double>* seen_from = view_pose_.get();
    const auto view = seen_from ? pose_from_vector(*seen_from) : std::nullopt;
    if (!p || p->size() != 6 || !view) {
      fail(ctx, "no visual estimate of the grasp points at the end of the approach (points or view_pose absent)");
      return;
    }
    const Eigen::Isometry3d world_T_left = *view * e_T_left_;
    const Eigen::Vector3d p1 = world_T_left * Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
    const Eigen::Vector3d p2 = world_T_left * Eigen::Vector3d((*p)[3], (*p)[4], (*p)[5]);
    plan_ = plan_grasp(p1, p2, tool_yaw(pose), plan_params_);
    if (!plan_.ok()) {
      fail(ctx, plan_.error);
      return;
    }
    detail_ = "grasp " + millimetres(plan_.grasp_width_m) + " wide at (" + std::to_string(plan_.at_grasp.translation().x()) +
              ", " + std::to_string(plan_.at_grasp.translation().y()) + ") m, top " + millimetres(plan_.top_z_m) +
              " above the world origin";
    enter(ctx, Phase::open);
  }

  void enter(const StepContext& ctx, Phase phase) {
    phase_ = phase;
    phase_start_s_ = ctx.time_s();
  }

  void fail(const StepContext& ctx, std::string why) {
    why_ = std::move(why);
    ctx.raise("missed", why_);
    enter(ctx, Phase::failed);
  }

  std::string phase_name() const {
    switch (phase_) {
      case Phase::open: return "open";
      case Phase::above: return "above";
      case Phase::descend: return "descend";
      case Phase::close: return "close";
      case Phase::done: return "grasped";
      case Phase::failed: return "missed";
    }
    return "?";
  }

  Input<std::vector<double>>& points_ = declare_input<std::vector<double>>(
      "points", "The 3D grasp points [X1 Y1 Z1 X2 Y2 Z2] in the left camera frame, m (delay=\"1\")", Presence::optional);
  Input<std::vector<double>>& view_pose_ = declare_input<std::vector<double>>(
      "view_pose", "The tool pose the points were seen from [x y z qx qy qz qw] (tcp_pose, delay=\"1\")", Presence::optional);
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world now");
  Input<bool>& holding_ = declare_input<bool>("holding", "Both fingers press the object (sim.finger_contacts)", Presence::optional);
  Input<bool>& table_contact_ = declare_input<bool>("table_contact", "A finger touches the table", Presence::optional);
  Input<double>& width_in_ = declare_input<double>("width_m", "The gripper's opening now (sim.gripper's width_m)", Presence::optional);
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The tcp screw [vx vy vz wx wy wz] in the end-effector frame");
  Output<std::string>& gripper_ = declare_output<std::string>("gripper", "Gripper command: width while opening, close to grasp");
  Output<double>& gripper_width_ = declare_output<double>("gripper_width_m", "The opening for the 'width' command");
  Output<std::string>& status_ = declare_output<std::string>("status", "open, above, descend, close, grasped or missed, then ': ' and a sentence");

  std::string calibration_file_;
  GraspPlanParams plan_params_;
  MotionGains fast_, slow_;
  double table_backoff_m_, open_wait_s_, close_timeout_s_, min_width_m_;
  Eigen::Isometry3d e_T_left_ = Eigen::Isometry3d::Identity();
  VisitTracker visit_;
  GraspPlan plan_;
  Phase phase_ = Phase::failed;
  double phase_start_s_ = 0.0;
  bool touched_table_ = false;
  int stable_ = 0;
  double last_width_ = 0.0;
  std::string detail_, why_;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::FinalClose, "mission.final_close",
                 "Completes the grasp from the approach's target position with the last visual estimate and the finger contacts.")
