// Instanced voxel cubes: one instance per voxel cell (grid coordinates), placed by the grid frame.
#version 330 core
layout(location = 0) in vec3 a_corner;   // unit cube corner in [0, 1]^3
layout(location = 1) in vec3 a_normal;   // face normal in grid axes
layout(location = 2) in vec3 a_cell;     // per instance: voxel (i, j, k)
layout(location = 3) in vec4 a_color;    // per instance
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_origin;       // world position of the outer corner of voxel (0, 0, 0)
uniform mat3 u_axes;         // grid axes (columns)
uniform float u_voxel_size;
uniform float u_shrink;      // < 1 leaves a gap between neighbouring cubes
uniform int u_slice_axis;    // -1: no slice; else only cells with lo <= cell[axis] <= hi are drawn
uniform vec2 u_slice_range;
out vec3 v_normal;
out vec4 v_color;
out vec3 v_view_pos;
void main() {
  if (u_slice_axis >= 0) {
    float c = a_cell[u_slice_axis];
    if (c < u_slice_range.x || c > u_slice_range.y) {
      gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // outside the clip volume: culled
      v_normal = vec3(0.0); v_color = vec4(0.0); v_view_pos = vec3(0.0);
      return;
    }
  }
  vec3 g = a_cell + 0.5 + (a_corner - 0.5) * u_shrink;
  vec3 world = u_origin + u_axes * (g * u_voxel_size);
  vec4 p = u_view * vec4(world, 1.0);
  v_view_pos = p.xyz;
  v_normal = mat3(u_view) * (u_axes * a_normal);
  v_color = a_color;
  gl_Position = u_proj * p;
}
