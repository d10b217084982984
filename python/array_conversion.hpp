// numpy arrays <-> core's Points and Triangles, for the Python module. Every check raises
// ValueError (py::value_error) with a message that says which argument is wrong, how, and what to
// do.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "core/mesh/mesh.hpp"

namespace cagekit::python {

namespace py = pybind11;

// An (n, 3) array-like of finite numbers (any real dtype; copied as float64), n >= 1 unless
// `allow_empty`. `name` names the argument in messages ("V", "cage_V", ...).
Points to_points(const py::handle& array, const char* name, bool allow_empty = false);

// An (m, 3) array-like of integer vertex indices (any integer dtype) into `vertex_count`
// vertices, 0-based. m = 0 is allowed when `allow_empty` (a point cloud). Triangles with a
// repeated vertex are dropped, as the file readers drop them (they bound no area), so arrays
// give the cage a file with the same numbers gives.
Triangles to_triangles(const py::handle& array, const char* name, Eigen::Index vertex_count,
                       bool allow_empty);

// Copies to new numpy arrays: (n, 3) float64 and (m, 3) int32.
py::array_t<double> from_points(const Points& V);
py::array_t<int32_t> from_triangles(const Triangles& F);

// os.fspath(path) as a string: str, bytes or a pathlib.Path (TypeError otherwise).
std::string to_path(const py::handle& path);

}  // namespace cagekit::python
