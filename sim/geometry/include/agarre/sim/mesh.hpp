// A triangle mesh for the renderer: per-vertex normals (flat shading is achieved by duplicating
// vertices at creases), counter-clockwise triangles seen from outside, metres, float precision
// (what OpenGL consumes).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace agarre::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // one per position, unit length
  std::vector<std::uint32_t> indices;    // three per triangle
};

}  // namespace agarre::sim
