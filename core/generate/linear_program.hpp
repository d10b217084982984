// Small linear programs (up to three variables) by Seidel's randomized incremental algorithm:
// expected time linear in the number of constraints. Used to place collapsed cage vertices.
#pragma once
#include <vector>

namespace cagekit {

// Minimises c . x over x in R^d (1 <= d <= 3) subject to rows(i) . x >= rhs(i) for every
// constraint i and lo <= x <= hi (a box, which keeps the problem bounded). `rows` holds d
// coefficients per constraint. Returns false when the constraints leave no point (within a
// relative tolerance of 1e-12 of the box size); x is then unspecified. Deterministic: the
// constraint order is shuffled with a fixed seed.
bool minimize_linear(int d, const std::vector<double>& rows, const std::vector<double>& rhs, const double* c,
                     const double* lo, const double* hi, double* x);

}  // namespace cagekit
