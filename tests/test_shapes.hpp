// Synthetic shapes with known answers, and access to the real models of libcgal-demo.
#pragma once
#include <string>

#include "core/mesh/mesh.hpp"

namespace cagekit::test {

Mesh sphere(const Vec3& center, double radius, int levels = 3);       // icosphere
Mesh cylinder(const Vec3& a, const Vec3& b, double radius, int sides = 24);  // closed, capped
Mesh torus(double major, double minor, int nu = 48, int nv = 24);
Mesh axis_box(const Vec3& lo, const Vec3& hi);
Mesh concatenate(const Mesh& a, const Mesh& b);  // overlapping components, as the cow has
Mesh transformed(const Mesh& m, const Mat3& linear, const Vec3& shift);
// `m` with one small triangle (edges 0.01) at (1e8, 0, 0): a piece far from the rest.
Mesh with_stray_triangle(const Mesh& m);
Mat3 rotation(double ax, double ay, double az);   // Euler angles, radians

// Path of a model of libcgal-demo's data/meshes (unpacked at configure time).
std::string cgal_model(const std::string& name);

}  // namespace cagekit::test
