// The camera's sensor applied to a rendered grey image (issue 7 "Stereo head": optional Gaussian
// noise, blur and exposure changes): optics blur, then gain, then noise, then rounding and
// saturation to 8 bits, computed in float.
// Deterministic: an image's noise is a function of (seed, sigma, frame index, camera index)
// alone, so it never depends on which thread rendered it or in which order.
// The noise is pre-drawn: a bank of 8 Gaussian images (i.i.d. N(0, sigma^2) per pixel, 64
// pixels larger than the image each way) is drawn once per seed and sigma; each frame takes a
// window of one of them, the image and the offset chosen by a hash of (seed, frame, camera); the
// left camera (index 0, even) and the right (odd) use disjoint images. Within one image the
// noise is i.i.d. Gaussian as before. Across frames it is not independent in the strict sense:
// every frame is one of 4 x 64 x 64 = 16384 windows per camera, so two frames repeat their noise
// exactly with probability 1/16384, and two frames on the same bank image carry the same values
// shifted by the difference of their offsets (a translated copy, not fresh draws). Averaging
// frames therefore still reduces the noise (by the same sqrt(n) for n frames on different
// windows), but an algorithm that matched noise patterns between frames could find them.
#pragma once

#include <cstdint>
#include <memory>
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

// A mix (splitmix64) of the three numbers: it chooses a frame's window of the noise bank.
std::uint64_t sensor_noise_seed(std::uint64_t seed, std::uint64_t frame_index, int camera_index);

namespace detail {
class NoiseBank;
}

// What apply_sensor_effects keeps between frames: scratch space and the noise bank (drawn again
// only when the seed, sigma or image size changes). One per thread that applies effects.
struct SensorWorkspace {
  cv::Mat work;
  std::shared_ptr<const detail::NoiseBank> bank;
};

// Applies the effects in place to a CV_8UC1 image. Returns an empty string, or the sentence
// saying why nothing was done (invalid effects, wrong image type). `workspace` is kept by the
// caller so that nothing is drawn or allocated per frame; null: a temporary (drawing the whole
// bank, slow; the same bytes).
std::string apply_sensor_effects(const SensorEffects& effects, std::uint64_t frame_index, int camera_index,
                                 cv::Mat& grey, SensorWorkspace* workspace = nullptr);

}  // namespace agarre::sim
