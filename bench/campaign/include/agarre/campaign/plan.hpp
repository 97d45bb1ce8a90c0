// The grasp campaign's missions (issue 8, "Grasp campaign"): objects x poses x perturbation
// draws x methods, each with its own seed, in a fixed order that does not depend on the machine;
// and their deterministic split into shards (--shard i/n), so that a cluster scheduler can fan a
// campaign out and every shard runs the same missions on every machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agarre::campaign {

// Which perturbations a scene carries (docs/sim.md, <variation>; the calibration is the
// perception and control side's, never the renderer's).
struct Perturbations {
  bool calibration = false;  // a rough stereo calibration given to the approach and the final close
  bool lighting = false;     // light intensity and tilt, exposure, camera noise, table texture
  bool pose_noise = false;   // the objects shifted and turned by the scene's variation
  bool friction = false;     // the object's friction drawn in [0.3, 1.2]
  bool distractors = false;  // zero to two distractor objects around the target
};

// "all", "none" or a comma-separated list of calibration, lighting, pose, friction,
// distractors. nullopt, with the reason in `error`, for an unknown word.
std::optional<Perturbations> parse_perturbations(const std::string& text, std::string& error);
std::string to_string(const Perturbations& p);

// Where the object lies on the table before the scene's own variation.
struct ObjectPose {
  double x_m = 0.45;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct Mission {
  int index = 0;        // position in the whole campaign
  int scene_index = 0;  // missions of one scene (one per method) share it, their seed and images
  std::string object;   // the object file's name without .xml
  int pose = 0;
  int variant = 0;      // perturbation draw
  std::string method;   // thesis, naive or antipodal
  std::uint64_t seed = 0;
  ObjectPose placement;
  std::optional<double> friction;  // the drawn friction, when perturbed
  std::string scene_id() const;    // <object>-p<pose>-v<variant>
  std::string id() const;          // <scene_id>-<method>
};

struct CampaignSpec {
  std::vector<std::string> objects;  // in order
  int poses = 1;
  int variants = 1;
  Perturbations perturbations;
  std::vector<std::string> methods{"thesis", "naive", "antipodal"};
  std::uint64_t seed = 1;
};

// Every mission, scene by scene (object, pose, variant), the methods of a scene together.
std::vector<Mission> plan_missions(const CampaignSpec& spec);

struct Shard {
  int index = 1;  // 1..count
  int count = 1;
};
// "i/n" with 1 <= i <= n; nullopt, with the reason in `error`, otherwise.
std::optional<Shard> parse_shard(const std::string& text, std::string& error);
// The missions of one shard: scenes dealt round-robin (scene_index mod n), so the methods of a
// scene stay in one shard and every shard gets a similar mix of objects.
std::vector<Mission> select_shard(const std::vector<Mission>& missions, Shard shard);

// The portable generator the draws use (splitmix64), and a name's portable hash (FNV-1a).
std::uint64_t splitmix64(std::uint64_t& state);
double uniform(std::uint64_t& state, double low, double high);
std::uint64_t name_hash(const std::string& name);

}  // namespace agarre::campaign
