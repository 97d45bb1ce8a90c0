#include "agarre/grasp/brute_force_search.hpp"

#include <stdexcept>
#include <vector>

namespace agarre::grasp {

BruteForceResult brute_force_search(const vision::ObjectDescription& object, const SearchParams& params, int stride) {
  validate(params);
  if (stride < 1) throw std::invalid_argument("stride must be >= 1 contour point");
  BruteForceResult result;
  if (object.contours.empty() || !(object.moments.area_px2 > 0.0)) return result;
  const int k = effective_k(params.evaluation);
  struct Sample {
    vision::LocationCoord at;
    cv::Point2d point;
    PointGeometry geometry;
  };
  std::vector<Sample> samples;
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    const vision::Contour& contour = object.contours[c];
    if (contour.point_count() < min_points_for_k(k)) continue;
    for (int p = 0; p < contour.point_count(); p += stride) {
      const PointGeometry g = point_geometry(contour, p, k, params.evaluation.measure);
      if (g.valid) samples.push_back({{c, p}, contour.points[p], g});
    }
  }
  if (samples.size() < 2) return result;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      const auto e = evaluate_contacts(samples[i].point, samples[i].geometry, samples[j].point, samples[j].geometry,
                                       object.moments.centroid, params.evaluation);
      if (!e) continue;
      ++result.pairs_evaluated;
      result.feasible += e->feasible;
      if (result.best && !better(*e, result.best->evaluation)) continue;
      result.best = GraspCandidate{samples[i].at, samples[j].at, samples[i].point, samples[j].point, *e, -1, -1};
    }
  }
  if (!result.best)
    result.status = SearchStatus::degenerate_input;
  else
    result.status = result.best->evaluation.feasible ? SearchStatus::ok : SearchStatus::none_feasible;
  return result;
}

}  // namespace agarre::grasp
