// Annotation layers of the data viewers (thesis §6.6): each function draws one kind of
// datum (objects, the selected object, the region of interest, a caption) onto a BGR image.
#pragma once

#include <span>
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "agarre/vision/object_description.hpp"

namespace agarre::vision {

// Colours are BGR. The defaults are chosen to stay apart on a grey camera image and from
// one another; docs/viewers.md has the legend.
struct DrawingStyle {
  cv::Scalar external_contour{0, 200, 0};      // green: an object's outline
  cv::Scalar hole_contour{255, 160, 0};        // light blue: the outline of a hole
  cv::Scalar border_object{0, 0, 255};         // red: outline of an object cut by the image or
                                               // window border (not fully observable)
  cv::Scalar reference_point{255, 255, 0};     // cyan: the m-sampled reference points
  cv::Scalar selected_object{0, 255, 255};     // yellow: the selected object's contours
  cv::Scalar centroid{255, 0, 255};            // magenta: the centroid cross
  cv::Scalar min_inertia_axis{0, 128, 255};    // orange: the minimum-inertia (major) axis
  cv::Scalar max_inertia_axis{255, 0, 128};    // violet: the maximum-inertia (minor) axis
  cv::Scalar bounding_box{200, 200, 200};      // light grey: the selected object's box
  cv::Scalar region_of_interest{255, 255, 255};  // white: the window being processed
  cv::Scalar caption_text{255, 255, 255};
  cv::Scalar caption_band{0, 0, 0};
  double caption_band_opacity = 0.6;  // 0: text only, 1: an opaque band
  double caption_font_scale = 0.45;   // of cv::FONT_HERSHEY_SIMPLEX (about 10 px high)

  int line_thickness_px = 1;      // contours, box, region of interest
  int selected_thickness_px = 2;  // the selected object's contours and axes
  double reference_point_radius_px = 1.5;
  double centroid_cross_half_px = 6.0;  // each arm of the x, turned 45 deg from the axes
  // Half-length of each axis line in standard deviations of the silhouette along it. 2
  // draws the semi-axes of the ellipse with the same second moments as the silhouette.
  double axis_half_length_sd = 2.0;
  bool draw_reference_points = true;
  bool draw_axes = true;
  bool draw_bounding_box = true;
};

// Converts an 8-bit grey, BGR or BGRA image to BGR into `bgr`, reusing its buffer when the
// size matches (a BGR input is copied). `bgr` may be a view into a larger image. Throws
// std::invalid_argument naming the type for any other image, or an empty one.
void to_colour(const cv::Mat& grey_or_bgr_or_bgra, cv::Mat& bgr);

// Every object's external contour (border_object colour when it touches the border) and
// holes, and, if style.draw_reference_points, the reference points as small dots.
// Coordinates are full-image pixels: `bgr` is the full image the objects were found in.
void draw_objects(cv::Mat& bgr, const ObjectList& objects, const DrawingStyle& style = {});

// The selected object, highlighted: thicker contours (with the reference points on top when
// style.draw_reference_points), bounding box, the minimum- and maximum-inertia axes through
// the centroid, each as long as axis_half_length_sd standard deviations of the silhouette
// along it (sqrt of the principal moment about the other axis over the area), and a centroid
// cross, an x turned 45 degrees from the axes so as not to hide them. When the axes are not
// defined (a disk, a square) that ellipse is a circle, and is drawn as one.
void draw_selected_object(cv::Mat& bgr, const ObjectDescription& object, const DrawingStyle& style = {});

// The window of the image meant to be processed (agarre::Image::roi); nothing when empty.
void draw_region_of_interest(cv::Mat& bgr, const cv::Rect& roi, const DrawingStyle& style = {});

// Text lines at the top-left corner on a translucent band (camera name, cycle and time,
// counts). Nothing when there are no lines.
void draw_caption(cv::Mat& bgr, std::span<const std::string> lines, const DrawingStyle& style = {});

}  // namespace agarre::vision
