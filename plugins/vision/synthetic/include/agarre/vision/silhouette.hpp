// The silhouette of a planar object at a metric scale: what the synthetic stereo sensor puts in
// front of the cameras. Built-in shapes (with and without holes) or a mask image file.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace agarre::vision {

// `coverage` holds, for each of its pixels, the part of the pixel covered by the object
// (0 = background, 255 = object, in between on anti-aliased edges). One coverage pixel is a
// square of side `pixel_size_m` on the object. Coordinates follow pixel.hpp: the centre of the
// top-left pixel is (0, 0).
struct Silhouette {
  cv::Mat coverage;                 // CV_8UC1, with a margin of empty pixels around the object
  double pixel_size_m = 0.0;
  cv::Point2d centroid_px;          // centroid of the coverage (grey-level moments), in its pixels
  double area_m2() const;           // area of the object: sum of coverage times pixel area
};

enum class BuiltinShape {
  ring,                 // a disk of diameter size_m with a concentric hole of half that diameter
  rectangle_with_hole,  // size_m x 0.6 size_m, an off-centre rectangular hole (so its pose has a sense)
  disk,                 // diameter size_m
};
// "ring", "rectangle_with_hole", "disk"; nullopt for any other name.
std::optional<BuiltinShape> builtin_shape_from_name(const std::string& name);

// The shape with its largest side `size_m`, sampled at `pixel_size_m` (anti-aliased edges).
Silhouette make_builtin_silhouette(BuiltinShape shape, double size_m, double pixel_size_m);

// The object of `mask` (non-zero pixels) cropped to its bounding box, scaled so that its largest
// side is `size_m` and resampled at `pixel_size_m`. nullopt when the mask has no object pixel.
std::optional<Silhouette> silhouette_from_mask(const cv::Mat& mask, double size_m, double pixel_size_m);

struct SilhouetteLoad {
  std::optional<Silhouette> silhouette;
  std::string error;  // why not, naming the file, when silhouette is empty
};
// Reads an image file (any format cv::imread reads; non-zero = object) as silhouette_from_mask.
SilhouetteLoad load_silhouette(const std::filesystem::path& file, double size_m, double pixel_size_m);

}  // namespace agarre::vision
