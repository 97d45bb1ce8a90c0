// The grasp search (thesis §5.2.7, algorithm 5.1) as a filter.
//
//            +----------------+
//   object ->|  grasp.search  |--> grasp, candidates, status
//            +----------------+
// An object gives every candidate (present even when there is none) and a status line; the
// selected grasp only when the search found a feasible one. No object, no outputs. When a
// search finds no grasp after one was found, `infeasible` is raised once (like
// vision.select_object's `lost`), and the failure is logged when it starts or changes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/vision/port_types.hpp"
#include "agarre/failure_log.hpp"
#include "search_parameters.hpp"

namespace agarre::grasp {
namespace {

class SearchGrasp final : public Component {
 public:
  SearchGrasp() {
    declare_search_parameters([this](auto&&... a) -> ParamSpec& { return declare_parameter(a...); }, search_);
  }

  Status configure() override {
    if (auto error = search_.resolve()) return Status::refuse(*error);
    searcher_ = std::make_unique<GraspSearcher>(search_.params);
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const vision::ObjectDescription* object = object_.get();
    if (object == nullptr) return;  // nothing to search: no news
    const double time_s = object_.stamp().time_s;
    const SearchStatus status = searcher_->search(*object, result_);
    collect_candidates(*object, result_, candidates_.write_at(time_s));
    std::string& line = status_.write_at(time_s);
    line.assign(to_string(status));
    if (status != SearchStatus::ok || !result_.best) {
      line += ": " + result_.reason;
      if (found_) ctx.raise(signal::infeasible, line);
      found_ = false;
      failures_.failed(line);
      return;
    }
    const GraspEvaluation& best = result_.candidates.front().evaluation;
    char text[120];
    std::snprintf(text, sizeof text, ": %s grasp, quality %.4f, %d of 5 tests fail, best of %zu candidates",
                  std::string(to_string(best.type)).c_str(), best.quality, best.failing, result_.candidates.size());
    line += text;
    if (const auto& learned = search_.params.learned_quality) {
      const QualityContext context{std::sqrt(std::max(0.0, object->moments.area_px2)),
                                   search_.params.evaluation.gripper.max_opening_px};
      std::snprintf(text, sizeof text, ", learned P(held) %.2f", learned->probability(best, context));
      line += text;
    }
    if (!result_.note.empty()) line += "; " + result_.note;
    summarize(*result_.best, best, grasp_.write_at(time_s));
    found_ = true;
    failures_.succeeded();
  }

 private:
  Input<vision::ObjectDescription>& object_ =
      declare_input<vision::ObjectDescription>("object", "The object to grasp: contours with holes, clockwise, and moments");
  Output<SelectedGrasp>& grasp_ = declare_output<SelectedGrasp>(
      "grasp", "The best feasible grasp: contacts, location/RRP/relative coordinates, type, evaluation; absent when none");
  Output<GraspCandidates>& candidates_ = declare_output<GraspCandidates>(
      "candidates", "Every candidate grasp, best first, with the grasp regions; present whenever an object came");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "The search status ('ok', 'no compatible pair of regions', ...) and a sentence");

  SearchParameterValues search_;
  std::unique_ptr<GraspSearcher> searcher_;
  SearchResult result_;  // reused between cycles
  bool found_ = false;   // the last search found a grasp: `infeasible` is raised once per loss
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::grasp

AGARRE_COMPONENT(agarre::grasp::SearchGrasp, "grasp.search",
                 "Grasp regions, compatible pairs, refined and evaluated candidate grasps and the best one, on an "
                 "object's contours (thesis §5.2.7).")
