#include "agarre/grasp/grasp_search.hpp"

#include "agarre/grasp/facing_point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace agarre::grasp {

namespace {

void fail(SearchResult& result, SearchStatus status, std::string reason) {
  result.status = status;
  result.reason = std::move(reason);
  result.note.clear();
  result.best.reset();
}

}  // namespace

std::string_view to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::ok: return "ok";
    case SearchStatus::degenerate_input: return "degenerate input";
    case SearchStatus::no_regions: return "no grasp regions";
    case SearchStatus::no_compatible_pair: return "no compatible pair of regions";
    case SearchStatus::none_feasible: return "no feasible grasp";
  }
  return "unknown";
}

void validate(const SearchParams& params) {
  validate(params.evaluation);
  if (!std::isfinite(params.max_region_turn_deg) || params.max_region_turn_deg <= 0.0 ||
      params.max_region_turn_deg > 360.0)
    throw std::invalid_argument("max_region_turn_deg must be in (0, 360] degrees");
  if (params.min_region_points < 1) throw std::invalid_argument("min_region_points must be >= 1 contour point");
  if (params.refine_radius_points < 0) throw std::invalid_argument("refine_radius_points must be >= 0 contour points");
  if (params.check_finger_pads && !(params.evaluation.gripper.pad_width_px > 0.0 && params.evaluation.gripper.pad_reach_px > 0.0))
    throw std::invalid_argument("check_finger_pads needs gripper.pad_width_px and gripper.pad_reach_px above 0");
}

GraspSearcher::GraspSearcher(SearchParams params) : params_(params) {
  validate(params_);
  k_ = effective_k(params_.evaluation);
}

void GraspSearcher::set_gripper(const GripperModel& gripper) {
  SearchParams changed = params_;
  changed.evaluation.gripper = gripper;
  validate(changed);
  params_ = std::move(changed);
}

namespace {

// Offset j (0 <= j < region.count) of the region's point nearest to the line {p : p . across = s}.
int nearest_to_line(const std::vector<cv::Point2d>& points, const GraspRegion& region, cv::Point2d across, double s) {
  const int n = static_cast<int>(points.size());
  int best = region.count / 2;
  double best_distance = std::abs(points[region.point(best, n)].dot(across) - s);
  for (int j = 0; j < region.count; ++j) {
    const double distance = std::abs(points[region.point(j, n)].dot(across) - s);
    if (distance < best_distance) {
      best = j;
      best_distance = distance;
    }
  }
  return best;
}

// Contact points tried on one side: `count` points of contour `contour` from P = `first`,
// `stride` apart.
struct ContactRange {
  int contour = 0;
  int first = 0;
  int count = 0;
  int stride = 1;
};

// About `samples` points spread over the whole region.
ContactRange whole_region(const GraspRegion& region, int samples) {
  const int stride = std::max(1, (region.count + samples - 1) / std::max(1, samples));
  return {region.contour, region.first, (region.count + stride - 1) / stride, stride};
}

// The points of a region tried in the refinement: those within refine_radius_points of its point
// nearest to the line {p : p . across = s}; all of them with exhaustive_refinement.
ContactRange refinement_range(const SearchParams& params, const std::vector<cv::Point2d>& points,
                              const GraspRegion& region, cv::Point2d across, double s) {
  const int n = static_cast<int>(points.size());
  if (params.exhaustive_refinement) return {region.contour, region.first, region.count};
  const int middle = nearest_to_line(points, region, across, s);
  const int low = std::max(0, middle - params.refine_radius_points);
  const int high = std::min(region.count - 1, middle + params.refine_radius_points);
  return {region.contour, region.point(low, n), high - low + 1};
}

// Steps 3 and 4 on two ranges: every pair evaluated, the best kept (better()) in `best`'s
// contacts, points and evaluation. With `pads`, the best pair whose pads are clear, unless only a
// blocked one is feasible: then that one, marked pads_blocked; the pairs' pads are looked at best
// first, up to the first clear one. False when no pair could be evaluated.
bool best_contacts(const vision::ObjectDescription& object, const std::vector<std::vector<PointGeometry>>& geometry,
                   const EvaluationParams& params, const PadChecker* pads, ContactRange a, ContactRange b,
                   GraspCandidate& best) {
  const auto& points_a = object.contours[a.contour].points;
  const auto& points_b = object.contours[b.contour].points;
  const int na = static_cast<int>(points_a.size());
  const int nb = static_cast<int>(points_b.size());
  std::vector<GraspCandidate> evaluated;  // with pads only
  bool found = false;
  for (int ja = 0; ja < a.count; ++ja) {
    const int pa = (a.first + ja * a.stride) % na;
    for (int jb = 0; jb < b.count; ++jb) {
      const int pb = (b.first + jb * b.stride) % nb;
      const auto evaluation = evaluate_contacts(points_a[pa], geometry[a.contour][pa], points_b[pb],
                                                geometry[b.contour][pb], object.moments.centroid, params);
      if (!evaluation) continue;
      const GraspCandidate pair{{a.contour, pa}, {b.contour, pb}, points_a[pa], points_b[pb], *evaluation};
      if (pads) evaluated.push_back(pair);
      if (found && !better(*evaluation, best.evaluation)) continue;
      best = pair;
      found = true;
    }
  }
  if (!pads || !found) return found;
  std::stable_sort(evaluated.begin(), evaluated.end(),
                   [](const GraspCandidate& x, const GraspCandidate& y) { return better(x.evaluation, y.evaluation); });
  for (const GraspCandidate& pair : evaluated) {
    if (!pair.evaluation.feasible && best.evaluation.feasible) break;  // a blocked feasible one beats it
    if (pads->pads_clear(pair.point1, pair.point2, params.gripper)) {
      best = pair;
      return true;
    }
  }
  best.pads_blocked = true;
  return true;
}

}  // namespace

GraspCandidate GraspSearcher::refine(const vision::ObjectDescription& object, const GraspRegion& a,
                                     const GraspRegion& b, int region_a, int region_b) const {
  const auto& points_a = object.contours[a.contour].points;
  const auto& points_b = object.contours[b.contour].points;
  // The neighbourhood is centred where the regions face each other: on the grasp line, along
  // the pair's mean normal, through the part of the regions that is confronted, as close to
  // the centroid as that part allows (the centres of long regions that only partly face each
  // other would give an oblique line).
  cv::Point2d direction = a.inward_normal - b.inward_normal;
  direction /= std::max(1e-12, std::hypot(direction.x, direction.y));
  const cv::Point2d across(-direction.y, direction.x);
  const Extent extent_a = region_extent(a, points_a, across);
  const Extent extent_b = region_extent(b, points_b, across);
  const double low = std::max(extent_a.low, extent_b.low), high = std::min(extent_a.high, extent_b.high);
  const double target = low <= high ? std::clamp(object.moments.centroid.dot(across), low, high) : 0.5 * (low + high);
  GraspCandidate best;
  const bool found = best_contacts(object, geometry_, params_.evaluation, pad_checker(),
                                   refinement_range(params_, points_a, a, across, target),
                                   refinement_range(params_, points_b, b, across, target), best);
  // A pad that lands on a neighbouring limb there may be clear elsewhere along the regions (a
  // leg's side below the next leg's end): the whole regions, as many points as the neighbourhood.
  if (found && best.pads_blocked && !params_.exhaustive_refinement) {
    const int samples = 2 * params_.refine_radius_points + 1;
    GraspCandidate elsewhere;
    if (best_contacts(object, geometry_, params_.evaluation, pad_checker(), whole_region(a, samples),
                      whole_region(b, samples), elsewhere) &&
        !elsewhere.pads_blocked && (elsewhere.evaluation.feasible || !best.evaluation.feasible))
      best = elsewhere;
  }
  best.region1 = found ? region_a : -1;
  best.region2 = region_b;
  return best;
}

void GraspSearcher::add_facing_point_candidates(const vision::ObjectDescription& object, SearchResult& result) const {
  const auto& points = object.external().points;
  const int n = static_cast<int>(points.size());
  // The contour points tried around the facing point: refine_radius_points on each side, the
  // whole contour with exhaustive_refinement.
  const int radius = params_.exhaustive_refinement ? n / 2 : params_.refine_radius_points;
  const int corner_count = std::min(n, 2 * radius + 1);
  const ContourSupport support(points);
  for (int r = 0; r < static_cast<int>(result.regions.size()); ++r) {
    const GraspRegion& region = result.regions[r];
    const std::optional<int> corner = facing_point(object, region, support);
    if (!corner) continue;
    const cv::Point2d across(-region.inward_normal.y, region.inward_normal.x);
    GraspCandidate candidate;
    if (!best_contacts(object, geometry_, params_.evaluation, pad_checker(),
                       refinement_range(params_, points, region, across, points[*corner].dot(across)),
                       {0, (*corner - corner_count / 2 + n) % n, corner_count}, candidate))
      continue;
    candidate.region1 = r;
    candidate.region2 = -1;  // a point, not a region
    result.candidates.push_back(candidate);
  }
}

SearchStatus GraspSearcher::search(const vision::ObjectDescription& object, SearchResult& result) {
  result.regions.clear();
  result.pairs.clear();
  result.candidates.clear();
  result.best.reset();
  result.reason.clear();
  result.note.clear();
  if (object.contours.empty() || !(object.moments.area_px2 > 0.0)) {
    fail(result, SearchStatus::degenerate_input, "the object has no contour or no area");
    return result.status;
  }
  // Step 1: curvature, normals and grasp regions of every contour (external and holes).
  geometry_.resize(object.contours.size());
  const RegionParams region_params{params_.evaluation.thresholds.alpha_deg, params_.max_region_turn_deg,
                                   params_.min_region_points};
  bool any_usable = false;
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    contour_geometry(object.contours[c], k_, params_.evaluation.measure, geometry_[c]);
    any_usable = any_usable || !geometry_[c].empty();
    extract_regions(c, geometry_[c], region_params, result.regions);
  }
  if (params_.check_finger_pads) pads_.set_object(object);
  if (!any_usable) {
    fail(result, SearchStatus::degenerate_input,
         "every contour has fewer than " + std::to_string(min_points_for_k(k_)) +
             " points, the neighbourhood of the finger width (k = " + std::to_string(k_) + ")");
    return result.status;
  }
  if (result.regions.empty()) {
    fail(result, SearchStatus::no_regions,
         "no run of at least " + std::to_string(params_.min_region_points) + " points with an angle of at least " +
             std::to_string(params_.evaluation.thresholds.alpha_deg) + " deg");
    return result.status;
  }
  // Step 2: compatible pairs. Steps 3 and 4: one refined, evaluated candidate per pair.
  compatible_pairs(object, result.regions, params_.evaluation.thresholds.beta_deg, result.pairs);
  for (const RegionPair& pair : result.pairs) {
    GraspCandidate candidate =
        refine(object, result.regions[pair.first], result.regions[pair.second], pair.first, pair.second);
    if (candidate.region1 >= 0) result.candidates.push_back(candidate);
  }
  // A flat side against the point facing it, when the pairs of regions gave no feasible grasp (with
  // the pads checked: none that is also clear, as a pentagon's sides against the walls of its slits).
  const auto usable = [](const GraspCandidate& c) { return c.evaluation.feasible && !c.pads_blocked; };
  if (params_.facing_point_contacts && std::none_of(result.candidates.begin(), result.candidates.end(), usable))
    add_facing_point_candidates(object, result);
  if (result.candidates.empty()) {
    fail(result, SearchStatus::no_compatible_pair,
         std::to_string(result.regions.size()) +
             " grasp regions, but no two with opposed normals (pi +/- 2 beta) that face each other");
    return result.status;
  }
  // Step 5.
  finish_search(object, params_.evaluation.gripper, result, params_.learned_quality.get());
  return result.status;
}

void finish_search(const vision::ObjectDescription& object, const GripperModel& gripper, SearchResult& result,
                   const LearnedQuality* learned) {
  if (learned) {
    const QualityContext context{std::sqrt(std::max(0.0, object.moments.area_px2)), gripper.max_opening_px};
    std::stable_sort(result.candidates.begin(), result.candidates.end(),
                     [&](const GraspCandidate& a, const GraspCandidate& b) {
                       return learned_better(a.evaluation, b.evaluation, *learned, context);
                     });
  } else {
    std::stable_sort(result.candidates.begin(), result.candidates.end(),
                     [](const GraspCandidate& a, const GraspCandidate& b) { return better(a.evaluation, b.evaluation); });
  }
  // The pads before the ranking: a grasp whose pad lands on the object fails whatever its quality.
  std::stable_partition(result.candidates.begin(), result.candidates.end(),
                        [](const GraspCandidate& c) { return c.evaluation.feasible && !c.pads_blocked; });
  const GraspCandidate& top = result.candidates.front();
  if (!top.evaluation.feasible) {
    fail(result, SearchStatus::none_feasible,
         std::to_string(result.candidates.size()) + " candidate grasps, none with an opening within [" +
             std::to_string(gripper.min_opening_px) + ", " + std::to_string(gripper.max_opening_px) + "] px");
    return;
  }
  result.best = GraspDescription::from_location(object, gripper, top.first, top.second);
  if (!result.best) {
    fail(result, SearchStatus::degenerate_input, "the best candidate's points could not be described");
    return;
  }
  result.status = SearchStatus::ok;
  result.reason.clear();
  result.note.clear();
  if (top.pads_blocked)
    result.note = "no feasible grasp has both finger pads clear of the object: the best one is kept, a pad may meet the "
                  "object beside its contact";
}

}  // namespace agarre::grasp
