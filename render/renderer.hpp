// Draws the editor's batches with the embedded programs. One Renderer per OpenGL context;
// construct and use it on the UI thread only.
#pragma once
#include <glm/glm.hpp>

#include "core/generate/voxel_grid.hpp"
#include "render/gl_program.hpp"
#include "render/gpu_batches.hpp"

namespace cagekit::render {

struct VoxelSlice {
  int axis = -1;           // -1: whole grid, else 0, 1, 2 = grid axis i, j, k
  int lo = 0, hi = 1 << 30;  // inclusive cell range along `axis`
};

class Renderer {
 public:
  Renderer();  // compiles the programs; throws std::runtime_error on a driver error

  void set_camera(const glm::mat4& view, const glm::mat4& proj) { view_ = view; proj_ = proj; }

  // Shaded triangles; alpha < 1 draws blended without depth writes (draw those last).
  void draw_shaded(const TriangleBatch& b, float alpha = 1.0f);
  // Lit triangles in one translucent colour pushed slightly back in depth, so that a coinciding
  // opaque surface drawn before wins (the rest model behind the deformed one). Draw it last.
  void draw_ghost(const TriangleBatch& b, const glm::vec4& color);
  // The triangles' edges in one colour, slightly in front of the faces.
  void draw_wireframe(const TriangleBatch& b, const glm::vec4& color);
  void draw_lines(const LineBatch& b, float line_width = 1.0f, float depth_bias = 0.0f);
  void draw_points(const LineBatch& b, float point_size);
  // Cubes of the voxels of `frame`, shrunk by `shrink` about their centres.
  void draw_voxels(const VoxelBatch& b, const VoxelFrame& frame, const VoxelSlice& slice,
                   float shrink = 0.9f, float alpha = 1.0f);

 private:
  void use_with_camera(Program& program);  // binds it and sets u_view, u_proj
  Program mesh_, voxel_, line_;
  glm::mat4 view_{1.0f}, proj_{1.0f};
};

}  // namespace cagekit::render
