// Brute-force reference for the grasp search (issue 4): every pair of contour points, with the
// same criteria, quality and ordering as the fast search (thesis §5.2.6, §5.2.7 steps 4-5).
#pragma once

#include <cstdint>

#include "agarre/grasp/grasp_search.hpp"

namespace agarre::grasp {

struct BruteForceResult {
  SearchStatus status = SearchStatus::degenerate_input;
  std::optional<GraspCandidate> best;  // over all pairs, by better()
  std::int64_t pairs_evaluated = 0;
  std::int64_t feasible = 0;
};

// Pairs of points i < j over all contours, taking every `stride`-th point of each contour
// (stride >= 1; 1 = all points; stride = m visits exactly the reference points of a contour
// m-sampled by the extractor, points 0, m, 2m, ...). Points whose neighbourhood is degenerate
// are skipped. Throws std::invalid_argument for a stride below 1 or invalid parameters.
BruteForceResult brute_force_search(const vision::ObjectDescription& object, const SearchParams& params,
                                    int stride = 1);

}  // namespace agarre::grasp
