#include "core/mesh/far_pieces.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/mesh/mesh_topology.hpp"

namespace cagekit {
namespace {

struct Box {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  void add(const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void add(const Box& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  double diagonal() const { return (hi - lo).norm(); }
  double gap(const Box& b) const { return (b.lo - hi).cwiseMax(lo - b.hi).cwiseMax(0.0).norm(); }
};

}  // namespace

PieceSplit find_far_pieces(const Mesh& model) {
  PieceSplit split;
  split.vertex_is_far.assign(size_t(model.V.rows()), 0);
  const MeshPieces pieces = vertex_pieces(model);
  const size_t n = pieces.size.size();
  if (n < 2) return split;
  std::vector<Box> box(n);
  for (Eigen::Index v = 0; v < model.V.rows(); ++v) box[size_t(pieces.piece_of_vertex[size_t(v)])].add(model.V.row(v).transpose());
  const size_t main = size_t(std::max_element(pieces.size.begin(), pieces.size.end()) - pieces.size.begin());
  Box body = box[main];
  std::vector<char> in_body(n, 0);
  in_body[main] = 1;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return body.gap(box[a]) < body.gap(box[b]); });
  for (int pass = 0; pass < 2; ++pass)  // a second pass takes what the grown body reaches
    for (size_t p : order)
      if (!in_body[p] && body.gap(box[p]) <= body.diagonal()) in_body[p] = 1, body.add(box[p]);
  for (size_t p = 0; p < n; ++p)
    if (!in_body[p]) split.far.push_back({pieces.size[p], box[p].diagonal(), body.gap(box[p])});
  std::sort(split.far.begin(), split.far.end(), [](const FarPiece& a, const FarPiece& b) { return a.vertices > b.vertices; });
  for (Eigen::Index v = 0; v < model.V.rows(); ++v)
    split.vertex_is_far[size_t(v)] = in_body[size_t(pieces.piece_of_vertex[size_t(v)])] ? 0 : 1;
  return split;
}

Mesh without_far_pieces(const Mesh& model, const PieceSplit& split) {
  std::vector<int> renumber(size_t(model.V.rows()), -1);
  int kept = 0;
  for (size_t v = 0; v < renumber.size(); ++v)
    if (!split.vertex_is_far[v]) renumber[v] = kept++;
  Mesh out;
  out.V.resize(kept, 3);
  for (size_t v = 0; v < renumber.size(); ++v)
    if (renumber[v] >= 0) out.V.row(renumber[v]) = model.V.row(Eigen::Index(v));
  std::vector<Eigen::Index> faces;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    if (renumber[size_t(model.F(f, 0))] >= 0) faces.push_back(f);  // a face lies in one piece
  out.F.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) out.F(Eigen::Index(i), k) = renumber[size_t(model.F(faces[i], k))];
  return out;
}

std::string far_pieces_text(const std::vector<FarPiece>& far) {
  if (far.empty()) return "";
  int64_t vertices = 0;
  for (const FarPiece& p : far) vertices += p.vertices;
  char text[256];
  const FarPiece& first = far.front();
  if (far.size() == 1)
    std::snprintf(text, sizeof text, "1 piece far from the rest (%lld vertices, size %.3g, %.3g away)",
                  static_cast<long long>(first.vertices), first.size, first.distance);
  else
    std::snprintf(text, sizeof text, "%zu pieces far from the rest (%lld vertices; the largest: %lld, size %.3g, %.3g away)",
                  far.size(), static_cast<long long>(vertices), static_cast<long long>(first.vertices), first.size,
                  first.distance);
  return text;
}

}  // namespace cagekit
