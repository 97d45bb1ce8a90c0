// The value-noise texture of material.hpp, baked once per renderer: one period
// (kValueNoisePeriodCells cells) at kNoiseTexelsPerCell texels per cell, R8 (4 MB), repeating,
// sampled at the nearest texel. One fetch replaces the 16 integer hashes per fragment of the
// procedural shader (noise_texture.cpp says why not filtered).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl_functions.hpp"

namespace agarre::sim::detail {

inline constexpr int kNoiseTexelsPerCell = 32;

// The texels, row-major, row j = y: pattern at texel centres ((i + 0.5) / kNoiseTexelsPerCell, ...).
std::vector<std::uint8_t> bake_value_noise();

// Makes the texture (bound to unit 0 afterwards); 0 and an error sentence on failure.
GLuint make_noise_texture(const GlFunctions& gl, std::string* error);

}  // namespace agarre::sim::detail
