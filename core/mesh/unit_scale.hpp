// Scale-free geometry (issue 29): the stages work on coordinates divided by a power of two near
// their magnitude. Dividing by 2^k is exact for normal doubles, so every exact predicate answers
// on the scaled data as on the given data, and no stage meets over- or underflow (squared
// distances of coordinates near 1e150 overflow, products of coordinates near 1e-200 vanish;
// before this, the cow scaled by 1e100 crashed inside CGAL and scaled by 1e-300 ran on).
#pragma once
#include "core/mesh/mesh.hpp"

namespace cagekit {

// 2^e such that the largest finite |coordinate| of the points lies in [0.5, 1) * 2^e; 1 when
// there is none (no point, all zero). Non-finite coordinates are ignored (callers refuse them).
double unit_scale(const Points& points);
double unit_scale(const Points& a, const Points& b);  // of both sets together

// The mesh with its coordinates divided by `unit` (a power of two: exact).
Mesh scaled_down(const Mesh& mesh, double unit);

}  // namespace cagekit
