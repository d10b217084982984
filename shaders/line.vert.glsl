// Unlit lines and points with per-vertex colour (OBB wireframes, cage edges and vertices).
#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_point_size;
uniform float u_depth_bias;  // pulls lines towards the eye (clip-space z) so they win over faces
out vec4 v_color;
void main() {
  v_color = a_color;
  vec4 p = u_proj * (u_view * vec4(a_position, 1.0));
  p.z -= u_depth_bias * p.w;
  gl_Position = p;
  gl_PointSize = u_point_size;
}
