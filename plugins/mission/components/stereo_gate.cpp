// mission.stereo_gate: lets the grasp of the right image through to the target generator only
// once its stereo correspondence is stable (issue 8). The target generator computes its target
// once, from the first grasp it gets (thesis §6.4, algorithm 6.2), and holds it; a first stereo
// translation that matched the wrong points (a nearly square object such as the floppy disk can
// be registered a quarter turn off while the grasp is still being searched again each cycle)
// reconstructs a wrong grasp width, and the held target cannot then be reached in both images at
// once. The gate opens, for the rest of the visit of its state, once the match has been
// consistent for stable_cycles cycles in a row: each grasp point on the same image row in both
// images within epipolar_tolerance_px (the epipolar constraint of the thesis's ideal head, §4.1,
// parallel cameras: a still camera repeats a wrong match exactly, so steadiness alone is not
// enough), and the 3D grasp width steady within tolerance_m.
//
//   left_grasp  --->+----------------------+--> right_grasp  the same grasp, once open
//   right_grasp --->|  mission.stereo_gate |--> status
//   points      --->+----------------------+
#include <algorithm>
#include <cmath>
#include <limits>

#include "agarre/grasp/port_types.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

class StereoGate final : public Component {
 public:
  StereoGate() {
    declare_parameter("stable_cycles", stable_cycles_, 3, "Cycles in a row with a steady grasp width before the grasp passes")
        .range(1, 1000);
    declare_parameter("tolerance_m", tolerance_m_, 0.003, "Largest change of the 3D grasp width from one cycle to the next")
        .range(1e-5, 1.0).units("m");
    declare_parameter("epipolar_tolerance_px", epipolar_px_, 3.0,
                      "Largest difference of a grasp point's image row between the two images (parallel cameras)")
        .range(0.01, 1000.0).units("px");
  }

  void step(const StepContext& ctx) override {
    if (visit_.begin(ctx.cycle())) {
      stable_ = 0;
      open_ = false;
    }
    const std::vector<double>* p = points_.get();
    const grasp::SelectedGrasp* g = grasp_.get();
    if (!p || p->size() != 6 || !g) {
      // Nothing to judge this cycle: a later grasp is judged afresh.
      stable_ = 0;
      open_ = false;
      last_width_.reset();
      status_.write() = "waiting: no grasp or no 3D points";
      return;
    }
    const double width = std::hypot((*p)[3] - (*p)[0], (*p)[4] - (*p)[1], (*p)[5] - (*p)[2]);
    const grasp::SelectedGrasp* l = left_.get();
    const double row_gap = l ? std::max(std::abs(l->point1.y - g->point1.y), std::abs(l->point2.y - g->point2.y))
                             : std::numeric_limits<double>::infinity();
    stable_ = row_gap <= epipolar_px_ && last_width_ && std::abs(width - *last_width_) <= tolerance_m_ ? stable_ + 1 : 0;
    last_width_ = width;
    open_ = open_ || stable_ >= stable_cycles_;
    if (open_) grasp_out_.write() = *g;
    status_.write() = std::string(open_ ? "open" : "settling") + ": grasp " + millimetres(width) + " wide, rows " +
                      std::to_string(row_gap) + " px apart, consistent for " + std::to_string(stable_) + " cycle(s)";
  }

 private:
  Input<grasp::SelectedGrasp>& left_ =
      declare_input<grasp::SelectedGrasp>("left_grasp", "The grasp on the left image", Presence::optional);
  Input<grasp::SelectedGrasp>& grasp_ =
      declare_input<grasp::SelectedGrasp>("right_grasp", "The grasp translated to the right image", Presence::optional);
  Input<std::vector<double>>& points_ = declare_input<std::vector<double>>(
      "points", "The 3D grasp points [X1 Y1 Z1 X2 Y2 Z2] (tracking.stereo_translate's points)", Presence::optional);
  Output<grasp::SelectedGrasp>& grasp_out_ =
      declare_output<grasp::SelectedGrasp>("right_grasp", "The right grasp, once its correspondence is stable; absent before");
  Output<std::string>& status_ = declare_output<std::string>("status", "waiting, settling or open, then ': ' and the grasp width");

  int stable_cycles_;
  double tolerance_m_, epipolar_px_;
  VisitTracker visit_;
  int stable_ = 0;
  bool open_ = false;
  std::optional<double> last_width_;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::StereoGate, "mission.stereo_gate",
                 "Passes the right image's grasp to the target generator once its stereo match is consistent and steady.")
