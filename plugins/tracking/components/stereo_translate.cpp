// tracking.stereo_translate: the external grasp tracking filter (thesis §5.3, §5.4, table
// 5.13). The grasp tracked on the reference image of the stereo pair is translated to the
// object seen in the other image, and both grasp points are reconstructed in 3D (eqs. 4.6-4.8).
//
//                      +---------------------------+
//   grasp ------------>|                           |--> grasp    grasp.Grasp, on the other image
//   reference_object ->| tracking.stereo_translate |--> points   vector<double> [X1 Y1 Z1 X2 Y2 Z2], m
//   object ----------->|                           |--> depth_m  double, their mean Z, m
//                      |                           |--> status   string
//                      +---------------------------+
// Without the three inputs, no outputs. The points are in the left camera's frame and absent
// when a point cannot be reconstructed (zero or negative disparity), and depth_m with them.
#include <memory>
#include <string>
#include <vector>

#include "agarre/failure_log.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/tracking/stereo_translation.hpp"
#include "agarre/types/basic.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "agarre/vision/port_types.hpp"
#include "agarre/vision/simulated_stereo_head.hpp"
#include "translator_choice.hpp"

namespace agarre::tracking {
namespace {

std::string join(const std::vector<std::string>& sentences) {
  std::string out;
  for (const auto& s : sentences) out += (out.empty() ? "" : "; ") + s;
  return out;
}

class StereoTranslate final : public Component {
 public:
  StereoTranslate() {
    declare_parameter("translation", translation_, std::string("moments"), kTranslationDoc).one_of(translation_names());
    declare_parameter("disparity_max_shift_px", options_.disparity_max_shift_px, 0.0,
                      "Check the translation against the reference points carried by the centroids' disparity (on the "
                      "nearest points of the same edges, at most this far): one that disagrees by more than 2 px or "
                      "fails is replaced by them (0: off, the thesis's translation alone)")
        .range(0.0, 1000.0)
        .units("px");
    declare_parameter("reference_side", reference_side_, std::string("left"),
                      "The image the grasp was tracked on (the thesis tracks on the left); the other is translated to")
        .one_of({"left", "right"});
    declare_parameter("calibration", calibration_, std::string(),
                      "Stereo head calibration (agarre stereo XML) for the 3D points; empty: the simulated head of "
                      "sim_stereo_head.xml");
  }

  Status configure() override {
    if (calibration_.empty()) {
      head_ = vision::simulated_stereo_head();
    } else {
      const auto read = vision::read_stereo_calibration_xml(calibration_);
      if (!read.ok()) return Status::refuse("parameter 'calibration': " + join(read.errors()));
      head_ = read.model->head;
    }
    if (const auto problems = head_.problems(); !problems.empty())
      return Status::refuse("parameter 'calibration' ('" + calibration_ + "'): " + join(problems));
    side_ = reference_side_ == "right" ? vision::CameraSide::right : vision::CameraSide::left;
    translator_ = make_translator(translation_);
    return Status::success();
  }

  void step(const StepContext&) override {
    const grasp::SelectedGrasp* grasp = grasp_.get();
    const vision::ObjectDescription* reference = reference_object_.get();
    const vision::ObjectDescription* other = object_.get();
    if (grasp == nullptr || reference == nullptr || other == nullptr) return;  // nothing to translate
    const double time_s = object_.stamp().time_s;
    std::string& line = status_.write_at(time_s);
    const auto tracked = grasp::GraspDescription::from_location(*reference, grasp->gripper, grasp->location1, grasp->location2);
    if (!tracked) {
      line = "failed: the grasp's contour points are not on reference_object";
      failures_.failed(line);
      return;
    }
    const StereoGrasp stereo = translate_stereo(*translator_, head_, side_, *tracked, *other, vision::CameraSide::left, options_);
    if (!stereo.other.ok()) {
      line = "failed: " + std::string(to_string(stereo.other.status)) + ": " + stereo.other.reason;
      failures_.failed(line);
      return;
    }
    const grasp::GraspDescription& translated = *stereo.other.grasp;
    evaluation_.gripper = grasp->gripper;
    const auto evaluation =
        grasp::evaluate_grasp(translated.object(), translated.location1(), translated.location2(), evaluation_);
    grasp::summarize(translated, evaluation.value_or(grasp->evaluation), grasp_out_.write_at(time_s));
    line = "ok: translated by " + std::string(translator_->name());
    if (!stereo.other.note.empty()) line += " (" + stereo.other.note + ")";
    if (stereo.point1.ok() && stereo.point2.ok()) {
      std::vector<double>& xyz = points_.write_at(time_s);
      xyz.clear();
      for (const auto* r : {&stereo.point1, &stereo.point2}) xyz.insert(xyz.end(), r->point_m.data(), r->point_m.data() + 3);
      depth_.write_at(time_s) = 0.5 * (stereo.point1.point_m.z() + stereo.point2.point_m.z());
      line += ", depth " + std::to_string(stereo.point1.point_m.z()) + " m and " + std::to_string(stereo.point2.point_m.z()) + " m";
    } else {
      line += "; no 3D points: " + std::string(vision::to_string(stereo.point1.ok() ? stereo.point2.status : stereo.point1.status));
    }
    failures_.succeeded();
  }

 private:
  Input<grasp::SelectedGrasp>& grasp_ =
      declare_input<grasp::SelectedGrasp>("grasp", "The grasp tracked on the reference image", Presence::optional);
  Input<vision::ObjectDescription>& reference_object_ = declare_input<vision::ObjectDescription>(
      "reference_object", "The object of the reference image the grasp was computed on", Presence::optional);
  Input<vision::ObjectDescription>& object_ = declare_input<vision::ObjectDescription>(
      "object", "The same object seen in the other image", Presence::optional);
  Output<grasp::SelectedGrasp>& grasp_out_ = declare_output<grasp::SelectedGrasp>(
      "grasp", "The grasp on the other image's object, evaluated there with the default thresholds");
  Output<std::vector<double>>& points_ = declare_output<std::vector<double>>(
      "points", "The 3D grasp points [X1 Y1 Z1 X2 Y2 Z2] in the left camera's frame (m); absent when not reconstructed");
  Output<double>& depth_ = declare_output<double>(
      "depth_m", "Mean depth of the two 3D grasp points along the left camera's optical axis (m); absent without the points");
  Output<std::string>& status_ = declare_output<std::string>("status", "ok or failed, and a sentence");

  std::string translation_;
  std::string reference_side_;
  StereoOptions options_;
  std::string calibration_;
  vision::StereoHead head_;
  vision::CameraSide side_ = vision::CameraSide::left;
  std::unique_ptr<GraspTranslator> translator_;
  grasp::EvaluationParams evaluation_;
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::tracking

AGARRE_COMPONENT(agarre::tracking::StereoTranslate, "tracking.stereo_translate",
                 "External grasp tracking (thesis §5.3, table 5.13): the grasp of one stereo image translated to the "
                 "object of the other, and its 3D grasp points.")
