// Wavefront OBJ: "v x y z [w | r g b]" lines are the vertices, "f" lines the polygons, each
// corner "i", "i/t", "i/t/n" or "i//n" with i counted from 1, or from the end when negative
// (relative to the vertices read so far). Every other line (vt, vn, g, o, s, usemtl, mtllib, l,
// p, ...) is ignored. Comments run from '#' to the end of a line.
#include <string>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit::reading {

Mesh read_obj(const Source& source) {
  const std::string_view text = source.bytes;
  const std::string& path = source.path;
  MeshBuilder builder;
  TokenLines lines(source, text, '#');
  auto corrupt = [&](const std::string& what) {
    return Error("cannot read '" + path + "': line " + std::to_string(lines.line()) + ": " + what + " (the file is corrupt)");
  };
  // Faces refer to vertices by number, possibly before they are listed: indices are checked once
  // the vertex count is known.
  std::vector<int64_t> ids;
  std::vector<int64_t> corners;  // per polygon: its size, then its indices (from 0)
  int64_t max_index = -1;
  long max_index_line = 0;
  builder.reserve(text.size() / 64, text.size() / 64);
  while (lines.next()) {
    const auto& t = lines.tokens();
    if (t[0] == "v") {
      if (t.size() < 4) throw corrupt("a vertex ('v') has fewer than three coordinates");
      double xyz[3];
      for (int k = 0; k < 3; ++k) {
        if (!parse_double(t[size_t(1 + k)], xyz[k]))
          throw corrupt("a vertex has '" + shown(t[size_t(1 + k)]) + "' for a coordinate");
        check_coordinate(xyz[k], path, "line", lines.line());
      }
      builder.add_vertex(xyz[0], xyz[1], xyz[2]);
    } else if (t[0] == "f") {
      ids.clear();
      for (size_t k = 1; k < t.size(); ++k) {
        const std::string_view corner = t[k].substr(0, t[k].find('/'));
        int64_t i = 0;
        if (!parse_integer(corner, i) || i == 0)
          throw corrupt("a face has '" + shown(t[k]) + "' for a corner (a vertex number counted from 1)");
        if (i < 0) i += int64_t(builder.vertices());  // relative: -1 is the last vertex so far
        else i -= 1;
        if (i < 0) throw Error("cannot read '" + path + "': line " + std::to_string(lines.line()) +
                               ": a face refers to a vertex index out of range");
        if (i > max_index) max_index = i, max_index_line = lines.line();
        ids.push_back(i);
      }
      if (ids.size() >= 3) {
        corners.push_back(int64_t(ids.size()));
        corners.insert(corners.end(), ids.begin(), ids.end());
      }
    }
  }
  if (max_index >= int64_t(builder.vertices()))
    throw Error("cannot read '" + path + "': line " + std::to_string(max_index_line) +
                ": a face refers to a vertex index out of range (the file has " + std::to_string(builder.vertices()) +
                " vertices)");
  for (size_t at = 0; at < corners.size(); at += size_t(corners[at]) + 1)
    builder.add_polygon(corners.data() + at + 1, size_t(corners[at]));
  return builder.take();
}

}  // namespace cagekit::reading
