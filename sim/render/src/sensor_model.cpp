#include "agarre/sim/sensor_model.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "noise_bank.hpp"

namespace agarre::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::vector<std::string> SensorEffects::problems() const {
  std::vector<std::string> out;
  if (!(std::isfinite(blur_sigma_px) && blur_sigma_px >= 0.0 && blur_sigma_px <= 50.0)) {
    out.push_back("blur_sigma_px must be in [0, 50], got " + number(blur_sigma_px));
  }
  if (!(std::isfinite(gain) && gain >= 0.0)) out.push_back("gain must be finite and >= 0, got " + number(gain));
  if (!(std::isfinite(noise_sigma_grey) && noise_sigma_grey >= 0.0)) {
    out.push_back("noise_sigma_grey must be finite and >= 0, got " + number(noise_sigma_grey));
  }
  return out;
}

std::uint64_t sensor_noise_seed(std::uint64_t seed, std::uint64_t frame_index, int camera_index) {
  return splitmix64(splitmix64(splitmix64(seed) ^ frame_index) ^ static_cast<std::uint64_t>(camera_index));
}

std::string apply_sensor_effects(const SensorEffects& effects, std::uint64_t frame_index, int camera_index,
                                 cv::Mat& grey, SensorWorkspace* workspace) {
  if (const auto problems = effects.problems(); !problems.empty()) {
    std::string out = "sensor effects: ";
    for (std::size_t i = 0; i < problems.size(); ++i) out += (i ? "; " : "") + problems[i];
    return out;
  }
  if (grey.type() != CV_8UC1 || grey.empty()) return "sensor effects need a non-empty CV_8UC1 image";
  if (effects.is_identity()) return {};
  SensorWorkspace local;
  SensorWorkspace& ws = workspace != nullptr ? *workspace : local;
  const bool noise = effects.noise_sigma_grey > 0.0;
  if (noise && !(ws.bank && ws.bank->made_for(effects.seed, effects.noise_sigma_grey, grey.size()))) {
    ws.bank = std::make_shared<const detail::NoiseBank>(effects.seed, effects.noise_sigma_grey, grey.size());
  }
  const detail::NoiseBank::Window window = detail::NoiseBank::window(effects.seed, frame_index, camera_index);
  if (effects.gain == 1.0 && effects.blur_sigma_px == 0.0) {
    // Whole grey levels plus noise: round(g + n) = g + round(n), added with 8-bit saturation.
    cv::add(grey, ws.bank->rounded_positive(window), grey);
    cv::subtract(grey, ws.bank->rounded_negative(window), grey);
    return {};
  }
  cv::Mat& f = ws.work;
  grey.convertTo(f, CV_32F, effects.gain);  // gain commutes with the (linear) blur
  if (effects.blur_sigma_px > 0.0) {
    cv::GaussianBlur(f, f, cv::Size(0, 0), effects.blur_sigma_px, effects.blur_sigma_px, cv::BORDER_REFLECT);
  }
  if (noise) cv::add(f, ws.bank->noise(window), f);
  f.convertTo(grey, CV_8U);  // rounds to nearest and saturates to [0, 255]
  return {};
}

}  // namespace agarre::sim
