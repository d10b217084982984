// CPU-side arrays for the layers, built from what core/ returns (no geometry of its own):
// the legend palette, box wireframes, mesh edges, voxel instance lists.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "core/mesh/mesh.hpp"
#include "core/generate/oriented_box.hpp"
#include "core/generate/voxel_grid.hpp"

namespace cagekit::render {

// Distinct colour for part/group `id` (>= 0), the same every run; -1 gives `none`.
glm::vec4 part_color(int id, const glm::vec4& none = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f));

// Colour of an influence (a weight) in [0, 1]: grey-blue (none) through green and yellow to red.
// Values outside [0, 1] are clamped (mean value coordinates can be slightly negative).
glm::vec4 influence_color(float t);

struct LineData {
  std::vector<glm::vec3> points;  // pairs: segment ends
  std::vector<glm::vec4> colors;
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& c);
};

// The 12 edges of `box`.
void add_box_edges(const OrientedBox& box, const glm::vec4& color, LineData& out);
// Every edge of the triangle mesh once.
void add_mesh_edges(const Mesh& mesh, const glm::vec4& color, LineData& out);
// The mesh vertices as points.
void add_mesh_points(const Mesh& mesh, const glm::vec4& color, LineData& out);

struct VoxelInstances {
  std::vector<glm::vec3> cells;
  std::vector<glm::vec4> colors;
  void add(const VoxelFrame& frame, int64_t index, const glm::vec4& c);
};

}  // namespace cagekit::render
