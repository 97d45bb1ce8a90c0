#include "agarre/sim/material.hpp"

#include <cmath>
#include <sstream>

namespace agarre::sim {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void check_range(std::vector<std::string>& problems, const char* name, double value, double low, double high) {
  if (!(std::isfinite(value) && value >= low && value <= high)) {
    problems.push_back(std::string(name) + " must be in [" + number(low) + ", " + number(high) + "], got " + number(value));
  }
}

void check_positive(std::vector<std::string>& problems, const char* name, double value, bool zero_allowed) {
  if (!(std::isfinite(value) && (zero_allowed ? value >= 0.0 : value > 0.0))) {
    problems.push_back(std::string(name) + (zero_allowed ? " must be finite and >= 0, got " : " must be finite and > 0, got ") +
                       number(value));
  }
}

}  // namespace

std::vector<std::string> Material::problems() const {
  std::vector<std::string> out;
  check_range(out, "albedo", albedo, 0.0, 1.0);
  check_range(out, "texture contrast", texture.contrast, 0.0, 1.0);
  check_positive(out, "texture scale_m", texture.scale_m, false);
  if (!texture.offset_m.allFinite()) out.push_back("texture offset_m must be finite");
  check_range(out, "specular", specular, 0.0, 1.0);
  if (!(std::isfinite(shininess) && shininess >= 1.0)) out.push_back("shininess must be finite and >= 1, got " + number(shininess));
  return out;
}

std::vector<std::string> Lighting::problems() const {
  std::vector<std::string> out;
  if (!direction.allFinite() || direction.norm() < 1e-12) out.push_back("light direction must be finite and non-zero");
  check_positive(out, "light intensity", intensity, true);
  check_positive(out, "ambient", ambient, true);
  check_positive(out, "exposure", exposure, false);
  check_range(out, "background", background, 0.0, 1.0);
  return out;
}

}  // namespace agarre::sim
