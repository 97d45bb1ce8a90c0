// sim.stereo_head: the two cameras on the gripper, rendered from the simulated world (thesis
// §4.1; docs/sim.md "Stereo head"). Grey images at the calibration's intrinsics, with the
// scene's sensor model; depth and the object's true mask when the scene asks for them.
//
//   +--------------------+
//   |  sim.stereo_head   |--> left, right              agarre.Image (grey)
//   |                    |--> left_mask, right_mask    agarre.Image (255 on the object to grasp)
//   |                    |--> left_depth, right_depth  agarre.Image (CV_32F, metres)
//   |                    |--> calibration              string (the calibration file; "" = built in)
//   +--------------------+
#include "agarre/types/image.hpp"
#include "sim_component.hpp"

namespace agarre::sim {

class StereoHead final : public SimComponent {
 public:
  StereoHead() {
    declare_parameter("camera_left", camera_left_, std::string("left"), "Camera name stamped on the left images");
    declare_parameter("camera_right", camera_right_, std::string("right"), "Camera name stamped on the right images");
  }

  Status attached() override {
    if (!world().can_render())
      return Status::refuse("the sim.world was built with render=false: there is nothing to see");
    depth_ = world().scene().stereo_head.depth;
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    SimWorld* w = sync(ctx);
    if (!w) return;
    if (const std::string why = w->render_stereo(ctx.cycle(), depth_, frame_); !why.empty()) {
      if (!warned_) log(LogLevel::error, "cannot render: " + why);
      warned_ = true;
      return;
    }
    write(left_, frame_.left, camera_left_);
    write(right_, frame_.right, camera_right_);
    if (depth_) {
      write(left_mask_, frame_.left_mask, camera_left_);
      write(right_mask_, frame_.right_mask, camera_right_);
      write(left_depth_, frame_.left_depth, camera_left_);
      write(right_depth_, frame_.right_depth, camera_right_);
    }
    calibration_.write() = w->calibration_file().string();
  }

 private:
  static void write(Output<Image>& out, const cv::Mat& pixels, const std::string& camera) {
    Image& image = out.write();
    pixels.copyTo(image.pixels);
    image.camera = camera;
    image.roi = cv::Rect();
  }

  Output<Image>& left_ = declare_output<Image>("left", "Left camera image (grey)");
  Output<Image>& right_ = declare_output<Image>("right", "Right camera image (grey)");
  Output<Image>& left_mask_ = declare_output<Image>(
      "left_mask", "Ground truth: 255 where the object to grasp is seen on the left image (scene <stereo_head depth=\"true\">)");
  Output<Image>& right_mask_ = declare_output<Image>("right_mask", "Ground truth: the right image's mask, as left_mask");
  Output<Image>& left_depth_ = declare_output<Image>(
      "left_depth", "Ground truth: depth along the left optical axis, CV_32F metres, 0 where nothing (depth=\"true\")");
  Output<Image>& right_depth_ = declare_output<Image>("right_depth", "Ground truth: the right camera's depth, as left_depth");
  Output<std::string>& calibration_ = declare_output<std::string>(
      "calibration", "The stereo calibration file the cameras are rendered with (empty: the built-in simulated head)");

  std::string camera_left_, camera_right_;
  bool depth_ = false;
  bool warned_ = false;
  StereoFrame frame_;
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::StereoHead, "sim.stereo_head",
                 "The simulated stereo head on the gripper: rendered grey images (and true masks and depth).")
