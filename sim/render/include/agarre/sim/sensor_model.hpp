// The camera's sensor applied to a rendered grey image (issue 7 "Stereo head": optional Gaussian
// noise, blur and exposure changes): optics blur, then gain, then noise, then rounding and
// saturation to 8 bits, computed in float.
// Deterministic: the noise comes from a generator seeded from (seed, frame index, camera index)
// alone, so an image never depends on which thread rendered it or in which order.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace agarre::sim {

struct SensorEffects {
  double blur_sigma_px = 0.0;     // Gaussian blur (defocus, optics); 0: none
  double gain = 1.0;              // exposure change applied to the rendered grey levels; 1: none
  double noise_sigma_grey = 0.0;  // additive Gaussian noise, in grey levels (0..255); 0: none
  std::uint64_t seed = 0;

  bool is_identity() const { return blur_sigma_px == 0.0 && gain == 1.0 && noise_sigma_grey == 0.0; }
  // Sentences naming each invalid field; empty when valid.
  std::vector<std::string> problems() const;
};

// The generator seed of one image: a mix (splitmix64) of the three numbers.
std::uint64_t sensor_noise_seed(std::uint64_t seed, std::uint64_t frame_index, int camera_index);

// Applies the effects in place to a CV_8UC1 image. Returns an empty string, or the sentence
// saying why nothing was done (invalid effects, wrong image type). `work` is scratch space kept
// by the caller so that nothing is allocated per frame; null: a temporary.
std::string apply_sensor_effects(const SensorEffects& effects, std::uint64_t frame_index, int camera_index,
                                 cv::Mat& grey, cv::Mat* work = nullptr);

}  // namespace agarre::sim
