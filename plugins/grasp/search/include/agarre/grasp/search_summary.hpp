// What a grasp search has to say to the rest of a task, as plain values: the selected grasp
// without the object it was computed on, and every candidate with the regions it came from,
// their points copied out of the contours so that a viewer can draw them without the object.
// Header-only; the grasp plugin's port types are these values.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/grasp/grasp_evaluation.hpp"
#include "agarre/grasp/grasp_regions.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/grasp_type.hpp"
#include "agarre/grasp/gripper.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

// The data of a GraspDescription (table 5.1) and of its evaluation (table 5.2). The object is
// not copied: it travels on its own port, and GraspDescription::from_location(object, gripper,
// location1, location2) rebuilds the full description from it.
struct SelectedGrasp {
  vision::LocationCoord location1, location2;  // C1, P1; C2, P2
  vision::RrpCoord rrp1, rrp2;                 // C, Ref, Interp of both points
  RelativeLocation relative;                   // distC, angleWImin, distGP1, distGP2
  GraspType type = GraspType::squeezing;
  cv::Point2d point1, point2;  // the contacts, full-image px
  GraspEvaluation evaluation;
  GripperModel gripper;
};

// A grasp region with its points, in order along the contour.
struct RegionTrace {
  GraspRegion region;
  std::vector<cv::Point2d> points;
};

// Every candidate of one search, best first, and the regions they refer to
// (GraspCandidate::region1/2 index `regions`).
struct GraspCandidates {
  SearchStatus status = SearchStatus::degenerate_input;
  std::vector<RegionTrace> regions;
  std::vector<GraspCandidate> candidates;
};

// The grasp's type and evaluation in three short lines ("squeezing, quality 0.209, 0/5 fail",
// "a1 175 a2 179 b1 0.3 b2 -0.3", "g 0.6 px, opening 69.5 px"): the viewers' caption and the
// text of a mission's series.
std::vector<std::string> evaluation_lines(const SelectedGrasp& grasp);

inline void summarize(const GraspDescription& grasp, const GraspEvaluation& evaluation, SelectedGrasp& out) {
  out.location1 = grasp.location1();
  out.location2 = grasp.location2();
  out.rrp1 = grasp.rrp1();
  out.rrp2 = grasp.rrp2();
  out.relative = grasp.relative();
  out.type = grasp.type();
  out.point1 = grasp.point1();
  out.point2 = grasp.point2();
  out.evaluation = evaluation;
  out.gripper = grasp.gripper();
}

// `result` must come from a search on `object`. Reuses the buffers of `out`.
inline void collect_candidates(const vision::ObjectDescription& object, const SearchResult& result,
                               GraspCandidates& out) {
  out.status = result.status;
  out.candidates.assign(result.candidates.begin(), result.candidates.end());
  out.regions.resize(result.regions.size());
  for (std::size_t r = 0; r < result.regions.size(); ++r) {
    const GraspRegion& region = result.regions[r];
    const std::vector<cv::Point2d>& contour = object.contours[static_cast<std::size_t>(region.contour)].points;
    const int n = static_cast<int>(contour.size());
    RegionTrace& trace = out.regions[r];
    trace.region = region;
    trace.points.resize(static_cast<std::size_t>(region.count));
    for (int j = 0; j < region.count; ++j) trace.points[static_cast<std::size_t>(j)] = contour[static_cast<std::size_t>(region.point(j, n))];
  }
}

}  // namespace agarre::grasp
