#include "agarre/vision/planar_view.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/projection.hpp"

namespace agarre::vision {
namespace {

constexpr double kRotationTolerance = 1e-9;

// The coverage at silhouette point (x, y), bilinearly interpolated between pixel centres, zero
// off the silhouette (cv::INTER_LINEAR with a constant zero border, in floating point).
float bilinear(const cv::Mat& coverage, double x, double y) {
  const double xf = std::floor(x), yf = std::floor(y);
  const int i = static_cast<int>(xf), j = static_cast<int>(yf);
  const auto at = [&](int ii, int jj) {
    return ii >= 0 && jj >= 0 && ii < coverage.cols && jj < coverage.rows ? coverage.at<float>(jj, ii) : 0.0f;
  };
  const double ax = x - xf, ay = y - yf;
  return static_cast<float>((1 - ay) * ((1 - ax) * at(i, j) + ax * at(i + 1, j)) +
                            ay * ((1 - ax) * at(i, j + 1) + ax * at(i + 1, j + 1)));
}

// The image pixels the silhouette can reach: the bounding box of its corners' images, one pixel wider.
cv::Rect image_footprint(const cv::Mat& coverage, const cv::Matx23d& m) {
  double lo_u = 1e300, lo_v = 1e300, hi_u = -1e300, hi_v = -1e300;
  for (double x : {-0.5, coverage.cols - 0.5})
    for (double y : {-0.5, coverage.rows - 0.5}) {
      const double u = m(0, 0) * x + m(0, 1) * y + m(0, 2), v = m(1, 0) * x + m(1, 1) * y + m(1, 2);
      lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
    }
  constexpr double kLimit = 1 << 30;  // keeps far-off objects within int
  const auto clamp = [&](double value) { return static_cast<int>(std::clamp(value, -kLimit, kLimit)); };
  const cv::Point top_left(clamp(std::floor(lo_u)) - 1, clamp(std::floor(lo_v)) - 1);
  const cv::Point bottom_right(clamp(std::ceil(hi_u)) + 2, clamp(std::ceil(hi_v)) + 2);
  return {top_left, bottom_right};
}

// Writes into `warped` (the window's view of a CV_32FC1 image) the coverage seen by each pixel of
// `window` under `image_from_silhouette`: each pixel centre mapped back to the silhouette and
// sampled bilinearly, which anti-aliases the edges. Only the silhouette's footprint is sampled;
// the rest of the window is zero. Allocates nothing (cv::warpAffine allocates working buffers on
// every call).
void warp_coverage(const cv::Mat& coverage, const cv::Matx23d& image_from_silhouette, const cv::Rect& window,
                   cv::Mat& warped) {
  warped = cv::Scalar(0);  // operator=, not setTo(): no scratch buffer
  const cv::Rect reached = image_footprint(coverage, image_from_silhouette) & window;
  if (reached.empty()) return;
  const cv::Matx23d& m = image_from_silhouette;
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  if (det == 0.0) return;
  // The inverse map: silhouette point = A^-1 (image point - t).
  const double ia = m(1, 1) / det, ib = -m(0, 1) / det, id = -m(1, 0) / det, ie = m(0, 0) / det;
  for (int v = reached.y; v < reached.br().y; ++v) {
    float* row = warped.ptr<float>(v - window.y);
    const double dv = v - m(1, 2);
    for (int u = reached.x; u < reached.br().x; ++u) {
      const double du = u - m(0, 2);
      row[u - window.x] = bilinear(coverage, ia * du + ib * dv, id * du + ie * dv);
    }
  }
}

// Gaussian noise into `noise` (CV_32FC1) in runs short enough for cv::RNG::fill to use its stack
// buffer: longer runs make it allocate on every call (measured with OpenCV 4.6: above 256 values).
void fill_gaussian(cv::RNG& rng, double sigma, cv::Mat& noise) {
  constexpr int kRun = 256;
  for (int v = 0; v < noise.rows; ++v)
    for (int u = 0; u < noise.cols; u += kRun) {
      cv::Mat run = noise(cv::Rect(u, v, std::min(kRun, noise.cols - u), 1));
      rng.fill(run, cv::RNG::NORMAL, 0.0, sigma);
    }
}

}  // namespace

std::vector<std::string> planar_view_problems(const StereoHead& head) {
  std::vector<std::string> problems = head.problems();
  const Eigen::Matrix3d r = head.right_from_left_or_ideal().rotation();
  if ((r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kRotationTolerance)
    problems.emplace_back(
        "the right camera is turned with respect to the left one (right_from_left has a rotation): a plane parallel "
        "to the left image plane is not parallel to the right one, and its view is not a similarity");
  return problems;
}

std::optional<cv::Matx23d> silhouette_to_image(const StereoHead& head, CameraSide side, const Silhouette& silhouette,
                                               const PlanarPose& pose, double depth_m) {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  // A silhouette pixel offset (du, dv) from the centroid is the point s_px R(theta) (du, dv) of the plane.
  const auto point_of = [&](double du, double dv) {
    const double ox = silhouette.pixel_size_m * du, oy = silhouette.pixel_size_m * dv;
    const Eigen::Vector3d in_left(pose.x_m + c * ox - s * oy, pose.y_m + s * ox + c * oy, depth_m);
    return project(head.camera(side), head.transfer(in_left, CameraSide::left, side));
  };
  const Projection origin = point_of(0, 0), along_u = point_of(1, 0), along_v = point_of(0, 1);
  if (!origin.has_pixel() || !along_u.has_pixel() || !along_v.has_pixel()) return std::nullopt;
  // Columns: the images of the silhouette's unit pixel steps; translation: the centroid's image.
  const double a = along_u.pixel.u_px - origin.pixel.u_px, b = along_v.pixel.u_px - origin.pixel.u_px;
  const double d = along_u.pixel.v_px - origin.pixel.v_px, e = along_v.pixel.v_px - origin.pixel.v_px;
  const cv::Point2d g = silhouette.centroid_px;
  return cv::Matx23d(a, b, origin.pixel.u_px - a * g.x - b * g.y,  //
                     d, e, origin.pixel.v_px - d * g.x - e * g.y);
}

cv::Point2d projected_centroid(const Silhouette& silhouette, const cv::Matx23d& m) {
  const cv::Point2d g = silhouette.centroid_px;
  return {m(0, 0) * g.x + m(0, 1) * g.y + m(0, 2), m(1, 0) * g.x + m(1, 1) * g.y + m(1, 2)};
}

PlanarViewRenderer::PlanarViewRenderer(const Silhouette& silhouette, cv::Size image_size, const Appearance& appearance)
    : size_(image_size),
      contrast_(appearance.object_grey - appearance.background_grey),
      noise_sigma_(appearance.noise_sigma) {
  silhouette.coverage.convertTo(coverage_, CV_32F, 1.0 / 255.0);
  // The illumination ramp is one row, repeated down the image.
  cv::Mat row(1, size_.width, CV_32FC1);
  for (int u = 0; u < size_.width; ++u) {
    const double across = size_.width > 1 ? static_cast<double>(u) / (size_.width - 1) - 0.5 : 0.0;
    row.at<float>(0, u) = static_cast<float>(appearance.background_grey + appearance.light_gradient * across);
  }
  cv::repeat(row, size_.height, 1, lit_background_);
  lit_background_.convertTo(lit_background_u8_, CV_8U);  // rounds and saturates
  warped_.create(size_, CV_32FC1);
  shaded_.create(size_, CV_32FC1);
  noise_.create(size_, CV_32FC1);
}

void PlanarViewRenderer::restore_background(cv::Mat& image) {
  if (image.data != last_image_ || image.size() != size_ || image.type() != CV_8UC1) {
    image.create(size_, CV_8UC1);
    lit_background_u8_.copyTo(image);
  } else if (!last_window_.empty()) {
    lit_background_u8_(last_window_).copyTo(image(last_window_));
  }
  last_image_ = image.data;
}

cv::Rect PlanarViewRenderer::render(const cv::Matx23d& silhouette_to_image, cv::Rect window, cv::RNG& rng,
                                    cv::Mat& image) {
  const cv::Rect all(cv::Point(0, 0), size_);
  const cv::Rect w = window.empty() ? all : (window & all);
  restore_background(image);
  last_window_ = w;
  if (w.empty()) return w;

  cv::Mat warped = warped_(w), shaded = shaded_(w), noise = noise_(w), out = image(w);
  warp_coverage(coverage_, silhouette_to_image, w, warped);
  cv::scaleAdd(warped, contrast_, lit_background_(w), shaded);  // background + contrast * coverage
  if (noise_sigma_ > 0.0) {
    fill_gaussian(rng, noise_sigma_, noise);
    cv::add(shaded, noise, shaded);
  }
  shaded.convertTo(out, CV_8U);  // rounds and saturates into the image's own window
  return w;
}

}  // namespace agarre::vision
