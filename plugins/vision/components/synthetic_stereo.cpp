// vision.synthetic_stereo: the left and right images of a planar object moving on a plane
// parallel to the image planes, seen by a stereo head (thesis §4.1, eqs. 4.14-4.15), with uneven
// light and noise; plus the ground-truth centroid of each view. For examples, tests and
// benchmarks before the simulator exists. Active sensing (thesis §7.3): given a window, only that
// window is rendered (the rest keeps the background), which is where the window saves time.
//
//                 +---------------------------+
//   roi_left  --->|  vision.synthetic_stereo  |--> left            agarre.Image (grey)
//   roi_right --->|                           |--> right           agarre.Image (grey)
//                 |                           |--> left_centroid   agarre.Point2d [px]
//                 |                           |--> right_centroid  agarre.Point2d [px]
//                 +---------------------------+
#include <limits>
#include <optional>

#include "active_window.hpp"
#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "agarre/vision/planar_view.hpp"
#include "agarre/vision/simulated_stereo_head.hpp"

namespace agarre::vision {

class SyntheticStereo final : public Component {
 public:
  SyntheticStereo() {
    declare_parameter("calibration", calibration_, std::string(),
                      "Stereo head calibration (agarre stereo XML); empty: the simulated head of sim_stereo_head.xml");
    declare_parameter("shape", shape_, std::string("rectangle_with_hole"),
                      "The object: 'ring', 'rectangle_with_hole', 'disk', or an image file of its silhouette "
                      "(non-zero = object)");
    declare_parameter("size_m", size_m_, 0.08, "Largest side of the object").range(0.001, 10.0).units("m");
    declare_parameter("depth_m", depth_m_, 0.4, "Depth Z of the object's plane in the left camera's frame")
        .range(0.01, 100.0)
        .units("m");
    declare_parameter("x_m", x_m_, 0.0, "X of the object's centroid at t = 0, left camera frame").range(-100.0, 100.0).units("m");
    declare_parameter("y_m", y_m_, 0.0, "Y of the object's centroid at t = 0, left camera frame").range(-100.0, 100.0).units("m");
    declare_parameter("theta_rad", theta_rad_, 0.0, "Rotation of the object about Z at t = 0 (from X towards Y)")
        .range(-100.0, 100.0)
        .units("rad");
    declare_parameter("vx_mps", vx_mps_, 0.0, "Velocity of the centroid along X").range(-10.0, 10.0).units("m/s");
    declare_parameter("vy_mps", vy_mps_, 0.0, "Velocity of the centroid along Y").range(-10.0, 10.0).units("m/s");
    declare_parameter("omega_radps", omega_radps_, 0.0, "Angular velocity about Z").range(-100.0, 100.0).units("rad/s");
    declare_parameter("object_grey", appearance_.object_grey, 200.0, "Grey level of the object").range(0.0, 255.0).units("grey levels");
    declare_parameter("background_grey", appearance_.background_grey, 60.0, "Grey level of the background")
        .range(0.0, 255.0)
        .units("grey levels");
    declare_parameter("light_gradient", appearance_.light_gradient, 0.0,
                      "Uneven light: grey levels added from -g/2 at the left edge to +g/2 at the right edge")
        .range(-255.0, 255.0)
        .units("grey levels");
    declare_parameter("noise_sigma", appearance_.noise_sigma, 0.0, "Standard deviation of the Gaussian pixel noise")
        .range(0.0, 100.0)
        .units("grey levels");
    declare_parameter("seed", seed_, 1, "Seed of the noise: the same seed gives the same images").range(0, std::numeric_limits<int>::max());
    declare_parameter("camera_left", camera_left_, std::string("left"), "Camera name stamped on the left images");
    declare_parameter("camera_right", camera_right_, std::string("right"), "Camera name stamped on the right images");
  }

  Status configure() override {
    if (appearance_.object_grey == appearance_.background_grey)
      return Status::refuse("object_grey and background_grey are both " + std::to_string(appearance_.background_grey) +
                            ": the object would be invisible");
    if (calibration_.empty()) {
      head_ = simulated_stereo_head();
    } else {
      const auto read = read_stereo_calibration_xml(calibration_);
      if (!read.ok()) return Status::refuse("parameter 'calibration': " + join(read.errors()));
      head_ = read.model->head;
    }
    if (const auto problems = planar_view_problems(head_); !problems.empty())
      return Status::refuse("parameter 'calibration' ('" + calibration_ + "'): " + join(problems));
    // One silhouette pixel per image pixel at the plane's depth: the bilinear warp then
    // anti-aliases the edges without losing detail.
    const double pixel_size_m = depth_m_ / head_.left.fx_px();
    if (const auto builtin = builtin_shape_from_name(shape_)) {
      silhouette_ = make_builtin_silhouette(*builtin, size_m_, pixel_size_m);
    } else {
      SilhouetteLoad load = load_silhouette(shape_, size_m_, pixel_size_m);
      if (!load.silhouette)
        return Status::refuse("parameter 'shape': " + load.error +
                              " (give 'ring', 'rectangle_with_hole', 'disk' or an image file)");
      silhouette_ = std::move(*load.silhouette);
    }
    left_.emplace(silhouette_, cv::Size(head_.left.width_px, head_.left.height_px), appearance_);
    right_.emplace(silhouette_, cv::Size(head_.right.width_px, head_.right.height_px), appearance_);
    return Status::success();
  }

  Status start() override {
    rng_ = cv::RNG(static_cast<std::uint64_t>(seed_));
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    if (!left_ || !right_) return;
    const double t = ctx.time_s();
    const PlanarPose pose{x_m_ + vx_mps_ * t, y_m_ + vy_mps_ * t, theta_rad_ + omega_radps_ * t};
    render(CameraSide::left, pose, *left_, roi_left_, left_out_, left_centroid_, camera_left_);
    render(CameraSide::right, pose, *right_, roi_right_, right_out_, right_centroid_, camera_right_);
  }

 private:
  static std::string join(const std::vector<std::string>& sentences) {
    std::string out;
    for (const auto& s : sentences) out += (out.empty() ? "" : "; ") + s;
    return out;
  }

  void render(CameraSide side, const PlanarPose& pose, PlanarViewRenderer& renderer, const Input<cv::Rect>& roi,
              Output<Image>& out, Output<cv::Point2d>& centroid, const std::string& camera) {
    const auto map = silhouette_to_image(head_, side, silhouette_, pose, depth_m_);
    if (!map) return;  // the plane is behind this camera: nothing to see (cannot happen with depth_m > 0)
    Image& image = out.write();
    image.roi = requested_window(roi, renderer.image_size());
    renderer.render(*map, image.roi, rng_, image.pixels);
    image.camera = camera;
    centroid.write() = projected_centroid(silhouette_, *map);
  }

  Input<cv::Rect>& roi_left_ = declare_input<cv::Rect>(
      "roi_left", "Window of the left image to render (from last cycle's object, delayed); absent: whole image",
      Presence::optional);
  Input<cv::Rect>& roi_right_ =
      declare_input<cv::Rect>("roi_right", "Window of the right image to render, as roi_left", Presence::optional);
  Output<Image>& left_out_ = declare_output<Image>("left", "Left view (grey); roi = the rendered window");
  Output<Image>& right_out_ = declare_output<Image>("right", "Right view (grey); roi = the rendered window");
  Output<cv::Point2d>& left_centroid_ = declare_output<cv::Point2d>(
      "left_centroid", "Ground truth: centroid of the object's projection on the left image (may lie off the image) [px]");
  Output<cv::Point2d>& right_centroid_ =
      declare_output<cv::Point2d>("right_centroid", "Ground truth: centroid of the object's projection on the right image [px]");

  std::string calibration_, shape_, camera_left_, camera_right_;
  double size_m_, depth_m_, x_m_, y_m_, theta_rad_, vx_mps_, vy_mps_, omega_radps_;
  Appearance appearance_;
  int seed_;

  StereoHead head_;
  Silhouette silhouette_;
  std::optional<PlanarViewRenderer> left_, right_;
  cv::RNG rng_;
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::SyntheticStereo, "vision.synthetic_stereo",
                 "Synthetic stereo views of a planar object moving parallel to the image planes.")
