// STL, binary (80-byte header, a triangle count, 50 bytes a triangle: the size says which; a
// count of 0 with whole triangles after it, or under 50 bytes of padding, are taken too) or
// ASCII ("solid", then facets of "vertex x y z" lines in "outer loop" ... "endloop", keywords in
// any case). STL lists each triangle's corners by position: corners at the same position become
// one vertex, numbered in the order they first appear. Anything else (a renamed image, say) is
// refused as what it is.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit::reading {
namespace {

// Corners to vertices: an open-addressing table from a position to its vertex number, kept at
// most half full (a closed mesh has about one vertex per six corners).
class VertexMerger {
 public:
  VertexMerger(MeshBuilder& builder, size_t corners) : builder_(builder) {
    resize(std::max<size_t>(64, corners / 3));
  }
  int64_t vertex(double x, double y, double z) {
    x += 0.0, y += 0.0, z += 0.0;  // -0 and 0 are one position
    if (2 * (builder_.vertices() + 1) > slots_.size()) resize(2 * slots_.size());
    for (size_t s = slot(x, y, z);; s = (s + 1) & (slots_.size() - 1)) {
      const int32_t v = slots_[s];
      if (v < 0) {
        slots_[s] = int32_t(builder_.vertices());
        builder_.add_vertex(x, y, z);
        return slots_[s];
      }
      const double* p = builder_.vertex(size_t(v));
      if (p[0] == x && p[1] == y && p[2] == z) return v;
    }
  }

 private:
  static uint64_t bits(double d) {
    uint64_t b;
    std::memcpy(&b, &d, 8);
    return b;
  }
  size_t slot(double x, double y, double z) const {
    uint64_t h = bits(x) ^ (bits(y) * 0x9E3779B97F4A7C15ull) ^ (bits(z) * 0xC2B2AE3D27D4EB4Full);
    h ^= h >> 33, h *= 0xff51afd7ed558ccdull, h ^= h >> 33, h *= 0xc4ceb9fe1a85ec53ull, h ^= h >> 33;  // murmur's mix
    return size_t(h) & (slots_.size() - 1);
  }
  void resize(size_t at_least) {
    size_t n = 64;
    while (n < at_least) n *= 2;
    slots_.assign(n, -1);
    for (size_t v = 0; v < builder_.vertices(); ++v) {
      const double* p = builder_.vertex(v);
      size_t s = slot(p[0], p[1], p[2]);
      while (slots_[s] >= 0) s = (s + 1) & (n - 1);
      slots_[s] = int32_t(v);
    }
  }
  MeshBuilder& builder_;
  std::vector<int32_t> slots_;
};

// The triangle count in a binary STL's header (little-endian, as the format and x86).
uint32_t declared_triangles(std::string_view bytes) {
  uint32_t triangles = 0;
  std::memcpy(&triangles, bytes.data() + 80, 4);
  return triangles;
}

bool same_letters(std::string_view token, std::string_view lower_keyword) {
  return token.size() == lower_keyword.size() &&
         std::equal(token.begin(), token.end(), lower_keyword.begin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// "solid" in any case (after a UTF-8 byte-order mark and blanks), then a facet or endsolid in
// the first 64 KiB.
bool looks_ascii(std::string_view bytes) {
  size_t start = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  start = bytes.find_first_not_of(" \t\r\n", start);
  if (start == std::string_view::npos) return false;
  std::string head(bytes.substr(start, 65536));
  for (char& c : head) c = char(std::tolower(static_cast<unsigned char>(c)));
  return head.compare(0, 5, "solid") == 0 &&
         (head.find("facet") != std::string::npos || head.find("endsolid", 5) != std::string::npos);
}

// "a PNG image" or "a JPEG image" for a file that starts as one, else null.
const char* image_kind(std::string_view bytes) {
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return "a PNG image";
  if (bytes.compare(0, 3, "\xff\xd8\xff") == 0) return "a JPEG image";
  return nullptr;
}

Error not_stl(std::string_view bytes, const std::string& path) {
  const char* image = image_kind(bytes);
  const std::string what = image ? std::string("it is ") + image
                                 : "it is neither ASCII STL (\"solid\" and facets) nor binary STL (84 bytes plus 50 a triangle)";
  return Error("cannot read '" + path + "': not an STL file (" + what + "); open a mesh in OBJ, OFF, PLY or STL format");
}

// The first n triangles (the caller checked the size).
Mesh read_binary(const Source& source, size_t n) {
  const std::string_view bytes = source.bytes;
  const std::string& path = source.path;
  MeshBuilder builder;
  builder.reserve(n / 2, n);
  VertexMerger merge(builder, 3 * n);
  for (size_t t = 0; t < n; ++t) {
    if ((t & 0xffff) == 0) source.report(84 + 50 * t);
    const char* at = bytes.data() + 84 + 50 * t + 12;  // after the normal
    int64_t ids[3];
    for (int k = 0; k < 3; ++k) {
      float p[3];
      std::memcpy(p, at + 12 * k, 12);
      for (float c : p) check_coordinate(c, path, "triangle", t);
      ids[k] = merge.vertex(p[0], p[1], p[2]);
    }
    builder.add_polygon(ids, 3);
  }
  return builder.take();
}

Mesh read_ascii(const Source& source) {
  const std::string_view text = source.bytes;
  const std::string& path = source.path;
  MeshBuilder builder;
  VertexMerger merge(builder, text.size() / 40);  // a "vertex" line takes 20 bytes or more
  TokenLines lines(source, text, 0);
  std::vector<int64_t> loop;
  bool in_loop = false;
  while (lines.next()) {
    const auto& t = lines.tokens();
    if (same_letters(t[0], "vertex")) {
      if (!in_loop || t.size() < 4)
        throw Error("cannot read '" + path + "': line " + std::to_string(lines.line()) +
                    ": a vertex outside an outer loop or with fewer than three coordinates (the file is corrupt)");
      double p[3];
      for (int k = 0; k < 3; ++k) {
        if (!parse_double(t[size_t(1 + k)], p[k]))
          throw Error("cannot read '" + path + "': line " + std::to_string(lines.line()) + ": a vertex has '" +
                      shown(t[size_t(1 + k)]) + "' for a coordinate (the file is corrupt)");
        check_coordinate(p[k], path, "line", lines.line());
      }
      loop.push_back(merge.vertex(p[0], p[1], p[2]));
    } else if (same_letters(t[0], "outer")) {
      in_loop = true;
      loop.clear();
    } else if (same_letters(t[0], "endloop")) {
      builder.add_polygon(loop.data(), loop.size());
      in_loop = false;
    }
  }
  if (in_loop) throw Error("cannot read '" + path + "': the file is truncated (it ends inside a facet)");
  return builder.take();
}

}  // namespace

Mesh read_stl(const Source& source) {
  const std::string_view bytes = source.bytes;
  const size_t size = bytes.size();
  const uint32_t n = size >= 84 ? declared_triangles(bytes) : 0;
  const double declared_size = 84.0 + 50.0 * double(n);
  if (size >= 84 && declared_size == double(size)) return read_binary(source, n);
  if (looks_ascii(bytes)) return read_ascii(source);
  if (size < 84 || image_kind(bytes)) throw not_stl(bytes, source.path);
  // Binary with a size that does not match its count: a count left at 0 (streaming writers), a
  // few bytes of padding, or else a file cut short or no STL at all.
  const size_t whole = (size - 84) / 50;
  if (n == 0 && (size - 84) % 50 == 0) return read_binary(source, whole);
  if (declared_size < double(size) && double(size) - declared_size < 50.0) return read_binary(source, n);
  throw Error("cannot read '" + source.path + "': as binary STL its header declares " + std::to_string(n) +
              " triangles, and the file has room for " + std::to_string(whole) +
              (declared_size > double(size) ? ": the file is truncated or is not STL" : ": its triangle count is wrong or it is not STL"));
}

}  // namespace cagekit::reading
