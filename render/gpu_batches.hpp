// GPU buffers for the three kinds of geometry the editor draws: triangles, lines/points and
// instanced voxel cubes. Upload from core data on the UI thread (needs the OpenGL context).
#pragma once
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit::render {

// Triangles with per-vertex position, normal, colour (attribute locations 0, 1, 2).
class TriangleBatch {
 public:
  TriangleBatch() = default;
  ~TriangleBatch();
  TriangleBatch(const TriangleBatch&) = delete;
  TriangleBatch& operator=(const TriangleBatch&) = delete;

  // Shared vertices with area-weighted normals; `colors` has one entry per vertex, or is empty
  // (then every vertex gets `color`).
  void upload_smooth(const Mesh& mesh, const std::vector<glm::vec4>& colors, const glm::vec4& color);
  // Every triangle with its own face normal (crisp cage facets), one colour.
  void upload_flat(const Mesh& mesh, const glm::vec4& color);
  // Replaces the per-vertex colours of an upload_smooth batch (same vertex count).
  void update_colors(const std::vector<glm::vec4>& colors);
  // Replaces the positions of an upload_smooth batch (same vertex count, same triangles) and
  // recomputes its normals: the deformed model, every frame of a drag.
  void update_positions(const std::vector<glm::vec3>& positions);
  void clear();
  bool empty() const { return count_ == 0; }
  void draw() const;

 private:
  void ensure();
  GLuint vao_ = 0, pos_ = 0, nrm_ = 0, col_ = 0, ebo_ = 0;
  GLsizei count_ = 0;    // indices (indexed) or vertices
  bool indexed_ = false;
  size_t vertices_ = 0;
  std::vector<GLuint> indices_;  // upload_smooth's triangles, for update_positions
};

// Line segments (pairs of points) or points, per-vertex colour (locations 0, 1).
class LineBatch {
 public:
  LineBatch() = default;
  ~LineBatch();
  LineBatch(const LineBatch&) = delete;
  LineBatch& operator=(const LineBatch&) = delete;

  void upload(const std::vector<glm::vec3>& points, const std::vector<glm::vec4>& colors);
  void clear() { count_ = 0; }
  bool empty() const { return count_ == 0; }
  void draw_lines() const;
  void draw_points() const;

 private:
  GLuint vao_ = 0, pos_ = 0, col_ = 0;
  GLsizei count_ = 0;
};

// Unit cubes instanced per voxel cell: per instance the cell (i, j, k) and a colour.
class VoxelBatch {
 public:
  VoxelBatch() = default;
  ~VoxelBatch();
  VoxelBatch(const VoxelBatch&) = delete;
  VoxelBatch& operator=(const VoxelBatch&) = delete;

  void upload(const std::vector<glm::vec3>& cells, const std::vector<glm::vec4>& colors);
  void clear() { instances_ = 0; }
  bool empty() const { return instances_ == 0; }
  size_t instances() const { return size_t(instances_); }
  void draw() const;

 private:
  void ensure();
  GLuint vao_ = 0, cube_ = 0, cell_ = 0, col_ = 0;
  GLsizei instances_ = 0;
};

}  // namespace cagekit::render
