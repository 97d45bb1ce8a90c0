// Mission lists and shards of the grasp campaign (plan.hpp).
#include "agarre/campaign/plan.hpp"

#include <cstdio>
#include <sstream>

namespace agarre::campaign {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double uniform(std::uint64_t& state, double low, double high) {
  const double unit = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;  // [0, 1)
  return low + (high - low) * unit;
}

std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::optional<Perturbations> parse_perturbations(const std::string& text, std::string& error) {
  Perturbations p;
  if (text == "none" || text.empty()) return p;
  if (text == "all") return Perturbations{true, true, true, true, true};
  std::stringstream words(text);
  std::string word;
  while (std::getline(words, word, ',')) {
    if (word == "calibration") p.calibration = true;
    else if (word == "lighting") p.lighting = true;
    else if (word == "pose") p.pose_noise = true;
    else if (word == "friction") p.friction = true;
    else if (word == "distractors") p.distractors = true;
    else {
      error = "unknown perturbation '" + word + "' (expected all, none or a comma-separated list of calibration, lighting, pose, friction, distractors)";
      return std::nullopt;
    }
  }
  return p;
}

std::string to_string(const Perturbations& p) {
  std::string out;
  const auto add = [&out](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ',';
    out += name;
  };
  add(p.calibration, "calibration");
  add(p.lighting, "lighting");
  add(p.pose_noise, "pose");
  add(p.friction, "friction");
  add(p.distractors, "distractors");
  return out.empty() ? "none" : out;
}

std::string Mission::scene_id() const { return object + "-p" + std::to_string(pose) + "-v" + std::to_string(variant); }
std::string Mission::id() const { return scene_id() + "-" + method; }

std::vector<Mission> plan_missions(const CampaignSpec& spec) {
  std::vector<Mission> missions;
  int scene = 0;
  for (const std::string& object : spec.objects) {
    for (int pose = 0; pose < spec.poses; ++pose) {
      // The pose depends on the object and the pose number only, so adding variants or
      // perturbations keeps the poses.
      std::uint64_t pose_state = spec.seed ^ name_hash(object) ^ (0x51ed270b27b1f5a3ULL * static_cast<std::uint64_t>(pose + 1));
      ObjectPose placement;
      placement.x_m = uniform(pose_state, 0.42, 0.48);
      placement.y_m = uniform(pose_state, -0.03, 0.03);
      placement.yaw_rad = uniform(pose_state, -3.14159265358979, 3.14159265358979);
      for (int variant = 0; variant < spec.variants; ++variant, ++scene) {
        std::uint64_t state = pose_state ^ (0x2545f4914f6cdd1dULL * static_cast<std::uint64_t>(variant + 1));
        const std::uint64_t seed = splitmix64(state) % 1000000000ULL + 1;  // scene seeds are positive
        std::optional<double> friction;
        if (spec.perturbations.friction) friction = uniform(state, 0.3, 1.2);
        for (const std::string& method : spec.methods) {
          Mission m;
          m.index = static_cast<int>(missions.size());
          m.scene_index = scene;
          m.object = object;
          m.pose = pose;
          m.variant = variant;
          m.method = method;
          m.seed = seed;
          m.placement = placement;
          m.friction = friction;
          missions.push_back(std::move(m));
        }
      }
    }
  }
  return missions;
}

std::optional<Shard> parse_shard(const std::string& text, std::string& error) {
  int i = 0;
  int n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 1 || i > n) {
    error = "--shard expects i/n with 1 <= i <= n, got '" + text + "'";
    return std::nullopt;
  }
  return Shard{i, n};
}

std::vector<Mission> select_shard(const std::vector<Mission>& missions, Shard shard) {
  std::vector<Mission> out;
  for (const Mission& m : missions)
    if (m.scene_index % shard.count == shard.index - 1) out.push_back(m);
  return out;
}

}  // namespace agarre::campaign
