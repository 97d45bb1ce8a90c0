// The worlds of this process by name: sim.world registers the world it builds, the other sim
// components find it by their `world` parameter. One world may serve several tasks' components
// only within one process (the registry lives in the sim plugin).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agarre/sim/sim_world.hpp"

namespace agarre::sim {

class WorldRegistry {
 public:
  static WorldRegistry& instance();
  // False when a world of that name exists already.
  bool add(const std::string& name, std::shared_ptr<SimWorld> world);
  void remove(const std::string& name, const SimWorld* world);
  std::shared_ptr<SimWorld> find(const std::string& name) const;
  std::vector<std::string> names() const;
};

// The world named `name` for component `who`, or a sentence saying why not.
struct WorldLookup {
  std::shared_ptr<SimWorld> world;
  std::string error;
};
WorldLookup find_world(const std::string& name);

}  // namespace agarre::sim
