// Two-sided headlight shading with a little specular; u_alpha scales the colour's alpha.
#version 330 core
in vec3 v_normal;
in vec4 v_color;
in vec3 v_view_pos;
uniform float u_alpha;
uniform vec4 u_override;     // used instead of v_color when its alpha is > 0
uniform int u_lit;           // 0: flat colour (wireframe passes)
out vec4 frag_color;
void main() {
  vec4 base = u_override.a > 0.0 ? u_override : v_color;
  if (u_lit == 0) { frag_color = vec4(base.rgb, base.a * u_alpha); return; }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = normalize(-v_view_pos);
  vec3 key = normalize(vec3(0.35, 0.55, 1.0));
  float diffuse = max(dot(n, key), 0.0);
  float fill = max(dot(n, to_eye), 0.0);
  vec3 h = normalize(key + to_eye);
  float spec = pow(max(dot(n, h), 0.0), 48.0);
  vec3 rgb = base.rgb * (0.22 + 0.55 * diffuse + 0.28 * fill) + vec3(0.18) * spec;
  frag_color = vec4(rgb, base.a * u_alpha);
}
