// Wavefront OBJ: "v x y z [w | r g b]" lines are the vertices, "f" lines the polygons, each
// corner "i", "i/t", "i/t/n" or "i//n" with i counted from 1, or from the end when negative
// (relative to the vertices read so far). Every other line (vt, vn, g, o, s, usemtl, mtllib, l,
// p, ...) is ignored. Comments run from '#' to the end of a line.
#include <string>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit::reading {
namespace {

// "i", "i/t", "i/t/n" or "i//n", each part digits with an optional sign.
bool corner_syntax_ok(std::string_view c) {
  int parts = 0;
  size_t at = 0;
  std::string_view piece[3];
  while (parts < 3) {
    const size_t slash = c.find('/', at);
    piece[parts++] = c.substr(at, slash == std::string_view::npos ? std::string_view::npos : slash - at);
    if (slash == std::string_view::npos) break;
    at = slash + 1;
    if (parts == 3) return false;  // a fourth part
  }
  auto number = [](std::string_view p) {
    if (!p.empty() && (p[0] == '-' || p[0] == '+')) p.remove_prefix(1);
    return !p.empty() && p.find_first_not_of("0123456789") == std::string_view::npos;
  };
  if (!number(piece[0])) return false;
  if (parts == 2) return number(piece[1]);
  if (parts == 3) return (piece[1].empty() || number(piece[1])) && number(piece[2]);
  return true;
}

}  // namespace

Mesh read_obj(const Source& source) {
  const std::string_view text = source.bytes;
  const std::string& path = source.path;
  MeshBuilder builder;
  TokenLines lines(source, text, '#');
  auto corrupt = [&](const std::string& what) {
    return Error("cannot read '" + path + "': line " + std::to_string(lines.line()) + ": " + what + " (the file is corrupt)");
  };
  // Whether the text ends with a line break: a file cut short does not, and a broken last line
  // is then a truncation.
  const bool ends_line = !text.empty() && (text.back() == '\n' || text.back() == '\r');
  auto truncated_or_corrupt = [&](const std::string& what) {
    if (lines.offset() >= text.size() && !ends_line)
      return Error("cannot read '" + path + "': it is truncated: its last line " + std::to_string(lines.line()) +
                   " is cut short (" + what + ")");
    return corrupt(what);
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
      if (t.size() < 4) throw truncated_or_corrupt("a vertex ('v') has fewer than three coordinates");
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
        if (!corner_syntax_ok(t[k]))
          throw truncated_or_corrupt("a face has '" + shown(t[k]) + "' for a corner (i, i/t, i/t/n or i//n)");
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
      } else if (lines.offset() >= text.size() && !ends_line) {
        throw truncated_or_corrupt("the last face has " + std::to_string(ids.size()) + " corners");
      }
    }
  }
  // A file cut short ends mid-line; without faces it would be taken for a point cloud.
  if (!ends_line && corners.empty() && builder.vertices() > 0)
    throw Error("cannot read '" + path + "': it is truncated: it ends mid-line after " +
                std::to_string(builder.vertices()) + " vertices and no face (a whole OBJ ends with a line break)");
  if (max_index >= int64_t(builder.vertices()))
    throw Error("cannot read '" + path + "': line " + std::to_string(max_index_line) +
                ": a face refers to a vertex index out of range (the file has " + std::to_string(builder.vertices()) +
                " vertices)");
  for (size_t at = 0; at < corners.size(); at += size_t(corners[at]) + 1)
    builder.add_polygon(corners.data() + at + 1, size_t(corners[at]));
  return builder.take();
}

}  // namespace cagekit::reading
