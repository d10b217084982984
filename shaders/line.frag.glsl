#version 330 core
in vec4 v_color;
uniform float u_alpha;
uniform int u_round_points;  // 1: discard outside a disc (vertex dots)
out vec4 frag_color;
void main() {
  if (u_round_points == 1) {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;
  }
  frag_color = vec4(v_color.rgb, v_color.a * u_alpha);
}
