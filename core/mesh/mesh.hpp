// Plain mesh data shared by every stage: a triangle mesh or, with no faces, a point cloud.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace cagekit {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// #V x 3 vertex positions (model units).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
// #F x 3 vertex indices into Points, counter-clockwise seen from outside for closed meshes.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Mesh {
  Points V;
  Triangles F;  // empty: V is a point cloud
};

// Every failure caused by input (bad file, bad parameter, cap exceeded) is reported as an Error
// whose message names the problem and what to do; callers keep their previous state.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by a stage whose progress callback asked to stop.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

inline Vec3 vertex(const Mesh& m, int i) { return m.V.row(i).transpose(); }

// Vertices no face uses: every vertex of a point cloud, and stray points of a mesh (a file may
// list more vertices than its faces use). They are part of the model to enclose.
std::vector<int> loose_vertices(const Mesh& m);

// Reorders the vertices by their coordinates (lexicographically) and the faces by their vertex
// indices, each face starting at its smallest index (orientation kept): the same mesh, in an
// order that does not depend on how a library produced it (results that break ties by index,
// such as refinement, then repeat from run to run).
void sort_canonically(Mesh& m);

// Axis-aligned bounding box diagonal length (0 for an empty mesh).
double bounding_diagonal(const Points& V);

}  // namespace cagekit
