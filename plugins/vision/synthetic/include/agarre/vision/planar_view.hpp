// The exact image of a planar object lying on a plane parallel to the image planes (thesis §4.1,
// eqs. 4.14-4.15): for such a plane the perspective projection is a similarity, so each camera's
// view is the silhouette warped by one affine map, rendered with uneven light and noise.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/silhouette.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

// Where the silhouette lies on the plane Z = depth of the left camera's frame (the head's frame):
// its centroid at (x, y, depth), turned by theta about Z (from X towards Y).
struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

struct Appearance {
  double object_grey = 200.0;
  double background_grey = 60.0;
  // Linear illumination change across the image: grey levels added from -g/2 at the left edge to
  // +g/2 at the right edge, on the object and the background alike (uneven light).
  double light_gradient = 0.0;
  double noise_sigma = 0.0;  // standard deviation of the Gaussian noise added to each pixel, grey levels
};

// Why `head` cannot be rendered exactly by planar views: its own problems, or a right camera
// turned with respect to the left one (the plane would not be parallel to its image plane).
std::vector<std::string> planar_view_problems(const StereoHead& head);

// The affine map from silhouette pixels to the image pixels of camera `side`, derived from the
// projection (eqs. 4.14-4.15) of the silhouette's centroid and of its two pixel axes; nullopt when
// the plane is behind that camera.
std::optional<cv::Matx23d> silhouette_to_image(const StereoHead& head, CameraSide side, const Silhouette& silhouette,
                                               const PlanarPose& pose, double depth_m);

// The image of the silhouette's centroid under the map: the ground-truth centroid of the
// projected silhouette (affine maps keep centroids).
cv::Point2d projected_centroid(const Silhouette& silhouette, const cv::Matx23d& silhouette_to_image);

// Renders one camera's view into a grey image (CV_8UC1), reusing its own buffers and the image's:
// after the first call, rendering allocates nothing.
class PlanarViewRenderer {
 public:
  PlanarViewRenderer(const Silhouette& silhouette, cv::Size image_size, const Appearance& appearance);

  // Renders only inside `window` (clipped to the image; empty = the whole image): the pixels
  // outside it hold the lit background without noise. Returns the window rendered.
  cv::Rect render(const cv::Matx23d& silhouette_to_image, cv::Rect window, cv::RNG& rng, cv::Mat& image);

  cv::Size image_size() const { return size_; }

 private:
  void restore_background(cv::Mat& image);

  cv::Mat coverage_;    // CV_32FC1, 0..1: the silhouette's coverage
  cv::Size size_;
  double contrast_;     // object_grey - background_grey
  double noise_sigma_;
  cv::Mat lit_background_;     // CV_32FC1: background grey plus the illumination ramp
  cv::Mat lit_background_u8_;  // the same, quantised: what lies outside the window
  cv::Mat warped_, shaded_, noise_;  // CV_32FC1 scratch of the image's size
  const uchar* last_image_ = nullptr;  // the image rendered last time, and its rendered window
  cv::Rect last_window_;
};

}  // namespace agarre::vision
