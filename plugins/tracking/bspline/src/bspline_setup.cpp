#include "agarre/tracking/bspline_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "agarre/grasp/curvature.hpp"
#include "agarre/tracking/polyline_index.hpp"
#include "normal_correspondence.hpp"

namespace agarre::tracking {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int max_deletion_passes = 3;
// A control point may lie at most this many times the contour's largest offset from the
// span's chord, plus the slack (at least the desired accuracy), from that chord (2 for an exact
// quadratic arc).
constexpr double kBulgeTolerance = 4.0;
constexpr double kBulgeSlackPx = 2.0;

int wrap(int index, int n) { return ((index % n) + n) % n; }

// Distance from p to an open polyline of dense samples of a smooth curve: the nearest sample,
// then the two segments beside it (a third of the cost of trying every segment; the samples are
// a few pixels apart, so the nearest segment is one of those two).
double distance_to_samples(cv::Point2d p, std::span<const cv::Point2d> polyline) {
  std::size_t nearest = 0;
  double best2 = infinity;
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const cv::Point2d d = polyline[i] - p;
    const double d2 = d.dot(d);
    if (d2 < best2) best2 = d2, nearest = i;
  }
  for (const std::size_t first : {nearest - 1, nearest}) {
    if (first >= polyline.size() - 1) continue;  // before the first or after the last segment (wraps)
    const cv::Point2d a = polyline[first], ab = polyline[first + 1] - a;
    const double length2 = ab.dot(ab);
    if (length2 <= 0.0) continue;
    const double along = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
    const cv::Point2d d = p - (a + along * ab);
    best2 = std::min(best2, d.dot(d));
  }
  return std::sqrt(best2);
}

// Span j of the spline: its control point P_j (the middle one of the three that influence it)
// and the contour range [from, to] between its knots (wrapping), where it is split.
struct SpanError {
  double error_px = 0.0;
  int break_location = -1;  // contour index strictly inside the span's range, -1 if none
  double break_error_px = -1.0;
  double normal_error_px = 0.0;  // of the span's samples along their normals
  double distance_px = 0.0;      // of the contour points of its range from the spline
  bool delete_self = false;      // failure case 1: its control point
  bool delete_next = false;      // failure case 2: the next one
};

struct Span {
  int from = 0;
  int to = 0;
  cv::Point2d control;
  // Set when the span is new or its range changed: its error, and its neighbours' (a control
  // point shapes three spans), are measured again; the others keep theirs.
  bool changed = true;
  SpanError error;
};

struct Measurement {
  std::vector<int> delete_controls;  // failure cases 1 and 2
  double accuracy_px = 0.0;
  double normal_error_px = 0.0;
};

// A span's shape depends on its control point and the two beside it, and its contour points'
// distances are measured to it and its two neighbours: it is measured again when any span
// within this many of it changed.
constexpr int kInfluence = 2;
// The distance of a contour point is measured to the spline's polyline of this many samples per
// span, over its own span and the two beside it.
constexpr int kDistanceSamplesPerSpan = 16;
// The normal correspondences of a span are at least this far apart along it (px).
constexpr double kNormalSpacingPx = 1.0;

class Fitter {
 public:
  Fitter(const vision::Contour& contour, const SetupParams& params)
      : points_(contour.points), index_(points_), params_(params), n_(contour.point_count()) {
    tangent_half_ = std::max(2, static_cast<int>(std::lround(params.tangent_fraction * n_)));
    cv::Point2d low = points_.front(), high = points_.front();
    for (const cv::Point2d& p : points_) {
      low = {std::min(low.x, p.x), std::min(low.y, p.y)};
      high = {std::max(high.x, p.x), std::max(high.y, p.y)};
    }
    range_px_ = params.correspondence_range_fraction * std::hypot(high.x - low.x, high.y - low.y);
  }

  std::vector<Span> initial_spans(const vision::Contour& contour) const {
    std::vector<int> knots;
    for (const CharacteristicPoint& p : select_knots(characteristic_points(contour, params_.characteristic)))
      knots.push_back(p.index);
    std::sort(knots.begin(), knots.end());
    knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
    const int wanted = std::max(params_.min_initial_knots, ClosedBSpline::min_control_points());
    if (knots.empty()) knots.push_back(0);
    while (static_cast<int>(knots.size()) < wanted) insert_in_largest_gap(knots);
    split_turns_too_large(knots);
    std::vector<Span> spans(knots.size());
    for (std::size_t j = 0; j < knots.size(); ++j) {
      spans[j].from = knots[j];
      spans[j].to = knots[(j + 1) % knots.size()];
      spans[j].control = control_between(spans[j].from, spans[j].to);
    }
    return spans;
  }

  // The inside of the range between knots, from `from` (excluded) to `to` (excluded).
  bool strictly_inside(int index, const Span& span) const {
    const int offset = wrap(index - span.from, n_);
    return offset > 0 && offset < gap(span);
  }
  int gap(const Span& span) const {
    const int g = wrap(span.to - span.from, n_);
    return g == 0 ? n_ : g;
  }

  // Where the tangents at two knots meet, in front of the first and behind the second, no
  // farther from the chord's midpoint than the chord is long (a turn of up to about 90
  // degrees); nullopt otherwise (parallel tangents, an S-bend, a turn too large for one span).
  std::optional<cv::Point2d> tangent_intersection(int a, int b) const {
    const cv::Point2d ta = tangent(a), tb = tangent(b);
    double lambda = 0.0, mu = 0.0;
    if (!intersect_lines(points_[a], ta, points_[b], tb, lambda, mu) || lambda < 0.0 || mu > 0.0) return std::nullopt;
    const cv::Point2d meeting = points_[a] + lambda * ta;
    const cv::Point2d chord = points_[b] - points_[a];
    const cv::Point2d from_middle = meeting - 0.5 * (points_[a] + points_[b]);
    if (from_middle.dot(from_middle) > chord.dot(chord)) return std::nullopt;
    // A quadratic span bulges from its chord by half as much as its control point does, so
    // the control point's offset must agree with the contour's: the tangents at the two
    // corners of a straight edge (chords p_{i-h} p_{i+h} across each corner) meet far outside
    // it, and the refinement cannot recover from such a span (each split was deleted again by
    // the failure cases). Departure: §4.4.2 takes every intersection.
    const double offset = distance_to_line(meeting, points_[a], points_[b]);
    const double slack = std::max(kBulgeSlackPx, params_.accuracy_px);
    if (offset > kBulgeTolerance * max_offset_from_chord(a, b) + slack) return std::nullopt;
    return meeting;
  }

  // Largest distance of the contour points from a (excluded) to b (excluded) to the line a b.
  double max_offset_from_chord(int a, int b) const {
    double worst = 0.0;
    for (int i = wrap(a + 1, n_); i != b; i = wrap(i + 1, n_))
      worst = std::max(worst, distance_to_line(points_[i], points_[a], points_[b]));
    return worst;
  }

  static double distance_to_line(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
    const cv::Point2d ab = b - a;
    const double length = std::hypot(ab.x, ab.y);
    if (length == 0.0) return std::hypot(p.x - a.x, p.y - a.y);
    return std::abs(ab.x * (p.y - a.y) - ab.y * (p.x - a.x)) / length;
  }

  // The control point of the span between two knots: the tangents' intersection, else the
  // chord's midpoint (exact for a straight piece; refinement splits the others).
  cv::Point2d control_between(int a, int b) const {
    return tangent_intersection(a, b).value_or(0.5 * (points_[a] + points_[b]));
  }

  // Measures the spans that changed since the last call (and their neighbours), then gathers
  // the whole spline's errors: after the first call a refinement iteration costs what its
  // splits changed, not the whole contour again.
  Measurement measure(std::vector<Span>& spans) const {
    const ClosedBSpline spline(controls(spans));
    const int count = static_cast<int>(spans.size());
    std::vector<char> dirty(spans.size(), 0);
    for (int j = 0; j < count; ++j)
      if (spans[j].changed)
        for (int k = -kInfluence; k <= kInfluence; ++k) dirty[wrap(j + k, count)] = 1;
    // Correspondences of the span starts, shared by consecutive spans.
    std::vector<NormalCorrespondence> starts(spans.size());
    for (int j = 0; j < count; ++j)
      if (dirty[j] || dirty[wrap(j - 1, count)])
        starts[j] = intersect_normal(index_, spline.point(j), spline.unit_normal(j), range_px_);
    // The spline's samples over each dirty span and the two beside it, evaluated once.
    std::vector<cv::Point2d> samples(static_cast<std::size_t>(count) * kDistanceSamplesPerSpan);
    std::vector<char> sampled(spans.size(), 0);
    for (int j = 0; j < count; ++j)
      if (dirty[j])
        for (int k = -1; k <= 1; ++k) {
          const int span = wrap(j + k, count);
          if (sampled[span]) continue;
          sampled[span] = 1;
          for (int i = 0; i < kDistanceSamplesPerSpan; ++i)
            samples[static_cast<std::size_t>(span) * kDistanceSamplesPerSpan + i] =
                spline.point(span + static_cast<double>(i) / kDistanceSamplesPerSpan);
        }
    std::vector<cv::Point2d> local(3 * kDistanceSamplesPerSpan + 1);
    for (int j = 0; j < count; ++j) {
      if (!dirty[j]) continue;
      for (int k = 0; k < 3; ++k) {
        const auto from = samples.begin() + static_cast<long>(wrap(j - 1 + k, count)) * kDistanceSamplesPerSpan;
        std::copy(from, from + kDistanceSamplesPerSpan, local.begin() + k * kDistanceSamplesPerSpan);
      }
      local.back() = samples[static_cast<std::size_t>(wrap(j + 2, count)) * kDistanceSamplesPerSpan];
      if (!sampled[wrap(j + 2, count)]) local.back() = spline.point(j + 2);
      spans[j].error = measure_span(spline, spans[j], j, starts[j], starts[(j + 1) % count], local);
    }
    Measurement m;
    for (int j = 0; j < count; ++j) {
      Span& span = spans[j];
      span.changed = false;
      if (span.error.delete_self) m.delete_controls.push_back(j);
      if (span.error.delete_next) m.delete_controls.push_back((j + 1) % count);
      m.accuracy_px = std::max(m.accuracy_px, span.error.distance_px);
      m.normal_error_px = std::max(m.normal_error_px, span.error.normal_error_px);
    }
    std::sort(m.delete_controls.begin(), m.delete_controls.end());
    m.delete_controls.erase(std::unique(m.delete_controls.begin(), m.delete_controls.end()), m.delete_controls.end());
    return m;
  }

  // `local`: the spline's samples from span j - 1 to the start of span j + 2.
  SpanError measure_span(const ClosedBSpline& spline, const Span& span, int j, const NormalCorrespondence& start,
                         const NormalCorrespondence& end, std::span<const cv::Point2d> local) const {
    SpanError error;
    if (!start.found || normals_cross_first(spline, j, start, end))
      error.delete_self = true;  // case 1: the second of the three control points
    else if (!end.found)
      error.delete_next = true;  // case 2: the third
    const int per_span = normal_samples(spline, j);
    for (int i = 0; i < per_span; ++i) {
      const double t = j + static_cast<double>(i) / per_span;
      const NormalCorrespondence c =
          i == 0 ? start : intersect_normal(index_, spline.point(t), spline.unit_normal(t), range_px_);
      const double e = c.found ? std::abs(c.signed_distance) : infinity;
      error.error_px = std::max(error.error_px, e);
      error.normal_error_px = std::max(error.normal_error_px, e);
      if (c.found) consider_break(error, span, c.contour_index, e);
    }
    // The span's contour points against the spline around it (its span and the two beside it).
    for (int d = 0; d <= gap(span); ++d) {
      const int p = wrap(span.from + d, n_);
      const double distance = distance_to_samples(points_[p], local);
      error.error_px = std::max(error.error_px, distance);
      error.distance_px = std::max(error.distance_px, distance);
      // A knot far from the spline is pulled in by a new knot next to it: the new control
      // point lies on the knot's tangent, near the knot.
      const int inward = std::max(1, gap(span) / 4);
      const int candidate = d == 0 ? wrap(p + inward, n_) : d == gap(span) ? wrap(p - inward, n_) : p;
      consider_break(error, span, candidate, distance);
    }
    return error;
  }

  // The span's normal samples: samples_per_span, fewer on a short span, so that they stay at
  // least kNormalSpacingPx apart along it (the span is no longer than half its two control
  // legs). The spans of a refined jagged outline are a few pixels long, and eight normals on
  // each (0.4 px apart) were a third of a set-up's cost.
  int normal_samples(const ClosedBSpline& spline, int j) const {
    const std::vector<cv::Point2d>& controls = spline.control_points();
    const int count = spline.span_count();
    const cv::Point2d here = controls[static_cast<std::size_t>(j)];
    const double bound = 0.5 * (cv::norm(here - controls[static_cast<std::size_t>(wrap(j - 1, count))]) +
                                cv::norm(controls[static_cast<std::size_t>(wrap(j + 1, count))] - here));
    return std::clamp(static_cast<int>(std::ceil(bound / kNormalSpacingPx)), 1, params_.samples_per_span);
  }

  // Replaces every span whose error exceeds the accuracy by two spans meeting at its break
  // location; returns how many were split.
  int split(std::vector<Span>& spans) const {
    std::vector<Span> refined;
    int splits = 0;
    for (std::size_t j = 0; j < spans.size(); ++j) {
      const Span& span = spans[j];
      const SpanError& error = span.error;
      int at = error.break_location;
      if (error.error_px > params_.accuracy_px && at < 0 && gap(span) >= 2) at = wrap(span.from + gap(span) / 2, n_);
      if (error.error_px <= params_.accuracy_px || at < 0) {
        refined.push_back(span);
        continue;
      }
      refined.push_back({span.from, at, control_between(span.from, at), true, {}});
      refined.push_back({at, span.to, control_between(at, span.to), true, {}});
      ++splits;
    }
    spans = std::move(refined);
    return splits;
  }

  // Deletes the control points of the failure cases (from the highest index, so that the
  // indices still to delete stay valid); the next span takes over the deleted span's range.
  int remove(std::vector<Span>& spans, const std::vector<int>& indices) const {
    int removed = 0;
    for (auto it = indices.rbegin(); it != indices.rend(); ++it) {
      if (static_cast<int>(spans.size()) <= ClosedBSpline::min_control_points()) break;
      const int j = *it;
      const int next = (j + 1) % static_cast<int>(spans.size());
      spans[next].from = spans[j].from;
      spans[next].changed = true;  // its range grew, and the spline around it changed
      spans.erase(spans.begin() + j);
      ++removed;
    }
    return removed;
  }

  static std::vector<cv::Point2d> controls(const std::vector<Span>& spans) {
    std::vector<cv::Point2d> points;
    for (const Span& span : spans) points.push_back(span.control);
    return points;
  }

 private:
  cv::Point2d tangent(int i) const {
    const cv::Point2d chord = points_[wrap(i + tangent_half_, n_)] - points_[wrap(i - tangent_half_, n_)];
    const double norm = std::hypot(chord.x, chord.y);
    return norm > 0.0 ? chord / norm : cv::Point2d(1.0, 0.0);
  }

  // A knot in the middle of every piece whose tangents do not give a control point, until they
  // all do (or the piece is a few points long).
  void split_turns_too_large(std::vector<int>& knots) const {
    constexpr int min_gap = 8;
    for (std::size_t j = 0; j < knots.size();) {
      const int from = knots[j], to = knots[(j + 1) % knots.size()];
      const int g = wrap(to - from, n_) == 0 ? n_ : wrap(to - from, n_);
      if (g >= min_gap && !tangent_intersection(from, to)) {
        knots.insert(knots.begin() + static_cast<long>(j) + 1, wrap(from + g / 2, n_));
        continue;  // check the first half again
      }
      ++j;
    }
    std::sort(knots.begin(), knots.end());
  }

  void insert_in_largest_gap(std::vector<int>& knots) const {
    std::size_t widest = 0;
    int widest_gap = -1;
    for (std::size_t j = 0; j < knots.size(); ++j) {
      int g = wrap(knots[(j + 1) % knots.size()] - knots[j], n_);
      if (g == 0) g = n_;
      if (g > widest_gap) widest_gap = g, widest = j;
    }
    knots.insert(knots.begin() + static_cast<long>(widest) + 1, wrap(knots[widest] + widest_gap / 2, n_));
    std::sort(knots.begin(), knots.end());
  }

  // Case 1, second part: the normals at both ends of the span meet each other before either
  // reaches the contour (the span folds over itself).
  bool normals_cross_first(const ClosedBSpline& spline, int j, const NormalCorrespondence& start,
                           const NormalCorrespondence& end) const {
    if (!start.found || !end.found) return false;
    double lambda = 0.0, mu = 0.0;
    if (!intersect_lines(spline.point(j), spline.unit_normal(j), spline.point(j + 1), spline.unit_normal(j + 1), lambda,
                         mu))
      return false;
    return lambda * start.signed_distance > 0.0 && std::abs(lambda) < std::abs(start.signed_distance) &&
           mu * end.signed_distance > 0.0 && std::abs(mu) < std::abs(end.signed_distance);
  }

  void consider_break(SpanError& error, const Span& span, int index, double e) const {
    if (strictly_inside(index, span) && e > error.break_error_px)
      error.break_location = index, error.break_error_px = e;
  }

  const std::vector<cv::Point2d>& points_;
  const PolylineIndex index_;  // of the contour: where the spline's normals cross it
  const SetupParams& params_;
  int n_ = 0;
  int tangent_half_ = 2;
  double range_px_ = 0.0;
};

}  // namespace

std::optional<std::string> validate(const SetupParams& params) {
  if (!(params.accuracy_px > 0.0)) return "accuracy_px must be > 0 px";
  if (params.max_iterations < 0) return "max_iterations must be >= 0";
  if (params.min_initial_knots < ClosedBSpline::min_control_points()) return "min_initial_knots must be >= 3";
  if (!(params.tangent_fraction > 0.0 && params.tangent_fraction < 0.25))
    return "tangent_fraction must be in (0, 0.25)";
  if (!(params.correspondence_range_fraction > 0.0)) return "correspondence_range_fraction must be > 0";
  if (params.samples_per_span < 1) return "samples_per_span must be >= 1";
  if (!(params.characteristic.k_fraction > 0.0 && params.characteristic.k_fraction < 0.25))
    return "characteristic.k_fraction must be in (0, 0.25)";
  if (!(params.characteristic.min_turn_deg >= 0.0 && params.characteristic.min_turn_deg < 180.0))
    return "characteristic.min_turn_deg must be in [0, 180) degrees";
  if (!(params.characteristic.min_prominence_deg >= 0.0 && params.characteristic.min_prominence_deg < 180.0))
    return "characteristic.min_prominence_deg must be in [0, 180) degrees";
  return std::nullopt;
}

double max_distance_to_spline(const std::vector<cv::Point2d>& points, const ClosedBSpline& spline,
                              int samples_per_span) {
  std::vector<cv::Point2d> polyline;
  spline.sample(samples_per_span * spline.span_count(), polyline);
  const PolylineIndex index(polyline);
  double worst = 0.0;
  for (const cv::Point2d& p : points) worst = std::max(worst, index.nearest(p).distance);
  return worst;
}

double distances_to_spline(const std::vector<cv::Point2d>& points, const ClosedBSpline& spline,
                           std::vector<double>& distances, double spacing_px, int max_samples_per_span) {
  // Span j runs between the midpoints of P_{j-1} P_j and P_j P_{j+1} with P_j as its Bezier
  // control point, so it is no longer than half of those two legs.
  const std::vector<cv::Point2d>& controls = spline.control_points();
  const int count = spline.span_count();
  std::vector<cv::Point2d> polyline;
  polyline.reserve(points.size() + static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    const cv::Point2d before = controls[static_cast<std::size_t>((j + count - 1) % count)];
    const cv::Point2d here = controls[static_cast<std::size_t>(j)];
    const cv::Point2d after = controls[static_cast<std::size_t>((j + 1) % count)];
    const double bound = 0.5 * (cv::norm(here - before) + cv::norm(after - here));
    const int samples = std::clamp(static_cast<int>(std::ceil(bound / spacing_px)), 1, max_samples_per_span);
    for (int i = 0; i < samples; ++i) polyline.push_back(spline.point(j + static_cast<double>(i) / samples));
  }
  const PolylineIndex index(polyline);
  distances.resize(points.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    distances[i] = index.nearest(points[i]).distance;
    worst = std::max(worst, distances[i]);
  }
  return worst;
}

namespace {

// Why the contour or the parameters cannot be set up; empty when they can.
std::string setup_problem(const vision::Contour& contour, const SetupParams& params) {
  if (const auto problem = validate(params)) return "invalid B-spline set-up parameter: " + *problem;
  const int k = k_for(contour.point_count(), params.characteristic);
  const int needed = std::max(grasp::min_points_for_k(k), 4 * params.min_initial_knots);
  if (contour.point_count() < needed)
    return "the contour has " + std::to_string(contour.point_count()) + " points; the B-spline set-up needs at least " +
           std::to_string(needed);
  return {};
}

// The refinement loop of §4.4.2 from `spans`, into `result`.
void refine(const Fitter& fitter, std::vector<Span> spans, const SetupParams& params, SetupResult& result) {
  result.initial_control_points = static_cast<int>(spans.size());
  Measurement m = fitter.measure(spans);
  const auto reached = [&](const Measurement& now) {
    return std::max(now.accuracy_px, now.normal_error_px) <= params.accuracy_px;
  };
  while (!reached(m) && result.iterations < params.max_iterations) {
    // The failure cases first: a span without correspondences has no break location. A few
    // passes, since a deletion can expose the next failure.
    for (int pass = 0; pass < max_deletion_passes && !m.delete_controls.empty(); ++pass) {
      const int removed = fitter.remove(spans, m.delete_controls);
      if (removed == 0) break;
      result.deleted_control_points += removed;
      m = fitter.measure(spans);
    }
    if (reached(m) || fitter.split(spans) == 0) break;  // nothing left to split: the contour's resolution
    ++result.iterations;
    m = fitter.measure(spans);
  }
  result.spline = ClosedBSpline(Fitter::controls(spans));
  for (const Span& span : spans) result.knots.push_back(span.from);
  result.accuracy_px = m.accuracy_px;
  result.normal_error_px = m.normal_error_px;
  result.accuracy_reached = reached(m);
  result.ok = true;
}

}  // namespace

SetupResult set_up_bspline(const vision::Contour& contour, const SetupParams& params) {
  SetupResult result;
  result.reason = setup_problem(contour, params);
  if (!result.reason.empty()) return result;
  const Fitter fitter(contour, params);
  refine(fitter, fitter.initial_spans(contour), params, result);
  return result;
}

namespace {

// A carried spline's knots may fall out of order where the contour changed (a leg of a jagged
// outline now nearer another's spans): those are dropped, as long as they are this fraction
// of the spans at most; beyond it the spline does not follow the contour.
constexpr double kMaxDroppedKnotFraction = 0.1;

// The longest run of `offsets` (each in [0, n)) that increases strictly, as indices into it,
// in order (patience sorting: O(m log m)).
std::vector<std::size_t> longest_increasing(const std::vector<int>& offsets) {
  std::vector<std::size_t> tails;                       // index of the smallest tail per length
  std::vector<std::size_t> previous(offsets.size(), 0);  // the element before each in its run
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const auto at = std::lower_bound(tails.begin(), tails.end(), offsets[i],
                                     [&](std::size_t t, int value) { return offsets[t] < value; });
    if (at != tails.begin()) previous[i] = *(at - 1);
    if (at == tails.end()) tails.push_back(i);
    else *at = i;
  }
  std::vector<std::size_t> run(tails.size());
  std::size_t k = tails.empty() ? 0 : tails.back();
  for (std::size_t r = run.size(); r-- > 0;) run[r] = k, k = previous[k];
  return run;
}

// The spans of `initial` on `contour` for its refinement: span j keeps the initial control point
// P_j; its knot is the contour point nearest to where the span starts. The knots must run once
// round the contour, in order: the few that do not are dropped, with their control points.
// Spans shorter than a contour point (two knots on the same point) are dropped too: the
// refinement splits again wherever that leaves the spline too far. A span is `changed` when a
// control point beside it was dropped (the spline differs from `initial` there). Empty, with
// `reason` set, when the spline cannot be refined.
std::vector<Span> carried_spans(const vision::Contour& contour, const ClosedBSpline& initial, std::string& reason) {
  if (initial.control_point_count() < ClosedBSpline::min_control_points()) {
    reason = "the initial spline has fewer than 3 control points";
    return {};
  }
  const PolylineIndex index(contour.points);
  const int n = contour.point_count();
  const int m = initial.control_point_count();
  std::vector<int> knots(static_cast<std::size_t>(m));
  std::vector<std::size_t> distinct;  // the spans whose knot differs from the one before
  for (int j = 0; j < m; ++j) {
    const PolylineIndex::Nearest nearest = index.nearest(initial.point(j));
    knots[j] = nearest.along < 0.5 ? nearest.segment : (nearest.segment + 1) % n;
    if (distinct.empty() || knots[distinct.back()] != knots[j]) distinct.push_back(static_cast<std::size_t>(j));
  }
  if (distinct.size() > 1 && knots[distinct.back()] == knots[distinct.front()]) distinct.pop_back();
  std::vector<int> offsets;
  for (const std::size_t j : distinct) offsets.push_back(wrap(knots[j] - knots[distinct.front()], n));
  const std::vector<std::size_t> in_order = longest_increasing(offsets);
  const auto dropped = static_cast<double>(distinct.size() - in_order.size());
  if (dropped > kMaxDroppedKnotFraction * static_cast<double>(distinct.size())) {
    reason = "the initial spline's spans do not follow the contour in order";
    return {};
  }
  if (in_order.size() < static_cast<std::size_t>(ClosedBSpline::min_control_points())) {
    reason = "the initial spline's spans start at fewer than 3 contour points";
    return {};
  }
  std::vector<std::size_t> kept;  // indices of `initial`'s control points
  for (const std::size_t k : in_order) kept.push_back(distinct[k]);
  std::vector<Span> spans;
  const std::size_t count = kept.size(), total = static_cast<std::size_t>(m);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t j = kept[k], before = kept[(k + count - 1) % count], after = kept[(k + 1) % count];
    const bool dropped_beside = (before + 1) % total != j || (j + 1) % total != after;
    spans.push_back({knots[j], knots[after], initial.control_points()[j], dropped_beside, {}});
  }
  return spans;
}

}  // namespace

SetupResult refine_bspline(const vision::Contour& contour, const ClosedBSpline& initial, const SetupParams& params) {
  SetupResult result;
  result.reason = setup_problem(contour, params);
  if (!result.reason.empty()) return result;
  std::vector<Span> spans = carried_spans(contour, initial, result.reason);
  if (spans.empty()) return result;
  for (Span& span : spans) span.changed = true;
  refine(Fitter(contour, params), std::move(spans), params, result);
  return result;
}

SetupResult repair_bspline(const vision::Contour& contour, const ClosedBSpline& initial,
                           const std::vector<double>& distances, double tolerance_px, const SetupParams& params) {
  SetupResult result;
  result.reason = setup_problem(contour, params);
  if (!result.reason.empty()) return result;
  if (distances.size() != contour.points.size()) {
    result.reason = "one distance per contour point is needed";
    return result;
  }
  std::vector<Span> spans = carried_spans(contour, initial, result.reason);
  if (spans.empty()) return result;
  // Only the spans with a point beyond the tolerance start as changed (measure() adds the
  // spans they influence); the error of the others stays zero, and their points' distances
  // are the ones given.
  const int n = contour.point_count();
  double kept = 0.0;
  for (Span& span : spans) {
    const int gap = ((span.to - span.from) % n + n) % n;
    double worst = 0.0;
    for (int d = 0; d <= (gap == 0 ? n : gap); ++d)
      worst = std::max(worst, distances[static_cast<std::size_t>((span.from + d) % n)]);
    span.changed = span.changed || worst > tolerance_px;
    if (!span.changed) kept = std::max(kept, worst);
  }
  refine(Fitter(contour, params), std::move(spans), params, result);
  result.accuracy_px = std::max(result.accuracy_px, kept);
  return result;
}

}  // namespace agarre::tracking
