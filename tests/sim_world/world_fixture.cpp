#include "world_fixture.hpp"

#include <catch2/catch.hpp>

#include "agarre/sim/object_file.hpp"
#include "agarre/sim/scene_variation.hpp"

namespace agarre::sim::test {

std::string object_file(const std::string& name) { return (sim_data_dir() / "objects" / (name + ".xml")).string(); }

Scene scene_from_text(const std::string& xml, const std::string& source) {
  SceneLoad load = parse_scene(xml, source, sim_data_dir() / "scenes");
  std::string errors;
  for (const auto& e : load.errors) errors += e + "\n";
  INFO(errors);
  REQUIRE(load.ok());
  return *load.scene;
}

std::unique_ptr<SimWorld> build_world(const Scene& scene, std::uint64_t seed, bool render) {
  const BoundingRadius radius = [](const std::filesystem::path& file) {
    const ObjectLoad load = load_object_file(file);
    double r = 0.0;
    if (load.model)
      for (const auto& p : load.model->shape.outer) r = std::max(r, p.norm());
    return r;
  };
  VariedScene varied = vary_scene(scene, seed, radius);
  varied.scene.seed = seed;
  SimWorld::Built built = SimWorld::build(varied.scene, render);
  INFO(built.error);
  REQUIRE(built.world);
  return std::move(built.world);
}

}  // namespace agarre::sim::test
