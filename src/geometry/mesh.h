// Triangle meshes in metres, in the frame of their owner (a part's frame has its origin at the
// footprint's centroid on the bottom face, z up). Counter-clockwise triangles seen from outside.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kittwin::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
};

}  // namespace kittwin::geometry
