#include "render/renderer.hpp"

namespace cagekit::render {

Renderer::Renderer()
    : mesh_("mesh.vert.glsl", "shade.frag.glsl"),
      voxel_("voxel.vert.glsl", "shade.frag.glsl"),
      line_("line.vert.glsl", "line.frag.glsl") {}

namespace {

void blend_state(float alpha) {
  if (alpha < 1.0f) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  } else {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
}

void restore() {
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glLineWidth(1.0f);
}

}  // namespace

void Renderer::use_with_camera(Program& program) {
  program.use();
  program.set("u_view", view_);
  program.set("u_proj", proj_);
}

void Renderer::draw_shaded(const TriangleBatch& b, float alpha) {
  if (b.empty()) return;
  blend_state(alpha);
  use_with_camera(mesh_);
  mesh_.set("u_alpha", alpha);
  mesh_.set("u_override", glm::vec4(0.0f));
  mesh_.set("u_lit", 1);
  // Faces a hair behind so that wireframes and edges drawn later win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  b.draw();
  restore();
}

void Renderer::draw_ghost(const TriangleBatch& b, const glm::vec4& color) {
  if (b.empty()) return;
  blend_state(color.a);
  use_with_camera(mesh_);
  mesh_.set("u_alpha", 1.0f);
  mesh_.set("u_override", color);
  mesh_.set("u_lit", 1);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(4.0f, 64.0f);
  b.draw();
  restore();
}

void Renderer::draw_wireframe(const TriangleBatch& b, const glm::vec4& color) {
  if (b.empty()) return;
  blend_state(color.a);
  use_with_camera(mesh_);
  mesh_.set("u_alpha", 1.0f);
  mesh_.set("u_override", color);
  mesh_.set("u_lit", 0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  b.draw();
  restore();
}

void Renderer::draw_lines(const LineBatch& b, float line_width, float depth_bias) {
  if (b.empty()) return;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  use_with_camera(line_);
  line_.set("u_alpha", 1.0f);
  line_.set("u_point_size", 1.0f);
  line_.set("u_depth_bias", depth_bias);
  line_.set("u_round_points", 0);
  glLineWidth(line_width);  // core profiles may only honour 1.0; harmless otherwise
  b.draw_lines();
  restore();
}

void Renderer::draw_points(const LineBatch& b, float point_size) {
  if (b.empty()) return;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PROGRAM_POINT_SIZE);
  use_with_camera(line_);
  line_.set("u_alpha", 1.0f);
  line_.set("u_point_size", point_size);
  line_.set("u_depth_bias", 0.002f);
  line_.set("u_round_points", 1);
  b.draw_points();
  glDisable(GL_PROGRAM_POINT_SIZE);
  restore();
}

void Renderer::draw_voxels(const VoxelBatch& b, const VoxelFrame& frame, const VoxelSlice& slice,
                           float shrink, float alpha) {
  if (b.empty()) return;
  blend_state(alpha);
  use_with_camera(voxel_);
  voxel_.set("u_alpha", alpha);
  voxel_.set("u_override", glm::vec4(0.0f));
  voxel_.set("u_lit", 1);
  voxel_.set("u_origin", glm::vec3(float(frame.origin.x()), float(frame.origin.y()), float(frame.origin.z())));
  glm::mat3 axes;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) axes[c][r] = float(frame.axes(r, c));
  voxel_.set("u_axes", axes);
  voxel_.set("u_voxel_size", float(frame.voxel_size));
  voxel_.set("u_shrink", shrink);
  voxel_.set("u_slice_axis", slice.axis);
  voxel_.set("u_slice_range", glm::vec2(float(slice.lo), float(slice.hi)));
  b.draw();
  restore();
}

}  // namespace cagekit::render
