#include "world_registry.hpp"

#include <map>
#include <mutex>

namespace agarre::sim {

namespace {
std::mutex registry_mutex;
std::map<std::string, std::shared_ptr<SimWorld>>& worlds() {
  static std::map<std::string, std::shared_ptr<SimWorld>> map;
  return map;
}
}  // namespace

WorldRegistry& WorldRegistry::instance() {
  static WorldRegistry registry;
  return registry;
}

bool WorldRegistry::add(const std::string& name, std::shared_ptr<SimWorld> world) {
  std::lock_guard lock(registry_mutex);
  return worlds().emplace(name, std::move(world)).second;
}

void WorldRegistry::remove(const std::string& name, const SimWorld* world) {
  std::lock_guard lock(registry_mutex);
  auto it = worlds().find(name);
  if (it != worlds().end() && it->second.get() == world) worlds().erase(it);
}

std::shared_ptr<SimWorld> WorldRegistry::find(const std::string& name) const {
  std::lock_guard lock(registry_mutex);
  auto it = worlds().find(name);
  return it == worlds().end() ? nullptr : it->second;
}

std::vector<std::string> WorldRegistry::names() const {
  std::lock_guard lock(registry_mutex);
  std::vector<std::string> out;
  for (const auto& [name, world] : worlds()) out.push_back(name);
  return out;
}

WorldLookup find_world(const std::string& name) {
  WorldLookup out;
  out.world = WorldRegistry::instance().find(name);
  if (out.world) return out;
  const auto known = WorldRegistry::instance().names();
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "'" : ", '") + n + "'";
  out.error = "parameter 'world': no sim.world named '" + name + "' in this task" +
              (known.empty() ? std::string(" (there is no sim.world at all: add one, e.g. <component name=\"sim\" type=\"sim.world\"/>)")
                             : " (known: " + list + ")");
  return out;
}

}  // namespace agarre::sim
