// Body of the Green coordinate kernel; included by green_kernel_avx2.cpp and
// green_kernel_generic.cpp with GREEN_KERNEL_NAME set to the function to define. Compiled with
// -ffast-math (so that GCC calls libmvec's vector log and atan2): every divisor and logarithm's
// argument is kept away from zero, so no infinity or NaN arises.
#include <algorithm>
#include <cmath>

#include "core/deform/green_kernel.hpp"

namespace cagekit::detail {

void GREEN_KERNEL_NAME(const GreenCage& cage, const Vec3& x, GreenScratch& s) {
  const int n = cage.vertices, ne = cage.edges, m = cage.faces;
  const double x0 = x.x(), x1 = x.y(), x2 = x.z(), tiny = cage.tiny, tiny2 = tiny * tiny;
  const double inv_4pi = 1.0 / (4.0 * 3.14159265358979323846);
  double* __restrict rx = s.rx.data(), *__restrict ry = s.ry.data(), *__restrict rz = s.rz.data(),
                     *__restrict r = s.r.data();
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double a = cage.px[size_t(i)] - x0, b = cage.py[size_t(i)] - x1, c = cage.pz[size_t(i)] - x2;
    rx[i] = a, ry[i] = b, rz[i] = c;
    r[i] = std::sqrt(a * a + b * b + c * c);
  }
  // Per edge: L_e = log((R_b + l_b) / (R_a + l_a)) (l the positions along the edge's direction,
  // R the distances to x), each sum taken as rho^2 / (R - l) where l < 0 (no cancellation), and
  // rho, the distance from x to the edge's line.
  double* __restrict log_term = s.log_term.data(), *__restrict rho = s.rho.data();
  const int* ea = cage.ea.data(), *eb = cage.eb.data();
  const double* dx = cage.dx.data(), *dy = cage.dy.data(), *dz = cage.dz.data();
#pragma omp simd
  for (int e = 0; e < ne; ++e) {
    const int a = ea[e], b = eb[e];
    const double ax = rx[a], ay = ry[a], az = rz[a], bx = rx[b], by = ry[b], bz = rz[b];
    const double la = ax * dx[e] + ay * dy[e] + az * dz[e], lb = bx * dx[e] + by * dy[e] + bz * dz[e];
    const double cx = ay * dz[e] - az * dy[e], cy = az * dx[e] - ax * dz[e], cz = ax * dy[e] - ay * dx[e];
    const double rho2 = std::fmax(cx * cx + cy * cy + cz * cz, tiny2);
    const double num = lb > 0.0 ? r[b] + lb : rho2 / std::fmax(r[b] - lb, tiny);
    const double den = la > 0.0 ? r[a] + la : rho2 / std::fmax(r[a] - la, tiny);
    log_term[e] = std::log(std::fmax(num, tiny2) / std::fmax(den, tiny2));
    rho[e] = std::sqrt(rho2);
  }
  // Gather each face's corners and edges once (plain loop), so that the face loop runs on
  // contiguous arrays.
  double* __restrict g = s.gather.data();
  for (int f = 0; f < m; ++f) {
    const int c[3] = {cage.f0[size_t(f)], cage.f1[size_t(f)], cage.f2[size_t(f)]};
    const int e[3] = {cage.fe0[size_t(f)], cage.fe1[size_t(f)], cage.fe2[size_t(f)]};
    for (int k = 0; k < 3; ++k) {
      g[(4 * k) * m + f] = rx[c[k]], g[(4 * k + 1) * m + f] = ry[c[k]], g[(4 * k + 2) * m + f] = rz[c[k]];
      g[(4 * k + 3) * m + f] = r[c[k]];
      g[(12 + k) * m + f] = log_term[e[k]], g[(15 + k) * m + f] = rho[e[k]];
    }
  }
  double* __restrict o = s.out.data();  // 4 arrays of m: psi, phi contributions of corners 0, 1, 2
  const double* nxp = cage.nx.data(), *nyp = cage.ny.data(), *nzp = cage.nz.data();
  const double *m0x = cage.mx[0].data(), *m0y = cage.my[0].data(), *m0z = cage.mz[0].data();
  const double *m1x = cage.mx[1].data(), *m1y = cage.my[1].data(), *m1z = cage.mz[1].data();
  const double *m2x = cage.mx[2].data(), *m2y = cage.my[2].data(), *m2z = cage.mz[2].data();
#pragma omp simd
  for (int f = 0; f < m; ++f) {
    const double ax = g[f], ay = g[m + f], az = g[2 * m + f], ra = g[3 * m + f];
    const double bx = g[4 * m + f], by = g[5 * m + f], bz = g[6 * m + f], rb = g[7 * m + f];
    const double cx = g[8 * m + f], cy = g[9 * m + f], cz = g[10 * m + f], rc = g[11 * m + f];
    const double L0 = g[12 * m + f], L1 = g[13 * m + f], L2 = g[14 * m + f];
    const double p0 = g[15 * m + f], p1 = g[16 * m + f], p2 = g[17 * m + f];
    const double fnx = nxp[f], fny = nyp[f], fnz = nzp[f];
    // The face's integral of 1/r: sum over edges of (distance of x's projection inside the
    // edge) L_e, minus |h| times the solid angle (van Oosterom and Strackee).
    const double h = ax * fnx + ay * fny + az * fnz;
    const double d0 = ax * m0x[f] + ay * m0y[f] + az * m0z[f];
    const double d1 = bx * m1x[f] + by * m1y[f] + bz * m1z[f];
    const double d2 = cx * m2x[f] + cy * m2y[f] + cz * m2z[f];
    // q_k = r_{k+1} x r_k (the paper's N_k before normalising)
    const double q0x = by * az - bz * ay, q0y = bz * ax - bx * az, q0z = bx * ay - by * ax;  // b x a
    const double q1x = cy * bz - cz * by, q1y = cz * bx - cx * bz, q1z = cx * by - cy * bx;  // c x b
    const double q2x = ay * cz - az * cy, q2y = az * cx - ax * cz, q2z = ax * cy - ay * cx;  // a x c
    const double det = -(cx * q0x + cy * q0y + cz * q0z);  // a . (b x c)
    const double denom = ra * rb * rc + (ax * bx + ay * by + az * bz) * rc + (ax * cx + ay * cy + az * cz) * rb +
                         (bx * cx + by * cy + bz * cz) * ra;
    const double omega = std::fabs(2.0 * std::atan2(det, denom));
    const double psi = inv_4pi * (d0 * L0 + d1 * L1 + d2 * L2 - std::fabs(h) * omega);
    const double i0 = -inv_4pi * p0 * L0, i1 = -inv_4pi * p1 * L1, i2 = -inv_4pi * p2 * L2;
    const double l0 = std::sqrt(q0x * q0x + q0y * q0y + q0z * q0z), l1 = std::sqrt(q1x * q1x + q1y * q1y + q1z * q1z),
                 l2 = std::sqrt(q2x * q2x + q2y * q2y + q2z * q2z);
    const double s0 = 1.0 / std::fmax(l0, tiny2), s1 = 1.0 / std::fmax(l1, tiny2), s2 = 1.0 / std::fmax(l2, tiny2);
    const double N0x = q0x * s0, N0y = q0y * s0, N0z = q0z * s0;
    const double N1x = q1x * s1, N1y = q1y * s1, N1z = q1z * s1;
    const double N2x = q2x * s2, N2y = q2y * s2, N2z = q2z * s2;
    // w = n I + sum_k N_k II_k, with I = -psi
    const double wx = -psi * fnx + N0x * i0 + N1x * i1 + N2x * i2;
    const double wy = -psi * fny + N0y * i0 + N1y * i1 + N2y * i2;
    const double wz = -psi * fnz + N0z * i0 + N1z * i1 + N2z * i2;
    const double keep = (wx * wx + wy * wy + wz * wz > 1e4 * tiny2) ? 1.0 : 0.0;  // |w| > 1e-12 diag
    // phi_k += (N_{k+1} . w) / (N_{k+1} . r_k)
    const double e0 = N1x * ax + N1y * ay + N1z * az, e1 = N2x * bx + N2y * by + N2z * bz,
                 e2 = N0x * cx + N0y * cy + N0z * cz;
    const double k0 = std::fabs(e0) > tiny ? keep : 0.0, k1 = std::fabs(e1) > tiny ? keep : 0.0,
                 k2 = std::fabs(e2) > tiny ? keep : 0.0;
    o[f] = psi;
    o[m + f] = k0 * (N1x * wx + N1y * wy + N1z * wz) / (k0 > 0.0 ? e0 : 1.0);
    o[2 * m + f] = k1 * (N2x * wx + N2y * wy + N2z * wz) / (k1 > 0.0 ? e1 : 1.0);
    o[3 * m + f] = k2 * (N0x * wx + N0y * wy + N0z * wz) / (k2 > 0.0 ? e2 : 1.0);
  }
  std::fill(s.phi.begin(), s.phi.end(), 0.0);
  for (int f = 0; f < m; ++f) {
    s.psi[size_t(f)] = o[f];
    s.phi[size_t(cage.f0[size_t(f)])] += o[m + f];
    s.phi[size_t(cage.f1[size_t(f)])] += o[2 * m + f];
    s.phi[size_t(cage.f2[size_t(f)])] += o[3 * m + f];
  }
}

}  // namespace cagekit::detail
