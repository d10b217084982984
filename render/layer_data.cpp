#include "render/layer_data.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cagekit::render {

glm::vec4 part_color(int id, const glm::vec4& none) {
  if (id < 0) return none;
  // Golden-ratio hue steps, alternating saturation/value bands so neighbours in id differ.
  const float h = std::fmod(0.13f + 0.61803398875f * float(id), 1.0f);
  const float s = (id % 3 == 1) ? 0.55f : 0.75f;
  const float v = (id % 2 == 1) ? 0.80f : 0.95f;
  const float h6 = h * 6.0f;
  const int i = int(h6) % 6;
  const float f = h6 - std::floor(h6);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  glm::vec3 rgb;
  switch (i) {
    case 0: rgb = {v, t, p}; break;
    case 1: rgb = {q, v, p}; break;
    case 2: rgb = {p, v, t}; break;
    case 3: rgb = {p, q, v}; break;
    case 4: rgb = {t, p, v}; break;
    default: rgb = {v, p, q}; break;
  }
  return glm::vec4(rgb, 1.0f);
}

glm::vec4 influence_color(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  static const glm::vec3 stops[] = {{0.45f, 0.52f, 0.68f}, {0.55f, 0.75f, 0.70f}, {0.80f, 0.85f, 0.35f},
                                    {0.98f, 0.70f, 0.20f}, {0.90f, 0.20f, 0.12f}};
  const float x = t * 4.0f;
  const int i = std::min(int(x), 3);
  return glm::vec4(glm::mix(stops[i], stops[i + 1], x - float(i)), 1.0f);
}

void LineData::add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& c) {
  points.push_back(a);
  points.push_back(b);
  colors.push_back(c);
  colors.push_back(c);
}

namespace {
glm::vec3 f3(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }
}  // namespace

void add_box_edges(const OrientedBox& box, const glm::vec4& color, LineData& out) {
  for (int a = 0; a < 8; ++a)
    for (int k = 0; k < 3; ++k) {
      const int b = a | (1 << k);
      if (b != a) out.add(f3(box.corner(a)), f3(box.corner(b)), color);
    }
}

void add_mesh_edges(const Mesh& mesh, const glm::vec4& color, LineData& out) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(size_t(mesh.F.rows()) * 3);
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int e = 0; e < 3; ++e) {
      int a = mesh.F(f, e), b = mesh.F(f, (e + 1) % 3);
      if (a > b) std::swap(a, b);
      edges.emplace_back(a, b);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges) out.add(f3(vertex(mesh, a)), f3(vertex(mesh, b)), color);
}

void add_mesh_points(const Mesh& mesh, const glm::vec4& color, LineData& out) {
  for (int i = 0; i < mesh.V.rows(); ++i) {
    out.points.push_back(f3(vertex(mesh, i)));
    out.colors.push_back(color);
  }
}

void VoxelInstances::add(const VoxelFrame& frame, int64_t index, const glm::vec4& c) {
  const Eigen::Vector3i v = frame.cell(index);
  cells.emplace_back(float(v.x()), float(v.y()), float(v.z()));
  colors.push_back(c);
}

}  // namespace cagekit::render
