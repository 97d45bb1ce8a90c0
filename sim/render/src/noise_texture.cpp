#include "noise_texture.hpp"

#include <cmath>

#include "agarre/sim/material.hpp"
#include "texture_pattern.hpp"

namespace agarre::sim::detail {

std::vector<std::uint8_t> bake_value_noise() {
  const int size = kValueNoisePeriodCells * kNoiseTexelsPerCell;
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const double pattern = periodic_value_noise((i + 0.5) / kNoiseTexelsPerCell, (j + 0.5) / kNoiseTexelsPerCell,
                                                  kValueNoisePeriodCells);
      texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(size) + static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(std::lround(pattern * 255.0));
    }
  }
  return texels;
}

GLuint make_noise_texture(const GlFunctions& gl, std::string* error) {
  const std::vector<std::uint8_t> texels = bake_value_noise();
  const int size = kValueNoisePeriodCells * kNoiseTexelsPerCell;
  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, size, size, 0, GL_RED, GL_UNSIGNED_BYTE, texels.data());
  // Nearest texel, no mipmaps: llvmpipe filters in its texture unit with gathers, which cost
  // more than the hashing they replace (bilinear +2 ms, trilinear +4.5 ms per stereo pair over
  // the procedural shader; nearest -1.5 ms). At 32 texels per cell the step between texels is
  // below one grey level, and point sampling is what the procedural shader did.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (const GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    gl.DeleteTextures(1, &texture);
    *error = "uploading the value-noise texture failed (OpenGL error " + std::to_string(e) + ")";
    return 0;
  }
  return texture;
}

}  // namespace agarre::sim::detail
