#include "agarre/sim/scene_variation.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace agarre::sim {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// A point uniform in the disk of radius r.
Eigen::Vector2d in_disk(SceneRandom& random, double r) {
  const double radius = r * std::sqrt(random.uniform());
  const double angle = random.uniform(0.0, 2.0 * std::numbers::pi);
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

// Tilts `direction` by `tilt` towards a random azimuth.
Eigen::Vector3d tilted(const Eigen::Vector3d& light, double tilt, SceneRandom& random) {
  const Eigen::Vector3d direction = light.normalized();  // AngleAxis needs a unit axis
  if (tilt <= 0.0) return direction;
  const Eigen::Vector3d any = std::abs(direction.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axis0 = direction.cross(any).normalized();
  const double azimuth = random.uniform(0.0, 2.0 * std::numbers::pi);
  const Eigen::Vector3d axis = Eigen::AngleAxisd(azimuth, direction) * axis0;
  return (Eigen::AngleAxisd(tilt, axis) * direction).normalized();
}

double draw(SceneRandom& random, const Eigen::Vector2d& range) {
  return range.x() == range.y() ? range.x() : random.uniform(range.x(), range.y());
}

}  // namespace

SceneRandom::SceneRandom(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

std::uint64_t SceneRandom::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double SceneRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
double SceneRandom::uniform(double low, double high) { return low + (high - low) * uniform(); }
int SceneRandom::whole(int low, int high) {
  if (high <= low) return low;
  return low + static_cast<int>(next() % static_cast<std::uint64_t>(high - low + 1));
}

VariedScene vary_scene(const Scene& scene, std::uint64_t seed, const BoundingRadius& bounding_radius) {
  VariedScene out{scene, {}};
  Scene& s = out.scene;
  const SceneVariation& v = scene.variation;
  s.variation = SceneVariation{};
  if (!v.any()) return out;
  SceneRandom random(seed);

  // Draws come in a fixed order, each whether or not it varies anything, so that adding a
  // variation to one field does not reshuffle the others.
  for (auto& o : s.objects) {
    o.xy_m += in_disk(random, v.position_m);
    o.yaw_rad += random.uniform(-v.yaw_rad, v.yaw_rad);
  }
  s.light.intensity = std::max(0.0, s.light.intensity + draw(random, v.light_intensity));
  s.light.direction = tilted(s.light.direction, draw(random, v.light_tilt_rad), random);
  s.table.texture_contrast = std::clamp(s.table.texture_contrast + draw(random, v.texture_contrast), 0.0, 1.0);
  s.stereo_head.noise_sigma = std::max(0.0, s.stereo_head.noise_sigma + draw(random, v.noise_sigma));
  s.stereo_head.exposure *= draw(random, v.exposure);
  s.friction_scale *= draw(random, v.friction_scale);

  // Distractors: rejection sampling of non-overlapping bounding circles around the first object.
  const int wanted = random.whole(v.distractors_min, v.distractors_max);
  if (wanted == 0 || v.distractor_files.empty() || s.objects.empty()) return out;
  struct Circle {
    Eigen::Vector2d centre;
    double radius;
  };
  std::vector<Circle> placed;
  for (const auto& o : s.objects) placed.push_back({o.xy_m, bounding_radius(o.file)});
  const Eigen::Vector2d centre = s.objects.front().xy_m;
  const Eigen::Vector2d half_table = s.table.size_m / 2;
  int added = 0;
  for (int d = 0; d < wanted; ++d) {
    const auto& file = v.distractor_files[static_cast<std::size_t>(random.whole(0, static_cast<int>(v.distractor_files.size()) - 1))];
    const double radius = bounding_radius(file);
    for (int attempt = 0; attempt < 200; ++attempt) {
      const Eigen::Vector2d xy(centre.x() + random.uniform(-v.distractor_area_m.x(), v.distractor_area_m.x()),
                               centre.y() + random.uniform(-v.distractor_area_m.y(), v.distractor_area_m.y()));
      const double yaw = random.uniform(-std::numbers::pi, std::numbers::pi);
      const Eigen::Vector2d from_centre = xy - s.table.centre_m;
      if (std::abs(from_centre.x()) + radius > half_table.x() || std::abs(from_centre.y()) + radius > half_table.y())
        continue;
      bool clear = true;
      for (const auto& c : placed) clear = clear && (c.centre - xy).norm() >= c.radius + radius + v.distractor_clearance_m;
      if (!clear) continue;
      SceneObject o;
      o.file = file;
      o.name = "distractor_" + std::to_string(added + 1);
      o.xy_m = xy;
      o.yaw_rad = yaw;
      o.grey = random.uniform(0.55, 0.95);
      o.distractor = true;
      s.objects.push_back(std::move(o));
      placed.push_back({xy, radius});
      ++added;
      break;
    }
  }
  if (added < wanted)
    out.notes.push_back("placed " + std::to_string(added) + " of " + std::to_string(wanted) +
                        " distractors: no free place found for the others");
  return out;
}

}  // namespace agarre::sim
