// Objects from silhouette images (thesis §1.2.1: the object is the extrusion of its projected
// silhouette): a binary image becomes a polygon with holes in metres.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

struct SilhouetteOptions {
  // The scale: give exactly one. longest_side_m sets the longer side of the object's pixel
  // bounding box to that length.
  double metres_per_pixel = 0.0;
  double longest_side_m = 0.0;
  double simplify_px = 1.0;        // Douglas–Peucker tolerance (cv::approxPolyDP); 0 keeps every contour point
  double min_hole_area_px = 20.0;  // smaller holes are dropped (noise)
};

struct SilhouetteShape {
  std::optional<PolygonWithHoles> shape;  // normalised, valid, in metres; set iff no error
  std::vector<std::string> errors;
  double metres_per_pixel = 0.0;  // the scale used
  double pixel_area = 0.0;        // object pixels of the chosen component (hole pixels not counted)
  int dropped_holes = 0;          // holes below min_hole_area_px, or that simplified away
};

// Non-zero pixels are the object, unless most of the image border is non-zero (then the image
// is inverted). The largest connected component is kept with its holes; contours run on the
// pixels' outer edges (half a pixel outside the boundary pixels' centres), so the polygon's area
// is the pixel count times the scale squared. x = column, y = -row (the image is not mirrored);
// the origin is the centre of the top-left pixel.
SilhouetteShape silhouette_to_polygon(const cv::Mat& image, const SilhouetteOptions& options);

// Reads the image (any format OpenCV reads, as grey levels) then silhouette_to_polygon(); errors
// name the file.
SilhouetteShape load_silhouette(const std::filesystem::path& image_file, const SilhouetteOptions& options);

}  // namespace agarre::sim
