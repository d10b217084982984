// libFuzzer target: bytes -> a mesh file (format picked by the first byte) -> load_mesh ->
// generate_cage at a coarse resolution. Any crash, sanitizer report or hang is a bug; clean
// cagekit::Error exceptions are the expected outcome for most inputs. With CAGEKIT_FUZZ_LOAD_ONLY
// set, inputs are only loaded (thousands a second instead of a few: for the readers).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kExt[] = {".off", ".obj", ".ply", ".stl"};
  const std::string path = "/tmp/cagekit-fuzz-" + std::to_string(::getpid()) + kExt[data[0] % 4];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const cagekit::Mesh m = cagekit::load_mesh(path);
    static const bool load_only = std::getenv("CAGEKIT_FUZZ_LOAD_ONLY") != nullptr;
    if (!load_only && m.V.rows() <= 20000) {
      cagekit::GenerateOptions opt;
      opt.resolution = 6 + data[0] % 10;  // small grids: many inputs per second
      (void)cagekit::generate_cage(m, opt);
    }
  } catch (const cagekit::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
