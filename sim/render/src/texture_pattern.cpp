#include "texture_pattern.hpp"

#include <cmath>

#include "agarre/sim/material.hpp"

namespace agarre::sim {
namespace detail {
namespace {

// An integer hash with good avalanche (xor-shift-multiply): the same value on every machine,
// independent of floating-point rounding.
std::uint32_t mix_bits(std::uint32_t h) {
  h ^= h >> 16U;
  h *= 0x7feb352dU;
  h ^= h >> 15U;
  h *= 0x846ca68bU;
  h ^= h >> 16U;
  return h;
}

int wrap(std::int64_t c, int period) {
  const auto m = static_cast<int>(c % period);
  return m < 0 ? m + period : m;
}

// The random value of lattice point (cx, cy) after wrapping into [0, period)^2.
double lattice(std::int64_t cx, std::int64_t cy, int period) {
  const auto x = static_cast<std::uint32_t>(wrap(cx, period));
  const auto y = static_cast<std::uint32_t>(wrap(cy, period));
  const std::uint32_t h = mix_bits((x * 0x9e3779b1U) ^ mix_bits(y + 0x632be5abU));
  return static_cast<double>(h & 0xffffU) / 65535.0;
}

// One octave: the lattice values blended with the smoothstep weight 3f^2 - 2f^3.
double octave(double x, double y, int period) {
  const double ix = std::floor(x);
  const double iy = std::floor(y);
  const double fx = x - ix;
  const double fy = y - iy;
  const double sx = fx * fx * (3.0 - 2.0 * fx);
  const double sy = fy * fy * (3.0 - 2.0 * fy);
  const auto cx = static_cast<std::int64_t>(ix);
  const auto cy = static_cast<std::int64_t>(iy);
  const double bottom = lattice(cx, cy, period) + sx * (lattice(cx + 1, cy, period) - lattice(cx, cy, period));
  const double top = lattice(cx, cy + 1, period) + sx * (lattice(cx + 1, cy + 1, period) - lattice(cx, cy + 1, period));
  return bottom + sy * (top - bottom);
}

}  // namespace

double periodic_value_noise(double x, double y, int period) {
  // The second octave is shifted so that its lattice does not line up with the first's.
  return (2.0 * octave(x, y, period) + octave(2.0 * x + 17.3, 2.0 * y + 5.1, 2 * period)) / 3.0;
}

}  // namespace detail

double texture_pattern(const ProceduralTexture& texture, const Eigen::Vector2d& xy_m) {
  const Eigen::Vector2d p = (xy_m + texture.offset_m) / texture.scale_m;
  switch (texture.kind) {
    case TextureKind::none:
      return 1.0;
    case TextureKind::checker:
      return static_cast<double>((static_cast<std::int64_t>(std::floor(p.x())) +
                                  static_cast<std::int64_t>(std::floor(p.y()))) & 1);
    case TextureKind::value_noise:
      return detail::periodic_value_noise(p.x(), p.y(), kValueNoisePeriodCells);
  }
  return 1.0;
}

}  // namespace agarre::sim
