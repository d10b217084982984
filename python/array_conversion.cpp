#include "array_conversion.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace cagekit::python {
namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s << (d ? ", " : "") << a.shape(d);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// numpy.asarray(obj), with a message naming the argument when numpy cannot make an array of it
// (ragged nested lists, for example).
py::array as_array(const py::handle& obj, const char* name, const char* what) {
  if (obj.is_none()) throw py::value_error(std::string(name) + " is None; give " + what);
  try {
    return py::module_::import("numpy").attr("asarray")(obj);
  } catch (py::error_already_set& e) {
    throw py::value_error(std::string(name) + " is not an array numpy can read (" + e.what() +
                          "); give " + what);
  }
}

}  // namespace

Points to_points(const py::handle& obj, const char* name, bool allow_empty) {
  const char* what = "an (n, 3) array of vertex positions (float64)";
  py::array a = as_array(obj, name, what);
  const char kind = a.dtype().kind();
  if (a.size() == 0 && allow_empty) return Points(0, 3);
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + " must hold real numbers, got dtype " +
                          dtype_text(a) + "; give " + what);
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(
        std::string(name) + " must be " + what + ", got shape " + shape_text(a) +
        (a.ndim() == 1 && a.size() % 3 == 0 ? "; reshape a flat array with .reshape(-1, 3)" : ""));
  if (a.shape(0) == 0)
    throw py::value_error(std::string(name) + " is empty (shape (0, 3)): give at least one vertex");
  auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d)
    throw py::value_error(std::string(name) + ": numpy could not convert it to float64; give " +
                          what);
  Points V(d.shape(0), 3);
  std::memcpy(V.data(), d.data(), sizeof(double) * size_t(V.size()));
  Eigen::Index bad = 0, first = -1;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(V(i, k))) {
        if (first < 0) first = i;
        ++bad;
      }
  if (bad > 0)
    throw py::value_error(std::string(name) + " has " + std::to_string(bad) + " coordinate" +
                          (bad > 1 ? "s" : "") + " that " + (bad > 1 ? "are" : "is") +
                          " NaN or infinite (the first in row " + std::to_string(first) +
                          "): fix or remove those vertices");
  return V;
}

Triangles to_triangles(const py::handle& obj, const char* name, Eigen::Index vertex_count,
                       bool allow_empty) {
  const char* what = "an (m, 3) array of 0-based vertex indices (integers)";
  py::array a = as_array(obj, name, what);
  if (a.size() == 0 && (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 3))) {
    if (allow_empty) return Triangles(0, 3);
    throw py::value_error(std::string(name) +
                          " is empty: a cage needs faces (a closed triangle mesh); give " + what);
  }
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::value_error(
        std::string(name) + " must hold integer vertex indices, got dtype " + dtype_text(a) +
        (kind == 'f' ? "; pass " + std::string(name) + ".astype(int) if its values are whole"
                     : ""));
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must be " + what + ", got shape " + shape_text(a) +
                          " (polygons: triangulate them first)");
  auto d = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d)
    throw py::value_error(std::string(name) + ": numpy could not convert it to int64; give " +
                          what);
  const int64_t* p = d.data();
  const Eigen::Index m = d.shape(0);
  Triangles F(m, 3);
  Eigen::Index kept = 0;
  for (Eigen::Index f = 0; f < m; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int64_t i = p[3 * f + k];
      if (i < 0 || i >= vertex_count)
        throw py::value_error(
            std::string(name) + "[" + std::to_string(f) + "] refers to vertex " +
            std::to_string(i) + ", but there are " + std::to_string(vertex_count) +
            " vertices (indices are 0-based: 0 to " + std::to_string(vertex_count - 1) + ")");
      F(kept, k) = int(i);
    }
    if (F(kept, 0) != F(kept, 1) && F(kept, 1) != F(kept, 2) && F(kept, 0) != F(kept, 2)) ++kept;
  }
  F.conservativeResize(kept, 3);
  if (kept == 0 && !allow_empty)
    throw py::value_error(
        std::string(name) +
        " has no triangle with three distinct vertices: a cage must be a closed triangle mesh");
  return F;
}

py::array_t<double> from_points(const Points& V) {
  py::array_t<double> a({py::ssize_t(V.rows()), py::ssize_t(3)});
  if (V.size()) std::memcpy(a.mutable_data(), V.data(), sizeof(double) * size_t(V.size()));
  return a;
}

py::array_t<int32_t> from_triangles(const Triangles& F) {
  static_assert(sizeof(int) == sizeof(int32_t), "Triangles holds 32-bit ints");
  py::array_t<int32_t> a({py::ssize_t(F.rows()), py::ssize_t(3)});
  if (F.size()) std::memcpy(a.mutable_data(), F.data(), sizeof(int32_t) * size_t(F.size()));
  return a;
}

std::string to_path(const py::handle& path) {
  return py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
}

}  // namespace cagekit::python
