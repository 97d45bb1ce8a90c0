// How a simulated surface and its light look to the grey-level cameras (issue 7 "Stereo head":
// lighting, shading; scene variation: lighting level and direction, table texture contrast).
// Lambertian shading with a grey albedo, an optional procedural texture and an optional small
// Blinn-Phong highlight, under one directional light plus ambient light:
//   grey = exposure * (a (ambient + intensity max(0, n.l)) + intensity specular max(0, n.h)^shininess)
// where a is the albedo times the texture factor 1 - contrast (1 - pattern), pattern in [0, 1].
// Values above 1 saturate at 255 in the 8-bit image.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace agarre::sim {

enum class TextureKind {
  none,
  checker,      // squares of side scale_m, pattern 0 or 1
  value_noise,  // smooth value noise (two octaves) with cells of scale_m, pattern in [0, 1],
                // repeating every kValueNoisePeriodCells cells (1.9 m at the table's 3 cm)
};

// The value noise repeats after this many cells along x and y: the renderer bakes one period
// into a mipmapped texture once instead of hashing lattice points for every fragment.
inline constexpr int kValueNoisePeriodCells = 64;

// Which coordinates the pattern is a function of: (x, y) of the world or of the mesh. The
// pattern is planar: constant along z, so it suits the table top (world z = 0) and the top faces
// of extruded objects; vertical faces show it as stripes.
enum class TextureFrame { world, mesh };

struct ProceduralTexture {
  TextureKind kind = TextureKind::none;
  double contrast = 0.5;  // 0: uniform albedo; 1: pattern 0 is black
  double scale_m = 0.02;  // checker square side or noise cell size, > 0
  TextureFrame frame = TextureFrame::world;
  // Added to the coordinates before the pattern (a different table texture per seed).
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
};

// The pattern (0..1) the renderer draws at (x, y) of the texture's frame, in metres, before the
// texture's offset: ground truth for tests. The renderer samples value noise from a texture of
// 16 texels per cell (linear filtering), so its image differs from this by < 1/255.
double texture_pattern(const ProceduralTexture& texture, const Eigen::Vector2d& xy_m);

struct Material {
  double albedo = 0.5;  // grey reflectance, 0..1
  ProceduralTexture texture;
  double specular = 0.0;     // weight of the highlight, 0..1 (0: purely Lambertian)
  double shininess = 32.0;   // Blinn-Phong exponent, >= 1

  // Sentences naming each invalid field ("albedo must be in [0, 1], got 1.5"); empty when valid.
  std::vector<std::string> problems() const;
};

struct Lighting {
  // Direction in which the light travels, world frame (need not be unit; not zero): (0, 0, -1)
  // is a light straight above the table.
  Eigen::Vector3d direction = Eigen::Vector3d(0.3, 0.2, -1.0);
  double intensity = 0.8;    // >= 0
  double ambient = 0.2;      // >= 0
  double exposure = 1.0;     // gain on the rendered radiance before quantisation, > 0
  double background = 0.0;   // grey level (0..1) where no surface is seen

  std::vector<std::string> problems() const;
};

}  // namespace agarre::sim
