// tracking.bspline_tracker: B-spline contour tracking (thesis §4.4, §5.3.1). A closed B-spline
// set up on the object's external contour is moved rigidly (a similarity) from image to image
// by edge measurements along its normals, and carries the grasp through the RRP coordinates of
// the grasp points on its samples.
//
//            +--------------------------+
//   image -->|                          |--> grasp     grasp.Grasp, points carried by the spline
//   grasp -->| tracking.bspline_tracker |--> spline    vector<double> control points [u1 v1 u2 v2 ...], px
//   object ->|                          |--> motion    vector<double> [scale angle_rad tx ty] since set-up
//            +--------------------------+--> status    string
// grasp and object are optional. The spline is set up from the first object, and again from the
// next object after the tracker loses the contour. The grasp given on the cycle the spline is set
// up (or later, when none is carried yet) is the one carried; the carried grasp keeps the
// contour and RRP coordinates it was given with, only its points move.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agarre/failure_log.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/tracking/bspline_rrp.hpp"
#include "agarre/tracking/bspline_setup.hpp"
#include "agarre/tracking/bspline_tracker.hpp"
#include "agarre/types/basic.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::tracking {
namespace {

EdgePolarity polarity_of(const std::string& name) {
  if (name == "dark_to_light") return EdgePolarity::dark_to_light;
  if (name == "light_to_dark") return EdgePolarity::light_to_dark;
  return EdgePolarity::automatic;
}

class BsplineTrackerComponent final : public Component {
 public:
  BsplineTrackerComponent() {
    declare_parameter("accuracy_px", setup_.accuracy_px, 3.0,
                      "Set-up: largest allowed distance between the contour and the spline (the desired accuracy E)")
        .range(0.1, 1000.0)
        .units("px");
    declare_parameter("max_iterations", setup_.max_iterations, 10, "Set-up: refinement iterations at most")
        .range(0, 1000);
    declare_parameter("samples", track_.samples, 100, "Measurement points on the spline")
        .range(8, 10000)
        .units("points");
    declare_parameter("search_length_px", track_.search_length_px, 12.0,
                      "Edge search along each normal, on each side of the spline (the largest motion per image)")
        .range(1.0, 1000.0)
        .units("px");
    declare_parameter("iterations", track_.iterations, 3, "Search and fit rounds per image").range(1, 100);
    declare_parameter("min_edge_contrast", track_.min_edge_contrast, 10.0,
                      "Smallest grey-level difference over two pixels along a normal that counts as an edge")
        .range(0.0, 255.0)
        .units("grey levels");
    declare_parameter("min_inlier_fraction", track_.min_inlier_fraction, 0.3,
                      "The contour is lost when fewer samples than this fraction find an edge kept by the fit")
        .range(0.0, 1.0);
    declare_parameter("polarity", polarity_, std::string("automatic"),
                      "Grey-level step into the object: automatic (learnt on the first image), dark_to_light (a "
                      "light object) or light_to_dark (a dark object)")
        .one_of({"automatic", "dark_to_light", "light_to_dark"});
    declare_parameter("rrp_samples", sampling_.samples, 100,
                      "Reference points of the RRP coordinates on the spline (samples at s = i / N)")
        .range(3, 10000)
        .units("points");
  }

  Status configure() override {
    if (const auto error = validate(setup_)) return Status::refuse(*error);
    track_.polarity = polarity_of(polarity_);
    try {
      tracker_.emplace(track_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse(e.what());
    }
    return Status::success();
  }

  Status start() override {
    initialised_ = false;
    carried_.reset();
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const Image* image = image_.get();
    const vision::ObjectDescription* object = object_.get();
    if (image == nullptr) return;  // nothing to track on: no outputs
    const double time_s = image_.stamp().time_s;
    std::string& line = status_.write_at(time_s);

    if (!initialised_) {
      if (object == nullptr) {
        line = "waiting: no spline yet and no object to set it up";
        return;
      }
      SetupResult setup = set_up_bspline(object->external(), setup_);
      if (!setup.ok) {
        line = "failed: spline set-up: " + setup.reason;
        failures_.failed(line);
        return;
      }
      tracker_->reset(setup.spline);
      motion_ = {};
      carried_.reset();
      initialised_ = true;
      line = "new: spline of " + std::to_string(setup.spline.control_point_count()) + " control points, accuracy " +
             std::to_string(setup.accuracy_px) + " px";
    } else {
      const ClosedBSpline before = tracker_->spline();
      const TrackResult result = tracker_->track(image->pixels);
      if (!result.ok) {
        line = "lost: " + result.reason;
        initialised_ = false;  // the next object sets the spline up again
        carried_.reset();
        ctx.raise(signal::lost, line);
        failures_.failed("lost");
        return;
      }
      motion_ = result.motion.after(motion_);
      if (carried_) carry(before);
      line = "tracked: " + std::to_string(result.inliers) + " of " + std::to_string(track_.samples) +
             " samples, residual " + std::to_string(result.rms_residual_px) + " px";
    }
    failures_.succeeded();
    if (!carried_ && grasp_.get() != nullptr) carried_ = *grasp_.get();
    if (carried_) grasp_out_.write_at(time_s) = *carried_;
    write_spline(time_s);
  }

 private:
  void carry(const ClosedBSpline& before) {
    const auto moved = translate_points(before, tracker_->spline(), sampling_, carried_->point1, carried_->point2);
    if (!moved) return;  // cannot happen for a rigidly moved spline; the points stay put otherwise
    carried_->point1 = moved->first;
    carried_->point2 = moved->second;
  }

  void write_spline(double time_s) {
    std::vector<double>& control = spline_.write_at(time_s);
    control.clear();
    for (const cv::Point2d& p : tracker_->spline().control_points()) control.insert(control.end(), {p.x, p.y});
    motion_out_.write_at(time_s) = {motion_.scale, motion_.angle_rad, motion_.translation.x, motion_.translation.y};
  }

  Input<Image>& image_ = declare_input<Image>("image", "Grey image (8-bit) of the sequence");
  Input<grasp::SelectedGrasp>& grasp_ = declare_input<grasp::SelectedGrasp>(
      "grasp", "The grasp to carry, e.g. grasp.search's on the first image", Presence::optional);
  Input<vision::ObjectDescription>& object_ = declare_input<vision::ObjectDescription>(
      "object", "The object whose external contour sets the spline up (first image, and after a loss)",
      Presence::optional);
  Output<grasp::SelectedGrasp>& grasp_out_ = declare_output<grasp::SelectedGrasp>(
      "grasp", "The carried grasp, its points moved with the spline; absent until a grasp is given");
  Output<std::vector<double>>& spline_ = declare_output<std::vector<double>>(
      "spline", "Control points of the spline on this image [u1 v1 u2 v2 ...], px");
  Output<std::vector<double>>& motion_out_ = declare_output<std::vector<double>>(
      "motion", "Similarity from the set-up image to this one [scale angle_rad tx_px ty_px]");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "new, tracked, lost, waiting or failed, then ': ' and a sentence");

  SetupParams setup_;
  tracking::BSplineTrackerParams track_;  // the B-spline tracker's
  SplineSampling sampling_;
  std::string polarity_;
  std::optional<BSplineTracker> tracker_;
  bool initialised_ = false;
  Similarity motion_;
  std::optional<grasp::SelectedGrasp> carried_;
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::tracking

AGARRE_COMPONENT(agarre::tracking::BsplineTrackerComponent, "tracking.bspline_tracker",
                 "B-spline active contour tracking (thesis §4.4, §5.3.1): a spline set up on the object's contour, "
                 "moved by a similarity from edges along its normals, carrying the grasp by RRP coordinates.")
