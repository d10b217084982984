#include "core/generate/linear_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cagekit {
namespace {

// Constraints in the order given (the caller shuffled them once); tol: feasibility slack.
bool solve(int d, const std::vector<double>& rows, const std::vector<double>& rhs, const double* c, const double* lo,
           const double* hi, double tol, double* x) {
  const size_t m = rhs.size();
  for (int k = 0; k < d; ++k) {
    if (lo[k] > hi[k]) return false;
    x[k] = c[k] > 0.0 ? lo[k] : c[k] < 0.0 ? hi[k] : 0.5 * (lo[k] + hi[k]);
  }
  std::vector<double> sub_rows, sub_rhs;
  for (size_t i = 0; i < m; ++i) {
    const double* a = &rows[i * size_t(d)];
    double dot = 0.0, norm = 0.0;
    for (int k = 0; k < d; ++k) dot += a[k] * x[k], norm = std::max(norm, std::abs(a[k]));
    if (dot >= rhs[i] - tol * (norm + std::abs(rhs[i]))) continue;
    // The optimum of the first i + 1 constraints lies on a . x = rhs[i]: eliminate the variable
    // with the largest coefficient and solve the rest in one dimension less.
    int k = 0;
    for (int j = 1; j < d; ++j)
      if (std::abs(a[j]) > std::abs(a[k])) k = j;
    if (norm == 0.0) return false;  // 0 >= rhs > 0
    if (d == 1) {
      const double bound = rhs[i] / a[0];
      // Every earlier constraint held at the old x; intersect the interval anew.
      double l = lo[0], h = hi[0];
      for (size_t j = 0; j <= i; ++j) {
        const double aj = rows[j], bj = rhs[j];
        if (std::abs(aj) <= 1e-300) {
          if (bj > tol * std::abs(bj)) return false;
          continue;
        }
        if (aj > 0.0) l = std::max(l, bj / aj);
        else h = std::min(h, bj / aj);
      }
      if (l > h + tol * (std::abs(l) + std::abs(h) + 1.0)) return false;
      if (l > h) l = h = 0.5 * (l + h);
      x[0] = c[0] > 0.0 ? l : c[0] < 0.0 ? h : std::clamp(bound, l, h);
      continue;
    }
    const int e = d - 1;
    double sub_c[3], sub_lo[3], sub_hi[3], y[3];
    int keep[3], n = 0;
    for (int j = 0; j < d; ++j)
      if (j != k) keep[n++] = j;
    for (int j = 0; j < e; ++j) sub_c[j] = c[keep[j]] - c[k] * a[keep[j]] / a[k], sub_lo[j] = lo[keep[j]], sub_hi[j] = hi[keep[j]];
    sub_rows.clear();
    sub_rhs.clear();
    // x_k = (rhs[i] - sum_j a_j x_j) / a_k, substituted in earlier rows and in lo_k <= x_k <= hi_k.
    auto add = [&](const double* r, double b) {
      for (int j = 0; j < e; ++j) sub_rows.push_back(r[keep[j]] - r[k] * a[keep[j]] / a[k]);
      sub_rhs.push_back(b - r[k] * rhs[i] / a[k]);
    };
    for (size_t j = 0; j < i; ++j) add(&rows[j * size_t(d)], rhs[j]);
    double unit[3] = {0, 0, 0};
    unit[k] = 1.0;
    add(unit, lo[k]);
    unit[k] = -1.0;
    add(unit, -hi[k]);
    if (!solve(e, sub_rows, sub_rhs, sub_c, sub_lo, sub_hi, tol, y)) return false;
    double rest = rhs[i];
    for (int j = 0; j < e; ++j) x[keep[j]] = y[j], rest -= a[keep[j]] * y[j];
    x[k] = rest / a[k];
  }
  return true;
}

}  // namespace

bool minimize_linear(int d, const std::vector<double>& rows, const std::vector<double>& rhs, const double* c,
                     const double* lo, const double* hi, double* x) {
  const size_t m = rhs.size();
  std::vector<size_t> order(m);
  for (size_t i = 0; i < m; ++i) order[i] = i;
  uint64_t state = 0x9e3779b97f4a7c15ull;  // a fixed shuffle: the same answer every run
  for (size_t i = m; i > 1; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(order[i - 1], order[size_t(state >> 33) % i]);
  }
  std::vector<double> r(rows.size()), b(m);
  for (size_t i = 0; i < m; ++i) {
    b[i] = rhs[order[i]];
    for (int k = 0; k < d; ++k) r[i * size_t(d) + size_t(k)] = rows[order[i] * size_t(d) + size_t(k)];
  }
  return solve(d, r, b, c, lo, hi, 1e-12, x);
}

}  // namespace cagekit
