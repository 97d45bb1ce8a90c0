#include "noise_bank.hpp"

#include <opencv2/core.hpp>

#include "agarre/sim/sensor_model.hpp"

namespace agarre::sim::detail {

NoiseBank::NoiseBank(std::uint64_t seed, double sigma_grey, cv::Size image_size)
    : seed_(seed), sigma_(sigma_grey), size_(image_size) {
  // cv::RNG's own generator and normal distribution: the same numbers on every platform. The
  // bank's seed is the frame seed of an index no frame uses.
  cv::RNG rng(sensor_noise_seed(seed, ~std::uint64_t{0}, -1));
  const cv::Size bank_size(image_size.width + kMargin, image_size.height + kMargin);
  cv::Mat rounded;
  for (int i = 0; i < kImages; ++i) {
    noise_[i].create(bank_size, CV_32FC1);
    rng.fill(noise_[i], cv::RNG::NORMAL, 0.0, sigma_grey);
    noise_[i].convertTo(rounded, CV_16S);  // round to nearest, as the float path's final conversion
    rounded.convertTo(positive_[i], CV_8U);  // negatives saturate to 0
    cv::Mat(-rounded).convertTo(negative_[i], CV_8U);
  }
}

bool NoiseBank::made_for(std::uint64_t seed, double sigma_grey, cv::Size image_size) const {
  return seed == seed_ && sigma_grey == sigma_ && image_size == size_;
}

NoiseBank::Window NoiseBank::window(std::uint64_t seed, std::uint64_t frame_index, int camera_index) {
  const std::uint64_t h = sensor_noise_seed(seed, frame_index, camera_index);
  Window w;
  w.image = 2 * static_cast<int>(h % (kImages / 2)) + (camera_index & 1);  // the two cameras never share an image
  w.offset.x = static_cast<int>((h >> 16U) % kMargin);
  w.offset.y = static_cast<int>((h >> 32U) % kMargin);
  return w;
}

cv::Mat NoiseBank::noise(const Window& w) const { return noise_[w.image](rect(w)); }
cv::Mat NoiseBank::rounded_positive(const Window& w) const { return positive_[w.image](rect(w)); }
cv::Mat NoiseBank::rounded_negative(const Window& w) const { return negative_[w.image](rect(w)); }

}  // namespace agarre::sim::detail
