// Characteristic points of a closed contour from its k-cosine curvature, and the selection
// rules that keep the ones the B-spline initialisation needs (thesis §4.4.2, eq. 4.21).
#pragma once

#include <vector>

#include "agarre/vision/contour.hpp"

namespace agarre::tracking {

enum class CharacteristicType { convexity, concavity, inflexion };

struct CharacteristicPoint {
  int index = 0;  // P, the contour point
  CharacteristicType type = CharacteristicType::convexity;
};

struct CharacteristicParams {
  // k of the k-cosine as a fraction of the contour's points (§4.4.2: "a percentage of the
  // number of points"), at least 2 points.
  double k_fraction = 0.03;
  // |signed turn| (180 - k-cosine angle, degrees) below which a point is flat, not an extremum.
  double min_turn_deg = 12.0;
  // Two neighbouring extrema of the same kind count as one (the stronger) unless the turn
  // dips between them by at least this much (degrees): contour noise makes ripples on a
  // uniformly curved piece, which are no corners.
  double min_prominence_deg = 6.0;
};

// Signed turn of every point, degrees in (-180, 180): 180 minus the k-cosine angle (so 0 is
// straight), positive where the contour turns clockwise on the screen (a convexity of the
// region a clockwise contour encloses), negative in a concavity. Empty when the contour has
// fewer than 2k + 1 points.
std::vector<double> signed_turn_deg(const vision::Contour& contour, int k);

// k for a contour of `point_count` points.
int k_for(int point_count, const CharacteristicParams& params);

// Convexities (local maxima of the signed turn above min_turn_deg), concavities (local minima
// below -min_turn_deg), both at least min_prominence_deg above the dip separating them from
// their neighbour of the same kind, and inflexion points (the flattest point between a convexity and a
// concavity), in contour order.
std::vector<CharacteristicPoint> characteristic_points(const vision::Contour& contour,
                                                       const CharacteristicParams& params);

// The selection rules of §4.4.2: every convexity and inflexion point is kept; a concavity is
// kept only in a run of two or more consecutive concavities (a single one between two
// inflexion points is skipped: the inflexion points already describe that region).
std::vector<CharacteristicPoint> select_knots(const std::vector<CharacteristicPoint>& points);

}  // namespace agarre::tracking
