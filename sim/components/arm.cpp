// sim.arm: the velocity-controlled arm (thesis §6.6, dynamic look-and-move): a velocity screw of
// the end effector in its own frame becomes joint velocities by damped least squares at every
// physics step (docs/sim.md "Robot"). In the floating-gripper mode the gripper follows the screw
// exactly.
//
//   velocity ---> +-----------+--> tcp_pose          vector<double> [x y z qx qy qz qw] (world)
//   (optional)    |  sim.arm  |--> tcp_velocity      vector<double> [vx vy vz wx wy wz] (e frame)
//                 |           |--> joint_positions   vector<double> [rad]
//                 |           |--> joint_velocities  vector<double> [rad/s]
//                 +-----------+--> status            string
#include <cmath>

#include "sim_component.hpp"

namespace agarre::sim {

class Arm final : public SimComponent {
 public:
  Arm() {
    declare_parameter("max_linear_mps", max_linear_, 0.25, "Commands faster than this are scaled down (direction kept)")
        .range(0.0, 10.0)
        .units("m/s");
    declare_parameter("max_angular_radps", max_angular_, 1.5, "Commands turning faster than this are scaled down")
        .range(0.0, 50.0)
        .units("rad/s");
    declare_parameter("refuse_factor", refuse_factor_, 4.0,
                      "A command faster than this many times max_linear_mps or max_angular_radps is refused (the arm stands "
                      "still and reports it), not scaled: no control law asks for that, a corrupted value does")
        .range(1.0, 1e6);
    declare_parameter("command_timeout_s", command_timeout_s_, 0.2,
                      "A command older than this (its stamp, e.g. a stale value repeated) is not followed: the arm stands "
                      "still, as a real arm controller stops when its commands stop coming; 0: no timeout")
        .range(0.0, 60.0)
        .units("s");
  }

  void step(const StepContext& ctx) override {
    SimWorld* w = sync(ctx);
    if (!w) return;
    std::string status = "ok";
    EndEffectorScrew screw;
    const std::vector<double>* v = velocity_.get();
    if (v && command_timeout_s_ > 0 && ctx.time_s() - velocity_.stamp().time_s > command_timeout_s_ + 1e-9) {
      status = "command_timeout: the command is " + std::to_string(ctx.time_s() - velocity_.stamp().time_s) +
               " s old (command_timeout_s " + std::to_string(command_timeout_s_) + "); standing still";
      v = nullptr;
    } else if (!v) {
      status = "no_command";
    }
    if (v) {
      if (v->size() == 4) {
        screw.linear_m_s = {(*v)[0], (*v)[1], (*v)[2]};
        screw.angular_rad_s = {0.0, 0.0, (*v)[3]};
        screw.four_dof = true;
      } else if (v->size() == 6) {
        screw.linear_m_s = {(*v)[0], (*v)[1], (*v)[2]};
        screw.angular_rad_s = {(*v)[3], (*v)[4], (*v)[5]};
        screw.four_dof = (*v)[3] == 0.0 && (*v)[4] == 0.0;
      } else {
        status = "bad_command: velocity has " + std::to_string(v->size()) +
                 " values, expected 4 [vx vy vz wz] or 6 [vx vy vz wx wy wz]; holding still";
      }
      if (!screw.linear_m_s.allFinite() || !screw.angular_rad_s.allFinite()) {
        screw = {};
        status = "bad_command: non-finite velocity; holding still";
      } else if (screw.linear_m_s.norm() > refuse_factor_ * max_linear_ || screw.angular_rad_s.norm() > refuse_factor_ * max_angular_) {
        status = "bad_command: " + std::to_string(screw.linear_m_s.norm()) + " m/s, " + std::to_string(screw.angular_rad_s.norm()) +
                 " rad/s is more than " + std::to_string(refuse_factor_) + " times the arm's limits; holding still";
        screw = {};
      }
    }
    // A refused command is the arm's failure, as a real arm's driver reports an error: the
    // sequencer's '*:failed' binding sees it (the arm stands still either way).
    if (status.rfind("bad_command", 0) == 0 || status.rfind("command_timeout", 0) == 0) ctx.raise(signal::failed, status);
    limit(screw, status);
    w->command_screw(screw);

    tcp_pose_.write() = pose_vector(w->tcp_pose());
    const auto twist = w->tcp_velocity_in_e();
    tcp_velocity_.write().assign(twist.data(), twist.data() + 6);
    const JointState joints = w->joint_state();
    joint_positions_.write().assign(joints.position.data(), joints.position.data() + joints.position.size());
    joint_velocities_.write().assign(joints.velocity.data(), joints.velocity.data() + joints.velocity.size());
    if (status == "ok" && joints.position.size() > 0) {
      const ResolvedRateResult rr = w->last_resolved_rate();
      if (rr.limited()) status = "joint_limit: " + std::to_string(rr.limited_joints) + " joint(s) at a limit";
      else if (rr.saturated()) status = "saturated: joint velocities scaled by " + std::to_string(rr.velocity_scale);
      else if (rr.damped()) status = "damped: near a singularity (smallest singular value " +
                                     std::to_string(rr.smallest_singular_value) + ")";
    }
    status_.write() = status;
  }

 private:
  void limit(EndEffectorScrew& screw, std::string& status) const {
    const double lin = screw.linear_m_s.norm(), ang = screw.angular_rad_s.norm();
    double scale = 1.0;
    if (lin > max_linear_) scale = std::min(scale, max_linear_ / lin);
    if (ang > max_angular_) scale = std::min(scale, max_angular_ / ang);
    if (scale < 1.0) {
      screw.linear_m_s *= scale;
      screw.angular_rad_s *= scale;
      if (status == "ok") status = "limited: command scaled by " + std::to_string(scale);
    }
  }

  Input<std::vector<double>>& velocity_ = declare_input<std::vector<double>>(
      "velocity",
      "Velocity screw of the end effector in its own frame: [vx vy vz wx wy wz] or [vx vy vz wz] (m/s, rad/s), "
      "as control.visual_servo writes it; 4 values, or 6 with wx = wy = 0, hold the approach axis (4 d.o.f.); "
      "absent: stand still",
      Presence::optional);
  Output<std::vector<double>>& tcp_pose_ =
      declare_output<std::vector<double>>("tcp_pose", "Pose of the end effector (tool centre point) in the world [x y z qx qy qz qw]");
  Output<std::vector<double>>& tcp_velocity_ =
      declare_output<std::vector<double>>("tcp_velocity", "Measured screw of the end effector in its own frame [vx vy vz wx wy wz]");
  Output<std::vector<double>>& joint_positions_ =
      declare_output<std::vector<double>>("joint_positions", "Arm joint positions [rad] (empty for the floating gripper)");
  Output<std::vector<double>>& joint_velocities_ =
      declare_output<std::vector<double>>("joint_velocities", "Arm joint velocities [rad/s] (empty for the floating gripper)");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "ok, no_command, command_timeout, limited, saturated, damped, joint_limit or bad_command, then ': ' and a sentence");

  double max_linear_ = 0.25, max_angular_ = 1.5, command_timeout_s_ = 0.2, refuse_factor_ = 4.0;
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::Arm, "sim.arm",
                 "The simulated arm: follows a velocity screw of the end effector (damped least squares, joint limits).")
