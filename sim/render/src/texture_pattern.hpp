// The procedural patterns of material.hpp computed on the CPU, in cell units: the value noise
// (baked once into the renderer's texture, noise_texture.cpp) and the checker.
#pragma once

#include <cstdint>

namespace agarre::sim::detail {

// Two octaves of smooth value noise at (x, y) in cells, in [0, 1]; the first octave's lattice
// repeats every `period` cells, the second's (at twice the frequency) every 2 `period`, so the
// sum repeats every `period` cells.
double periodic_value_noise(double x, double y, int period);

}  // namespace agarre::sim::detail
