#include "core/deform/mvc_kernel.hpp"

namespace cagekit::detail {

MvcCage::MvcCage(const Mesh& cage) {
  for (Eigen::Index i = 0; i < cage.V.rows(); ++i) {
    px.push_back(cage.V(i, 0));
    py.push_back(cage.V(i, 1));
    pz.push_back(cage.V(i, 2));
  }
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f) {
    i0.push_back(cage.F(f, 0));
    i1.push_back(cage.F(f, 1));
    i2.push_back(cage.F(f, 2));
  }
  vertex_eps = 1e-12 * bounding_diagonal(cage.V);
}

MvcScratch::MvcScratch(const MvcCage& cage)
    : d(cage.px.size()), ux(cage.px.size()), uy(cage.px.size()), uz(cage.px.size()),
      face_out(4 * cage.i0.size()), corners(12 * cage.i0.size()), w(cage.px.size()) {}

void mvc_evaluate(const MvcCage& cage, const Vec3& x, MvcScratch& scratch) {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2) mvc_evaluate_avx2(cage, x, scratch);
  else mvc_evaluate_generic(cage, x, scratch);
}

}  // namespace cagekit::detail
