// Helpers shared by the benchmarks.
#pragma once
#include <chrono>

#include "core/mesh/mesh.hpp"
#include "core/mesh/subdivide.hpp"

namespace cagekit::bench {

inline double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

using cagekit::subdivide_midpoints;
inline Mesh subdivide(const Mesh& m) { return subdivide_midpoints(m); }

}  // namespace cagekit::bench
