// One closed contour of an object in image space with its reference points, and the
// conversions between its two indexings (thesis §4.2.4 and §4.5).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace agarre::vision {

// Image coordinates, used throughout this library: u to the right, v down, in pixels, with
// (0, 0) the centre of the top-left pixel of the full image (never of a window).
//
// "Clockwise" means clockwise as seen on the screen. Because v points down, a clockwise
// polygon has a POSITIVE shoelace sum  sum_i (u_i v_{i+1} - u_{i+1} v_i) / 2  (signed_area):
// from the top-left corner of a square it first moves right (+u), then down (+v). Going
// clockwise along an external contour the object is on the right of the direction of travel;
// along a hole (also clockwise, thesis §4.2.4) the object is on the left.

// Position of a point relative to the reference points of its contour: the (Ref, Interp) part
// of the RRP coordinates of §4.5.
struct ReferencePosition {
  int ref = 0;     // Ref: index of the reference point at or before the point
  int interp = 0;  // Interp: number of contour points from that reference point to the point
  bool operator==(const ReferencePosition&) const = default;
};

// A closed contour. Points are the complete list (indexed by P, the location coordinate);
// the reference points (indexed by Ref) are a subset of them, given by their P, so that both
// indexings always describe the same points. Interpolated points (Interp > 0) are the contour
// points between two reference points, not their projection on the chord.
//
// Invariants kept by the extractor: points are clockwise (see above) and start at the
// contour's first pixel in raster order (top row, then leftmost); reference_indices is strictly
// increasing and within [0, points.size()). Points before the first reference point belong to
// the last one (the contour is closed).
struct Contour {
  bool internal = false;                // the border of a hole
  std::vector<cv::Point2d> points;      // (u, v) in pixels
  std::vector<int> reference_indices;   // P of each reference point

  int point_count() const { return static_cast<int>(points.size()); }
  int reference_count() const { return static_cast<int>(reference_indices.size()); }
  // Precondition: 0 <= ref < reference_count().
  const cv::Point2d& reference_point(int ref) const;
  // Points from reference point `ref` (included) to the next one (excluded): the valid Interp
  // values are 0 .. reference_span(ref) - 1. Precondition: 0 <= ref < reference_count().
  int reference_span(int ref) const;
};

// P -> (Ref, Interp); nullopt when P is outside the contour or the contour has no reference points.
std::optional<ReferencePosition> to_reference_position(const Contour& contour, int point);
// (Ref, Interp) -> P; nullopt when Ref is not a reference point or Interp is outside its span.
std::optional<int> to_point_index(const Contour& contour, ReferencePosition position);

// m-sampling (thesis §4.2.2, [157]): points 0, m, 2m, ... become the reference points.
// Precondition: m >= 1.
void set_m_samples(Contour& contour, int m);

// True when reference_indices satisfies the invariants above.
bool has_valid_references(const Contour& contour);

// Shoelace area of the closed polygon; positive when clockwise on the screen (see above).
double signed_area(std::span<const cv::Point2d> polygon);
double signed_area(std::span<const cv::Point> polygon);
inline bool is_clockwise(const Contour& contour) { return signed_area(contour.points) > 0.0; }

// Length of the closed polygon through all the points (the "full contour" length).
double closed_length(std::span<const cv::Point2d> polygon);
// Length of the closed polygon through the reference points only (the m-sampled estimate).
double reference_length(const Contour& contour);

}  // namespace agarre::vision
