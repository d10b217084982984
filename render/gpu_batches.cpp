#include "render/gpu_batches.hpp"

namespace cagekit::render {
namespace {

void buffer(GLuint vbo, const void* data, size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
}

void attribute(GLuint vbo, GLuint location, int components, GLuint divisor = 0) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glVertexAttribDivisor(location, divisor);
}

glm::vec3 vec(const Mesh& m, int i) {
  return glm::vec3(float(m.V(i, 0)), float(m.V(i, 1)), float(m.V(i, 2)));
}

}  // namespace

// ---- TriangleBatch ----

TriangleBatch::~TriangleBatch() {
  if (vao_) {
    glDeleteVertexArrays(1, &vao_);
    GLuint b[] = {pos_, nrm_, col_, ebo_};
    glDeleteBuffers(4, b);
  }
}

void TriangleBatch::ensure() {
  if (vao_) return;
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &pos_);
  glGenBuffers(1, &nrm_);
  glGenBuffers(1, &col_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  attribute(pos_, 0, 3);
  attribute(nrm_, 1, 3);
  attribute(col_, 2, 4);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBindVertexArray(0);
}

void TriangleBatch::upload_smooth(const Mesh& mesh, const std::vector<glm::vec4>& colors,
                                  const glm::vec4& color) {
  ensure();
  const int nv = int(mesh.V.rows()), nf = int(mesh.F.rows());
  std::vector<glm::vec3> p(static_cast<size_t>(nv)), n(static_cast<size_t>(nv), glm::vec3(0.0f));
  for (int i = 0; i < nv; ++i) p[size_t(i)] = vec(mesh, i);
  std::vector<GLuint> idx(size_t(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    const glm::vec3 fn = glm::cross(p[size_t(b)] - p[size_t(a)], p[size_t(c)] - p[size_t(a)]);  // area weighted
    n[size_t(a)] += fn;
    n[size_t(b)] += fn;
    n[size_t(c)] += fn;
    idx[size_t(3 * f)] = GLuint(a);
    idx[size_t(3 * f + 1)] = GLuint(b);
    idx[size_t(3 * f + 2)] = GLuint(c);
  }
  for (auto& v : n) {
    const float l = glm::length(v);
    v = l > 0 ? v / l : glm::vec3(0, 0, 1);
  }
  glBindVertexArray(vao_);
  buffer(pos_, p.data(), p.size() * sizeof(glm::vec3));
  buffer(nrm_, n.data(), n.size() * sizeof(glm::vec3));
  vertices_ = size_t(nv);
  if (colors.size() == size_t(nv)) {
    buffer(col_, colors.data(), colors.size() * sizeof(glm::vec4));
  } else {
    std::vector<glm::vec4> c(size_t(nv), color);
    buffer(col_, c.data(), c.size() * sizeof(glm::vec4));
  }
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(GLuint)), idx.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  count_ = GLsizei(idx.size());
  indexed_ = true;
  indices_ = std::move(idx);
}

void TriangleBatch::update_positions(const std::vector<glm::vec3>& p) {
  if (!vao_ || !indexed_ || p.size() != vertices_) return;
  std::vector<glm::vec3> n(p.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < indices_.size(); t += 3) {
    const GLuint a = indices_[t], b = indices_[t + 1], c = indices_[t + 2];
    const glm::vec3 fn = glm::cross(p[b] - p[a], p[c] - p[a]);  // area weighted
    n[a] += fn;
    n[b] += fn;
    n[c] += fn;
  }
  for (auto& v : n) {
    const float l = glm::length(v);
    v = l > 0 ? v / l : glm::vec3(0, 0, 1);
  }
  buffer(pos_, p.data(), p.size() * sizeof(glm::vec3));
  buffer(nrm_, n.data(), n.size() * sizeof(glm::vec3));
}

void TriangleBatch::upload_flat(const Mesh& mesh, const glm::vec4& color) {
  ensure();
  const int nf = int(mesh.F.rows());
  std::vector<glm::vec3> p, n;
  p.reserve(size_t(nf) * 3);
  n.reserve(size_t(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    const glm::vec3 a = vec(mesh, mesh.F(f, 0)), b = vec(mesh, mesh.F(f, 1)), c = vec(mesh, mesh.F(f, 2));
    glm::vec3 fn = glm::cross(b - a, c - a);
    const float l = glm::length(fn);
    fn = l > 0 ? fn / l : glm::vec3(0, 0, 1);
    p.insert(p.end(), {a, b, c});
    n.insert(n.end(), {fn, fn, fn});
  }
  std::vector<glm::vec4> c(p.size(), color);
  glBindVertexArray(vao_);
  buffer(pos_, p.data(), p.size() * sizeof(glm::vec3));
  buffer(nrm_, n.data(), n.size() * sizeof(glm::vec3));
  buffer(col_, c.data(), c.size() * sizeof(glm::vec4));
  glBindVertexArray(0);
  count_ = GLsizei(p.size());
  vertices_ = p.size();
  indexed_ = false;
  indices_.clear();
}

void TriangleBatch::update_colors(const std::vector<glm::vec4>& colors) {
  if (!vao_ || colors.size() != vertices_) return;
  buffer(col_, colors.data(), colors.size() * sizeof(glm::vec4));
}

void TriangleBatch::clear() { count_ = 0; vertices_ = 0; indices_.clear(); }

void TriangleBatch::draw() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  if (indexed_) glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
  else glDrawArrays(GL_TRIANGLES, 0, count_);
  glBindVertexArray(0);
}

// ---- LineBatch ----

LineBatch::~LineBatch() {
  if (vao_) {
    glDeleteVertexArrays(1, &vao_);
    GLuint b[] = {pos_, col_};
    glDeleteBuffers(2, b);
  }
}

void LineBatch::upload(const std::vector<glm::vec3>& points, const std::vector<glm::vec4>& colors) {
  if (!vao_) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &pos_);
    glGenBuffers(1, &col_);
    glBindVertexArray(vao_);
    attribute(pos_, 0, 3);
    attribute(col_, 1, 4);
    glBindVertexArray(0);
  }
  glBindVertexArray(vao_);
  buffer(pos_, points.data(), points.size() * sizeof(glm::vec3));
  buffer(col_, colors.data(), colors.size() * sizeof(glm::vec4));
  glBindVertexArray(0);
  count_ = GLsizei(points.size());
}

void LineBatch::draw_lines() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, count_);
  glBindVertexArray(0);
}

void LineBatch::draw_points() const {
  if (!count_) return;
  glBindVertexArray(vao_);
  glDrawArrays(GL_POINTS, 0, count_);
  glBindVertexArray(0);
}

// ---- VoxelBatch ----

VoxelBatch::~VoxelBatch() {
  if (vao_) {
    glDeleteVertexArrays(1, &vao_);
    GLuint b[] = {cube_, cell_, col_};
    glDeleteBuffers(3, b);
  }
}

void VoxelBatch::ensure() {
  if (vao_) return;
  // Unit cube, 6 faces x 2 triangles, counter-clockwise from outside; corner + face normal.
  struct V { glm::vec3 p, n; };
  std::vector<V> cube;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      glm::vec3 n(0.0f);
      n[axis] = side ? 1.0f : -1.0f;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](float a, float b) {
        glm::vec3 p(0.0f);
        p[axis] = float(side);
        p[u] = a;
        p[w] = b;
        return p;
      };
      glm::vec3 q[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      // (u, w, axis) is right-handed, so q winds counter-clockwise seen from +axis.
      if (side) cube.insert(cube.end(), {{q[0], n}, {q[1], n}, {q[2], n}, {q[0], n}, {q[2], n}, {q[3], n}});
      else cube.insert(cube.end(), {{q[0], n}, {q[2], n}, {q[1], n}, {q[0], n}, {q[3], n}, {q[2], n}});
    }
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &cube_);
  glGenBuffers(1, &cell_);
  glGenBuffers(1, &col_);
  glBindVertexArray(vao_);
  buffer(cube_, cube.data(), cube.size() * sizeof(V));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(V), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(sizeof(glm::vec3)));
  attribute(cell_, 2, 3, 1);
  attribute(col_, 3, 4, 1);
  glBindVertexArray(0);
}

void VoxelBatch::upload(const std::vector<glm::vec3>& cells, const std::vector<glm::vec4>& colors) {
  ensure();
  glBindVertexArray(vao_);
  buffer(cell_, cells.data(), cells.size() * sizeof(glm::vec3));
  buffer(col_, colors.data(), colors.size() * sizeof(glm::vec4));
  glBindVertexArray(0);
  instances_ = GLsizei(cells.size());
}

void VoxelBatch::draw() const {
  if (!instances_) return;
  glBindVertexArray(vao_);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 36, instances_);
  glBindVertexArray(0);
}

}  // namespace cagekit::render
