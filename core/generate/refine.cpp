#include "core/generate/refine.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/generate/cage_editing.hpp"

namespace cagekit {

using namespace detail;

Mesh merge_coplanar_faces(const Mesh& closed_mesh, double plane_tolerance, RefineStats* stats) {
  OMesh m = to_openmesh(closed_mesh);
  const double diag = bounding_diagonal(closed_mesh.V);
  const double min_area2 = std::pow(1e-12 * diag * diag, 2);
  Fan fan;
  auto on_planes = [&](HH h) {
    const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
    const Vec3 p0 = pos(m, v0), p1 = pos(m, v1);
    // p1 on the plane of every face around v0 (including the two that vanish).
    for (auto f : m.vf_range(v0)) {
      Vec3 c[3];
      int k = 0;
      for (auto v : m.fv_range(f)) c[k++] = pos(m, v);
      const Vec3 normal = (c[1] - c[0]).cross(c[2] - c[0]);
      const double len = normal.norm();
      if (len == 0.0) return false;
      if (std::abs(normal.dot(p1 - c[0])) > plane_tolerance * len) return false;
    }
    fan_of(m, v0, v1, fan);
    return fan_keeps_orientation(m, fan, p0, p1, min_area2);
  };
  // A vertex whose face normals span space (a corner of three or more planes) can never move
  // along all of its planes; the faces a vertex gains from collapses lie on planes through it,
  // so it stays a corner. Its outgoing halfedges are never candidates.
  std::vector<uint8_t> corner(m.n_vertices(), 0);
  std::vector<Vec3> normals;
  for (auto v : m.vertices()) {
    normals.clear();
    for (auto f : m.vf_range(v)) {
      Vec3 c[3];
      int k = 0;
      for (auto x : m.fv_range(f)) c[k++] = pos(m, x);
      const Vec3 nrm = (c[1] - c[0]).cross(c[2] - c[0]);
      if (nrm.norm() > 0.0) normals.push_back(nrm.normalized());
    }
    for (size_t i = 0; i < normals.size() && !corner[size_t(v.idx())]; ++i)
      for (size_t j = i + 1; j < normals.size() && !corner[size_t(v.idx())]; ++j)
        for (size_t k = j + 1; k < normals.size(); ++k)
          if (std::abs(normals[i].cross(normals[j]).dot(normals[k])) > 1e-3) {
            corner[size_t(v.idx())] = 1;
            break;
          }
  }
  // Shortest first; an edge whose collapse would change the surface waits for its neighbourhood to change.
  const int n = queue_collapse(
      m, std::numeric_limits<double>::max(), 1e-9 * diag,  // finite: corners (infinite cost) stay out
      [&](HH h) {
        return corner[size_t(m.from_vertex_handle(h).idx())] ? std::numeric_limits<double>::infinity()
                                                              : edge_length(m, h);
      },
      [&](HH h) { return on_planes(h) && topology_allows(m, h); }, [](VH, VH) {}, [](VH, VH) {});
  if (stats) stats->coplanar_merges += n;
  return from_openmesh(m);
}

Mesh merge_close_vertices(const Mesh& cage, double delta, const ModelClearance& model,
                          RefineStats* stats) {
  OMesh m = to_openmesh(cage);
  SafeCageEditor editor(m, model, std::pow(1e-6 * delta * delta, 2));
  const int n = queue_collapse(
      m, delta, 1e-9 * delta, [&](HH h) { return edge_length(m, h); },
      [&](HH h) {
        return topology_allows(m, h) && editor.allows(m.from_vertex_handle(h), pos(m, m.to_vertex_handle(h)), h);
      },
      [&](VH v0, VH) { editor.before_change(v0); }, [&](VH, VH v1) { editor.after_change(v1); });
  if (stats) {
    stats->close_merges += n;
    stats->refused += editor.refused;
  }
  return from_openmesh(m);
}

namespace {

// Per vertex: the distinct planes of the faces around it (a plane counts once however many
// faces lie on it), as (n, d) with n the unit outward normal: n . p + d > 0 outside.
using Plane = Eigen::Vector4d;
using PlaneList = std::vector<Plane>;

bool same_plane(const Plane& a, const Plane& b) {
  return (a - b).cwiseAbs().maxCoeff() < 1e-9 * (1.0 + std::abs(a[3]));
}

void add_plane(PlaneList& list, const Plane& pl) {
  for (const Plane& o : list)
    if (same_plane(o, pl)) return;
  list.push_back(pl);
}

std::vector<PlaneList> vertex_planes(const OMesh& m) {
  std::vector<PlaneList> planes(m.n_vertices());
  for (auto v : m.vertices()) {
    for (auto f : m.vf_range(v)) {
      Vec3 c[3];
      int k = 0;
      for (auto x : m.fv_range(f)) c[k++] = pos(m, x);
      Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]);
      if (n.norm() == 0.0) continue;
      n.normalize();
      add_plane(planes[size_t(v.idx())], Plane(n.x(), n.y(), n.z(), -n.dot(c[0])));
    }
  }
  return planes;
}

// Sum of squared distances of p to the planes of both lists, those p lies behind (inside the
// cage) weighted by kInwardWeight: moving the surface outwards costs volume; inwards it only
// tightens the cage (how far it may go, the model decides). Not zero: deep inward cuts would
// all be free, and testing them all against the model (most are refused) doubles the time.
constexpr double kInwardWeight = 0.3;

double outward_error(const PlaneList& a, const PlaneList& b, const Vec3& p) {
  double e = 0.0;
  for (const PlaneList* list : {&a, &b})
    for (const Plane& pl : *list) {
      const double d = pl.head<3>().dot(p) + pl[3];
      e += d > 0.0 ? d * d : kInwardWeight * d * d;
    }
  return e;
}

}  // namespace

Mesh simplify_cage(const Mesh& cage, double max_distance, const ModelClearance& model,
                   RefineStats* stats, int min_vertices) {
  OMesh m = to_openmesh(cage);
  SafeCageEditor editor(m, model, std::pow(1e-6 * max_distance * max_distance, 2));
  std::vector<PlaneList> planes = vertex_planes(m);
  Eigen::Index vertices = cage.V.rows();
  const int n = queue_collapse(
      m, max_distance * max_distance, 1e-9 * max_distance * max_distance,
      [&](HH h) {
        const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
        return outward_error(planes[size_t(v0.idx())], planes[size_t(v1.idx())], pos(m, v1));
      },
      [&](HH h) {
        return vertices > min_vertices && topology_allows(m, h) &&
               editor.allows(m.from_vertex_handle(h), pos(m, m.to_vertex_handle(h)), h);
      },
      [&](VH v0, VH) { editor.before_change(v0); },
      [&](VH v0, VH v1) {
        editor.after_change(v1);
        --vertices;
        for (const Plane& pl : planes[size_t(v0.idx())]) add_plane(planes[size_t(v1.idx())], pl);
      });
  if (stats) {
    stats->close_merges += n;
    stats->refused += editor.refused;
  }
  return from_openmesh(m);
}

Mesh shrink_toward_model(const Mesh& cage, double step, const ModelClearance& model,
                         RefineStats* stats) {
  OMesh m = to_openmesh(cage);
  SafeCageEditor editor(m, model, std::pow(1e-6 * step * step, 2));
  int moves = 0;
  // A vertex is tried again in the next round only if it or a neighbour moved in this one
  // (otherwise the same moves would be refused again).
  std::vector<uint8_t> active(m.n_vertices(), 1), next(m.n_vertices(), 0);
  for (int round = 0; round < 4; ++round) {
    int moved_this_round = 0;
    std::fill(next.begin(), next.end(), 0);
    for (auto v : m.vertices()) {
      if (!active[size_t(v.idx())]) continue;
      Vec3 normal = Vec3::Zero();
      for (auto f : m.vf_range(v)) {
        Vec3 c[3];
        int k = 0;
        for (auto x : m.fv_range(f)) c[k++] = pos(m, x);
        normal += (c[1] - c[0]).cross(c[2] - c[0]);
      }
      if (normal.norm() == 0.0) continue;
      normal.normalize();
      // The shortest move first: when it is refused (the common case) the longer ones almost
      // always are too, so each refused vertex costs one test.
      const Vec3 p0 = pos(m, v);
      if (!editor.allows(v, p0 - 0.25 * step * normal, HH(), 1.25)) continue;
      for (double t : {step, 0.5 * step, 0.25 * step}) {
        const Vec3 target = p0 - t * normal;
        if (t == 0.25 * step || editor.allows(v, target, HH(), 1.25)) {
          editor.before_change(v);
          m.set_point(v, {target.x(), target.y(), target.z()});
          editor.after_change(v);
          ++moved_this_round;
          next[size_t(v.idx())] = 1;
          for (auto u : m.vv_range(v)) next[size_t(u.idx())] = 1;
          break;
        }
      }
    }
    moves += moved_this_round;
    active.swap(next);
    if (moved_this_round == 0) break;
  }
  if (stats) stats->shrink_moves += moves;
  return from_openmesh(m);
}

}  // namespace cagekit
