#include "agarre/tracking/bspline_translator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "agarre/grasp/object_frame.hpp"
#include "agarre/tracking/curvature_matching.hpp"
#include "agarre/tracking/translation_steps.hpp"

namespace agarre::tracking {

namespace {

double anisotropy_of(const vision::ObjectDescription& object) {
  const double sum = object.moments.inertia_max + object.moments.inertia_min;
  return sum > 0.0 ? (object.moments.inertia_max - object.moments.inertia_min) / sum : 0.0;
}

// Angle in (-pi, pi].
double wrapped(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

void add_rotation(std::vector<double>& angles, double candidate) {
  candidate = wrapped(candidate);
  const bool known = std::any_of(angles.begin(), angles.end(),
                                 [&](double angle) { return std::abs(wrapped(angle - candidate)) < 0.17; });
  if (!known) angles.push_back(candidate);
}

// Rotations that align the two silhouettes' centroid-distance signatures (the distance of each
// of `count` arc-length samples to the centroid, over sqrt(area): invariant to the similarity):
// for the cyclic shifts that match best, the mean turn of the matched samples about the centroids.
void add_signature_rotations(const vision::ObjectDescription& from, const vision::ObjectDescription& to,
                             std::vector<double>& angles) {
  constexpr int count = 128;
  constexpr double tie_ratio = 1.5;
  constexpr std::size_t max_alignments = 3;
  std::vector<cv::Point2d> a, b;
  resample_closed(from.external().points, count, a);
  resample_closed(to.external().points, count, b);
  const auto signature = [](const std::vector<cv::Point2d>& samples, const vision::ObjectDescription& object) {
    std::vector<double> out(samples.size());
    const double unit = std::sqrt(object.moments.area_px2);
    for (std::size_t i = 0; i < samples.size(); ++i) out[i] = cv::norm(samples[i] - object.moments.centroid) / unit;
    return out;
  };
  const std::vector<int> shifts = cyclic_alignments(signature(a, from), signature(b, to), tie_ratio);
  for (std::size_t k = 0; k < std::min(shifts.size(), max_alignments); ++k) {
    double sin_sum = 0.0, cos_sum = 0.0;
    for (int i = 0; i < count; ++i) {
      const cv::Point2d u = a[static_cast<std::size_t>(i)] - from.moments.centroid;
      const cv::Point2d v = b[static_cast<std::size_t>((i + shifts[k]) % count)] - to.moments.centroid;
      const double turn = std::atan2(v.y, v.x) - std::atan2(u.y, u.x);
      sin_sum += std::sin(turn), cos_sum += std::cos(turn);
    }
    add_rotation(angles, std::atan2(sin_sum, cos_sum));
  }
}

// The rotations tried as the initial pose, smallest first: none (continuity), those aligning
// the centroid-distance signatures, and the turn of the inertia axis with either sign of it.
// Registration converges from within a few tens of degrees; these bring large turns (120 deg
// between two frames) within reach, for isotropic silhouettes too.
std::vector<double> initial_rotations(const vision::ObjectDescription& from, const vision::ObjectDescription& to,
                                      double min_anisotropy) {
  std::vector<double> angles{0.0};
  add_signature_rotations(from, to, angles);
  if (anisotropy_of(from) >= min_anisotropy && anisotropy_of(to) >= min_anisotropy) {
    const cv::Point2d a = grasp::object_frame(from).min_axis, b = grasp::object_frame(to).min_axis;
    const double turn = std::atan2(b.y, b.x) - std::atan2(a.y, a.x);
    add_rotation(angles, turn);
    add_rotation(angles, turn + std::numbers::pi);
  }
  std::sort(angles.begin(), angles.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
  return angles;
}

// A fit replaces one of a smaller rotation only when clearly better: the two fits of a symmetric
// silhouette differ by noise, and continuity is then the right choice.
constexpr double kClearlyBetter = 0.9;

// The spline is sampled this finely (px along it) to measure how far the contour is from it.
constexpr double kReuseCheckSpacingPx = 1.0;
// A tracked spline repaired to more than this times its set-up's control points per contour
// point is set up afresh: repairs only add control points, and one twice as dense as a set-up
// starts to follow the contour's pixel noise. (Per contour point: the contour grows as the
// camera approaches, and a set-up on it would have as many more. A spline's cost in a cycle does
// not grow with its control points: it is sampled by length or at fixed counts.)
constexpr double kMaxTrackedGrowth = 2.0;

// Lower is better: the residual, inflated when samples found no partner.
double fit_score(const RegistrationResult& fit) { return (fit.rms_residual_px + 0.05) / std::max(fit.inliers, 1); }

}  // namespace

void validate(const BSplineTranslationParams& params) {
  if (const auto invalid = validate(params.setup)) throw std::invalid_argument("B-spline translation: " + *invalid);
  if (const auto invalid = validate(params.registration))
    throw std::invalid_argument("B-spline translation: " + *invalid);
  if (params.sampling.samples < 3 || params.sampling.points_per_sample < 1)
    throw std::invalid_argument("B-spline translation: sampling.samples must be >= 3 and points_per_sample >= 1");
  if (!(params.max_setup_error_px > 0.0))
    throw std::invalid_argument("B-spline translation: max_setup_error_px must be > 0");
  if (!(params.accept_rms_residual_px > 0.0 && params.accept_inlier_fraction > 0.0 && params.accept_inlier_fraction <= 1.0))
    throw std::invalid_argument(
        "B-spline translation: accept_rms_residual_px must be > 0 and accept_inlier_fraction in (0, 1]");
  if (!(params.max_rms_residual_px > 0.0))
    throw std::invalid_argument("B-spline translation: max_rms_residual_px must be > 0");
  if (!(params.min_anisotropy >= 0.0 && params.min_anisotropy < 1.0))
    throw std::invalid_argument("B-spline translation: min_anisotropy must be in [0, 1)");
  if (params.cached_splines < 1 || params.cached_splines > 1000)
    throw std::invalid_argument("B-spline translation: cached_splines must be in [1, 1000]");
  if (!(params.reuse_max_error_px >= 0.0 && std::isfinite(params.reuse_max_error_px)))
    throw std::invalid_argument("B-spline translation: reuse_max_error_px must be >= 0 px (0: no reuse)");
}

BSplineTranslator::BSplineTranslator(BSplineTranslationParams params, std::shared_ptr<SplineCache> cache)
    : params_(std::move(params)), cache_(std::move(cache)) {
  validate(params_);
  if (!cache_) cache_ = std::make_shared<SplineCache>(params_.cached_splines);
}

std::optional<BSplineTranslator::Carried> BSplineTranslator::registered_newest(
    const vision::ObjectDescription& object) const {
  const auto newest = cache_->newest();
  if (!newest || params_.reuse_max_error_px <= 0.0) return std::nullopt;
  // Consecutive frames: centroid onto centroid, scale from the areas, no turn.
  const CachedSpline& last = *newest;
  Carried carried{last.spline, last.set_up_density};
  const double scale = std::sqrt(object.moments.area_px2 / std::max(last.area_px2, 1e-9));
  const Similarity initial = Similarity::about(last.centroid, scale, 0.0, object.moments.centroid - last.centroid);
  carried.spline.transform(initial.linear(), initial.translation);
  const PolylineIndex contour(object.external().points);
  const RegistrationResult fit = register_to_contour(carried.spline, contour, params_.registration);
  if (!fit.ok || fit.rms_residual_px > params_.accept_rms_residual_px) return std::nullopt;
  return carried;
}

std::optional<BSplineTranslator::Carried> BSplineTranslator::fitted(const vision::ObjectDescription& object,
                                                                     Carried carried) const {
  if (params_.reuse_max_error_px <= 0.0) return std::nullopt;
  const vision::Contour& contour = object.external();
  std::vector<double> distances;
  const double worst = distances_to_spline(contour.points, carried.spline, distances, kReuseCheckSpacingPx);
  if (worst <= params_.reuse_max_error_px) return carried;
  // Close, but the contour has changed somewhere (detail grows as the camera approaches): the
  // spans farther from it than the set-up's accuracy are refined to it, as a set-up would (a
  // local repair, whose cost follows the change, not the contour), until the spline is too much
  // denser than its set-up: then it is set up afresh, without repairing it first. A repair may
  // overshoot the density (the spline is set up afresh the next time it no longer fits: a repair
  // and a set-up in the same cycle cost more than either), and one that leaves some span farther
  // than reuse_max_error_px but within max_setup_error_px (the bound a set-up is accepted at) is
  // kept: the next translation from the next object finds that span off again and goes on
  // refining it, so that a refinement too long for one cycle is spread over a few.
  const double density = carried.spline.control_point_count() / static_cast<double>(contour.point_count());
  if (density > kMaxTrackedGrowth * carried.set_up_density) return std::nullopt;
  SetupResult repaired = repair_bspline(contour, carried.spline, distances, params_.setup.accuracy_px, params_.setup);
  if (!repaired.ok || repaired.accuracy_px > params_.max_setup_error_px) return std::nullopt;
  carried.spline = std::move(repaired.spline);
  return carried;
}

std::shared_ptr<const CachedSpline> BSplineTranslator::remember(const vision::ObjectDescription& object,
                                                                ClosedBSpline spline, double set_up_density,
                                                                bool checked) {
  // Only a checked spline carries RRP coordinates; a registered one is sampled once checked.
  vision::Contour sampled = checked ? sampled_contour(spline, params_.sampling) : vision::Contour{};
  const bool set_up = set_up_density == 0.0;
  const double lineage =
      set_up ? spline.control_point_count() / static_cast<double>(object.external().point_count()) : set_up_density;
  return cache_->insert({object.external().points, object.moments.centroid, object.moments.area_px2, std::move(spline),
                         std::move(sampled), set_up, checked, lineage});
}

std::shared_ptr<const CachedSpline> BSplineTranslator::spline_for(const vision::ObjectDescription& object,
                                                                  std::string& reason) {
  const auto cached = cache_->find(object.external().points);
  if (cached && cached->checked) return cached;
  // A spline a translation registered onto this object, else the newest one carried onto it.
  std::optional<Carried> carried;
  if (cached && params_.reuse_max_error_px > 0.0)
    carried = Carried{cached->spline, cached->set_up_density};
  else
    carried = registered_newest(object);
  if (carried) carried = fitted(object, std::move(*carried));
  if (carried) return remember(object, std::move(carried->spline), carried->set_up_density);
  if (auto refused = cache_->refusal(object.external().points)) {
    reason = std::move(*refused);
    return nullptr;
  }
  SetupResult setup = set_up_bspline(object.external(), params_.setup);
  if (!setup.ok) {
    reason = "no B-spline could be set up on the old contour: " + setup.reason;
  } else if (setup.accuracy_px > params_.max_setup_error_px) {
    std::ostringstream why;
    why << "the B-spline set up on the old contour stays " << setup.accuracy_px << " px from it after "
        << setup.iterations << " iterations (> max_setup_error_px " << params_.max_setup_error_px
        << "): grasp points carried on it would be as wrong";
    reason = why.str();
  } else {
    return remember(object, std::move(setup.spline));
  }
  cache_->insert_refusal(object.external().points, reason);
  return nullptr;
}

TranslationResult BSplineTranslator::translate(const grasp::GraspDescription& grasp,
                                               const vision::ObjectDescription& object) {
  TranslationResult result;
  if (!usable_object(object, result)) return result;
  const vision::ObjectDescription& old_object = grasp.object();
  if (old_object.contours.empty() || old_object.external().points.empty()) {
    result.status = TranslationStatus::spline_failed;
    result.reason = "the grasp's object has no contour";
    return result;
  }
  std::string reason;
  const std::shared_ptr<const CachedSpline> before = spline_for(old_object, reason);
  if (!before) {
    result.status = TranslationStatus::spline_failed;
    result.reason = reason;
    return result;
  }
  const auto rrp1 = nearest_reference_position(before->sampled, grasp.point1());
  const auto rrp2 = nearest_reference_position(before->sampled, grasp.point2());
  if (!rrp1 || !rrp2) {
    result.status = TranslationStatus::spline_failed;
    result.reason = "the grasp points have no RRP coordinates on the spline's samples";
    return result;
  }

  // The initial pose: centroid onto centroid, scale from the areas, each proposed rotation; the
  // registration that fits best (the smallest rotation when fits are alike) is kept.
  const cv::Point2d c_old = old_object.moments.centroid, c_new = object.moments.centroid;
  const double scale = std::sqrt(object.moments.area_px2 / std::max(old_object.moments.area_px2, 1e-9));
  ClosedBSpline best;
  RegistrationResult best_fit;
  std::string failures;
  const auto fits_well = [&](const RegistrationResult& fit) {
    return fit.ok && fit.rms_residual_px <= params_.accept_rms_residual_px &&
           fit.inliers >= params_.accept_inlier_fraction * params_.registration.samples;
  };
  const PolylineIndex& new_contour = new_contours_.index_of(object.external().points);
  // "No rotation" comes first, and between frames it is mostly the answer: the other rotations
  // (signatures resampled, aligned and turned) are proposed only when it does not fit well.
  std::vector<double> angles{0.0};
  for (std::size_t k = 0; k < angles.size(); ++k) {
    ClosedBSpline moved = before->spline;
    const Similarity initial = Similarity::about(c_old, scale, angles[k], c_new - c_old);
    moved.transform(initial.linear(), initial.translation);
    const RegistrationResult fit = register_to_contour(moved, new_contour, params_.registration);
    if (!fit.ok) {
      failures = fit.reason;
    } else if (!best_fit.ok || fit_score(fit) < kClearlyBetter * fit_score(best_fit)) {
      best = std::move(moved), best_fit = fit;
    }
    if (fits_well(best_fit)) break;  // the smallest rotation that fits this well is the answer
    // Smallest first, so angles[0] is again the 0 just tried.
    if (k == 0) angles = initial_rotations(old_object, object, params_.min_anisotropy);
  }
  if (!best_fit.ok || best_fit.rms_residual_px > params_.max_rms_residual_px) {
    std::ostringstream why;
    if (best_fit.ok)
      why << "the spline does not fit the new contour by a similarity: RMS residual " << best_fit.rms_residual_px
          << " px > max_rms_residual_px " << params_.max_rms_residual_px << " (use the homography for views in perspective)";
    else
      why << "the spline could not be carried onto the new contour: " << failures;
    result.status = TranslationStatus::spline_failed;
    result.reason = why.str();
    return result;
  }
  const vision::Contour after = sampled_contour(best, params_.sampling);
  const auto p1 = point_of(after, *rrp1);
  const auto p2 = point_of(after, *rrp2);
  if (!p1 || !p2) {
    result.status = TranslationStatus::spline_failed;
    result.reason = "the grasp's RRP coordinates name no point on the moved spline";
    return result;
  }
  result.mapped1 = *p1;
  result.mapped2 = *p2;
  std::ostringstream note;
  note << "spline of " << best.control_point_count() << " control points (" << (before->set_up ? "set up" : "tracked")
       << " on the old object) fitted by " << best_fit.iterations << " iterations, RMS residual "
       << best_fit.rms_residual_px << " px";
  result.note = note.str();
  finish_translation(grasp, object, result);
  if (!result.ok()) return result;
  // The moved spline is the new object's, to be checked against it (and refined where it no
  // longer fits) only when a translation starts from this object: the next frame's translation
  // of this grasp finds it instead of carrying or setting up a spline again.
  if (best_fit.rms_residual_px <= params_.accept_rms_residual_px && !cache_->find(object.external().points))
    remember(object, best, before->set_up_density, /*checked=*/false);
  last_spline_ = std::move(best);
  return result;
}

}  // namespace agarre::tracking
