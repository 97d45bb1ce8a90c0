// Random variation of a scene from its seed (issue 7): object poses, distractor objects, light
// level and direction, table texture contrast, camera noise and exposure, friction. The same
// scene and seed give the same varied scene on every machine (the draws use their own
// generator and arithmetic, not the implementation-defined standard distributions).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "agarre/sim/scene.hpp"

namespace agarre::sim {

// The radius of an object's bounding circle about its origin (m), to keep objects apart.
using BoundingRadius = std::function<double(const std::filesystem::path& object_file)>;

struct VariedScene {
  Scene scene;                     // variation applied, scene.variation cleared
  std::vector<std::string> notes;  // what could not be honoured (e.g. fewer distractors fitted)
};

// Applies scene.variation drawn from `seed` (usually scene.seed). With no variation the scene
// comes back unchanged.
VariedScene vary_scene(const Scene& scene, std::uint64_t seed, const BoundingRadius& bounding_radius);

// A portable uniform generator: splitmix64 seeding, xoshiro256** steps.
class SceneRandom {
 public:
  explicit SceneRandom(std::uint64_t seed);
  std::uint64_t next();
  double uniform();                        // [0, 1)
  double uniform(double low, double high);  // [low, high)
  int whole(int low, int high);            // [low, high]

 private:
  std::uint64_t s_[4];
};

}  // namespace agarre::sim
