// Worlds for the sim world tests: a scene written in the test, read as a scene file is, varied
// from its seed and built (sim_world.hpp), failing the test with the errors when it does not.
#pragma once

#include <memory>
#include <string>

#include "agarre/sim/scene.hpp"
#include "agarre/sim/sim_world.hpp"

namespace agarre::sim::test {

// The library file sim/objects/<name>.xml, as an absolute path for scene texts.
std::string object_file(const std::string& name);

// Parses `xml` (named `source` in messages); REQUIREs that it has no errors.
Scene scene_from_text(const std::string& xml, const std::string& source = "test_scene.xml");

// The scene varied from `seed` (as sim.world does: the variation drawn from the seed, the
// seed kept for the camera noise) and built; REQUIREs that it builds.
std::unique_ptr<SimWorld> build_world(const Scene& scene, std::uint64_t seed, bool render = true);

}  // namespace agarre::sim::test
