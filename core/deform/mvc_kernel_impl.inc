// Body of the MVC kernel; included by mvc_kernel_avx2.cpp and mvc_kernel_generic.cpp with
// MVC_KERNEL_NAME set to the function to define. Compiled with -ffast-math (so that GCC calls
// libmvec's vector atan2/sin/cos): every divisor is kept away from zero, so no infinity or NaN
// ever arises, and the special cases (on a face, in a face's plane) are explicit comparisons.
#include <cmath>

#include "core/deform/mvc_kernel.hpp"

namespace cagekit::detail {

void MVC_KERNEL_NAME(const MvcCage& cage, const Vec3& x, MvcScratch& s) {
  const int n = int(cage.px.size()), m = int(cage.i0.size());
  const double* px = cage.px.data(), *py = cage.py.data(), *pz = cage.pz.data();
  double* d = s.d.data(), *ux = s.ux.data(), *uy = s.uy.data(), *uz = s.uz.data();
  const double x0 = x.x(), x1 = x.y(), x2 = x.z();
  double dmin = 1e300;
#pragma omp simd reduction(min : dmin)
  for (int j = 0; j < n; ++j) {
    const double a = px[j] - x0, b = py[j] - x1, c = pz[j] - x2;
    const double dj = std::sqrt(a * a + b * b + c * c);
    d[j] = dj;
    const double inv = 1.0 / (dj > 0.0 ? dj : 1.0);
    ux[j] = a * inv;
    uy[j] = b * inv;
    uz[j] = c * inv;
    dmin = dj < dmin ? dj : dmin;
  }
  std::fill(s.w.begin(), s.w.end(), 0.0);
  if (dmin <= cage.vertex_eps) {
    for (int j = 0; j < n; ++j)
      if (d[j] <= cage.vertex_eps) {
        s.w[size_t(j)] = 1.0;
        break;
      }
    return;
  }
  const int* f0 = cage.i0.data(), *f1 = cage.i1.data(), *f2 = cage.i2.data();
  double* __restrict o = s.face_out.data();  // 4 arrays of m: on_face, c0, c1, c2
  double* on_face = o;
  double* c0 = o + m;
  double* c1 = o + 2 * m;
  double* c2 = o + 3 * m;
  const double pi = 3.14159265358979323846;
  // Gather the corners once (plain loop), so that the math below runs on contiguous arrays.
  double* __restrict g = s.corners.data();  // 12 arrays of m: ux, uy, uz, d of corners a, b, c
  for (int f = 0; f < m; ++f) {
    const int a = f0[f], b = f1[f], c = f2[f];
    g[f] = ux[a], g[m + f] = uy[a], g[2 * m + f] = uz[a], g[3 * m + f] = d[a];
    g[4 * m + f] = ux[b], g[5 * m + f] = uy[b], g[6 * m + f] = uz[b], g[7 * m + f] = d[b];
    g[8 * m + f] = ux[c], g[9 * m + f] = uy[c], g[10 * m + f] = uz[c], g[11 * m + f] = d[c];
  }
#pragma omp simd
  for (int f = 0; f < m; ++f) {
    const double ax = g[f], ay = g[m + f], az = g[2 * m + f], da = g[3 * m + f];
    const double bx = g[4 * m + f], by = g[5 * m + f], bz = g[6 * m + f], db = g[7 * m + f];
    const double cx = g[8 * m + f], cy = g[9 * m + f], cz = g[10 * m + f], dc = g[11 * m + f];
    // Angle k is opposite corner k: between the other two unit vectors.
    const double dot0 = bx * cx + by * cy + bz * cz, dot1 = cx * ax + cy * ay + cz * az,
                 dot2 = ax * bx + ay * by + az * bz;
    const double n0x = by * cz - bz * cy, n0y = bz * cx - bx * cz, n0z = bx * cy - by * cx;  // b x c
    const double n1x = cy * az - cz * ay, n1y = cz * ax - cx * az, n1z = cx * ay - cy * ax;  // c x a
    const double n2x = ay * bz - az * by, n2y = az * bx - ax * bz, n2z = ax * by - ay * bx;  // a x b
    const double s0 = std::sqrt(n0x * n0x + n0y * n0y + n0z * n0z);
    const double s1 = std::sqrt(n1x * n1x + n1y * n1y + n1z * n1z);
    const double s2 = std::sqrt(n2x * n2x + n2y * n2y + n2z * n2z);
    const double t0 = std::atan2(s0, dot0), t1 = std::atan2(s1, dot1), t2 = std::atan2(s2, dot2);
    const double det = ax * n0x + ay * n0y + az * n0z;  // a . (b x c)
    const double h = 0.5 * (t0 + t1 + t2);
    const double on = (pi - h < 1e-8) ? 1.0 : 0.0;
    o[f] = on;
    // sin h and cos h from the half angles (no sin/cos call: GCC cannot vectorise sincos).
    const double ca = std::sqrt(0.5 * std::fmax(0.0, 1.0 + dot0)), cb = std::sqrt(0.5 * std::fmax(0.0, 1.0 + dot1)),
                 cc = std::sqrt(0.5 * std::fmax(0.0, 1.0 + dot2));
    const double sa = ca > 0.5 ? s0 / (2.0 * ca) : std::sqrt(0.5 * std::fmax(0.0, 1.0 - dot0));
    const double sb = cb > 0.5 ? s1 / (2.0 * cb) : std::sqrt(0.5 * std::fmax(0.0, 1.0 - dot1));
    const double sc = cc > 0.5 ? s2 / (2.0 * cc) : std::sqrt(0.5 * std::fmax(0.0, 1.0 - dot2));
    const double sab = sa * cb + ca * sb, cab = ca * cb - sa * sb;
    const double sh = sab * cc + cab * sc, ch = cab * cc - sab * sc;
    const double tiny = 1e-300;
    const double e0 = 2.0 * sh * (sh * dot0 - ch * s0) / std::fmax(s1 * s2, tiny) - 1.0;
    const double e1 = 2.0 * sh * (sh * dot1 - ch * s1) / std::fmax(s2 * s0, tiny) - 1.0;
    const double e2 = 2.0 * sh * (sh * dot2 - ch * s2) / std::fmax(s0 * s1, tiny) - 1.0;
    const double sign = det < 0.0 ? -1.0 : 1.0;
    const double q0 = sign * std::sqrt(std::fmax(0.0, 1.0 - e0 * e0));
    const double q1 = sign * std::sqrt(std::fmax(0.0, 1.0 - e1 * e1));
    const double q2 = sign * std::sqrt(std::fmax(0.0, 1.0 - e2 * e2));
    const double qmin = std::fmin(std::fabs(q0), std::fmin(std::fabs(q1), std::fabs(q2)));
    // Faces that do not count: x in the face's plane outside it, or x on it (handled below).
    const double keep = (qmin > 1e-10 ? 1.0 : 0.0) * (1.0 - on);
    // w_k += (theta_k - c_{k+1} theta_{k-1} - c_{k-1} theta_{k+1}) / (d_k sin(theta_{k+1}) s_{k-1})
    // Divisors only matter when the face counts (not in plane: |q| > 1e-10, and s > 0 then).
    const double w0 = (t0 - e1 * t2 - e2 * t1) / std::fmax(std::fabs(da * s1 * q2), tiny) * sign;
    const double w1 = (t1 - e2 * t0 - e0 * t2) / std::fmax(std::fabs(db * s2 * q0), tiny) * sign;
    const double w2 = (t2 - e0 * t1 - e1 * t0) / std::fmax(std::fabs(dc * s0 * q1), tiny) * sign;
    o[m + f] = keep * w0;
    o[2 * m + f] = keep * w1;
    o[3 * m + f] = keep * w2;
  }
  double* w = s.w.data();
  double any_on_face = 0.0;
  for (int f = 0; f < m; ++f) any_on_face += on_face[f];
  if (any_on_face > 0.0) {
    for (int f = 0; f < m; ++f) {
      if (on_face[f] == 0.0) continue;
      const int a = f0[f], b = f1[f], c = f2[f];
      auto sin_angle = [&](int p, int q) {  // |u_p x u_q|
        const double nx = uy[p] * uz[q] - uz[p] * uy[q], ny = uz[p] * ux[q] - ux[p] * uz[q],
                     nz = ux[p] * uy[q] - uy[p] * ux[q];
        return std::sqrt(nx * nx + ny * ny + nz * nz);
      };
      const double wa = sin_angle(b, c) * d[c] * d[b], wb = sin_angle(c, a) * d[a] * d[c],
                   wc = sin_angle(a, b) * d[b] * d[a];
      const double sum = wa + wb + wc;
      w[a] = wa / sum;
      w[b] = wb / sum;
      w[c] = wc / sum;
      return;
    }
  }
  for (int f = 0; f < m; ++f) {
    w[f0[f]] += c0[f];
    w[f1[f]] += c1[f];
    w[f2[f]] += c2[f];
  }
  double sum = 0.0;
  for (int j = 0; j < n; ++j) sum += w[j];
  const double inv = 1.0 / sum;
  for (int j = 0; j < n; ++j) w[j] *= inv;
}

}  // namespace cagekit::detail
