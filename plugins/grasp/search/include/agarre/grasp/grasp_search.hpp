// The grasp search (thesis §5.2.7, algorithm 5.1): grasp regions, compatible pairs, refinement
// of each pair to two contact points, evaluation, sorting and selection of the best grasp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agarre/grasp/compatible_regions.hpp"
#include "agarre/grasp/curvature.hpp"
#include "agarre/grasp/finger_pads.hpp"
#include "agarre/grasp/grasp_description.hpp"
#include "agarre/grasp/grasp_evaluation.hpp"
#include "agarre/grasp/grasp_regions.hpp"
#include "agarre/grasp/learned_quality.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

struct SearchParams {
  EvaluationParams evaluation;  // gripper, thresholds α β γ, weights, curvature measure, k
  // Region extraction (step 1); the flatness threshold is evaluation.thresholds.alpha_deg.
  double max_region_turn_deg = 20.0;
  int min_region_points = 5;
  // Refinement (step 3): the thesis tries "a neighbourhood around the center of the regions".
  // Here the neighbourhood's centre in each region is its point nearest to the line, along the
  // pair's mean normal, through the confronted part of the two regions and as close to the
  // centroid as that part allows; points within this many contour points of it are tried.
  // Exhaustive tries every point of both regions.
  int refine_radius_points = 8;
  bool exhaustive_refinement = false;
  // A departure from the thesis (docs/grasp-search.md "Corner contacts"): when no pair of regions
  // gives a feasible grasp, each region is also paired with the external contour's point facing
  // it (facing_point.hpp), refined over refine_radius_points on both sides.
  bool facing_point_contacts = false;
  // A departure from the thesis (docs/grasp-search.md "Finger pads"): each pair's contacts are
  // refined to the best whose pads (evaluation.gripper.pad_width_px, pad_reach_px) meet the
  // silhouette only at the contacts, and the clear candidates rank before the others; when none
  // is clear, the best one is kept and SearchResult::note says so.
  bool check_finger_pads = false;
  // Step 5 with a quality learned from trials (learned_quality.hpp, thesis §7.3): the candidates
  // are ranked by learned_better() instead of better(); null: the hand-set weighted quality.
  std::shared_ptr<const LearnedQuality> learned_quality;
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const SearchParams& params);

struct GraspCandidate {
  vision::LocationCoord first;   // contact 1 (on the pair's first region)
  vision::LocationCoord second;  // contact 2
  cv::Point2d point1, point2;
  GraspEvaluation evaluation;
  int region1 = -1;  // indices into SearchResult::regions (-1: not from regions, brute force)
  int region2 = -1;  // -1 also: a region's facing point (SearchParams::facing_point_contacts)
  bool pads_blocked = false;  // a pad would meet the object elsewhere (only with check_finger_pads)
};

enum class SearchStatus {
  ok,
  degenerate_input,    // no contour, no area, or every contour too short for the finger width
  no_regions,          // no run of points flat enough and long enough
  no_compatible_pair,  // regions, but none opposed and confronted: no stable grasp
  none_feasible,       // candidates, but none within the gripper's opening range
};

std::string_view to_string(SearchStatus status);

struct SearchResult {
  SearchStatus status = SearchStatus::degenerate_input;
  std::string reason;  // a sentence; empty when ok
  std::string note;    // when ok: what the caller should know of the grasp kept (no pad clear); else empty
  std::vector<GraspRegion> regions;
  std::vector<RegionPair> pairs;
  std::vector<GraspCandidate> candidates;  // one per compatible pair, best first (better())
  std::optional<GraspDescription> best;    // candidates[0] when status == ok
};

// Reuses its buffers between calls; one searcher per thread.
class GraspSearcher final {
 public:
  explicit GraspSearcher(SearchParams params = {});
  // Overwrites `result` (buffers reused) and returns its status.
  SearchStatus search(const vision::ObjectDescription& object, SearchResult& result);
  const SearchParams& params() const { return params_; }
  // The gripper as seen now (its opening in pixels changes with the depth of the object); k,
  // derived from the finger width at construction, is kept. Throws std::invalid_argument when
  // the model is not usable, leaving the searcher unchanged.
  void set_gripper(const GripperModel& gripper);

 private:
  GraspCandidate refine(const vision::ObjectDescription& object, const GraspRegion& a, const GraspRegion& b,
                        int region_a, int region_b) const;
  void add_facing_point_candidates(const vision::ObjectDescription& object, SearchResult& result) const;
  const PadChecker* pad_checker() const { return params_.check_finger_pads ? &pads_ : nullptr; }

  SearchParams params_;
  int k_ = 1;
  std::vector<std::vector<PointGeometry>> geometry_;  // per contour
  PadChecker pads_;  // the object's silhouette, with check_finger_pads
};

// Shared by the search and the brute force: status and best description from sorted
// candidates (sorts them by better(), or by learned_better() with `learned`, those whose pads are
// not blocked first). The object is copied into the description.
void finish_search(const vision::ObjectDescription& object, const GripperModel& gripper, SearchResult& result,
                   const LearnedQuality* learned = nullptr);

}  // namespace agarre::grasp
