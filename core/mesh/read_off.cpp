// ASCII OFF and its variants with extras after each position (COFF, NOFF, STOFF, ...):
//   the keyword; the vertex, face and edge counts (three tokens, on the keyword's line or after
//   it; the unused edge count may be left out); one vertex per line, its first three numbers
//   the position (the rest of the line is the variant's colour, normal or texture coordinates);
//   then the faces, a vertex count k and k indices, one face per line, values after the indices
//   (colours) ignored. Faces that share lines (one stream of counts and indices) are read as
//   such when the stream holds exactly the declared faces. Lines after the declared faces are
//   ignored with a warning (the counts are wrong). Comments run from '#' to the end of a
//   line. 4OFF, nOFF and binary OFF are refused with a message that says so.
#include <algorithm>
#include <cstring>
#include <future>
#include <string>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit::reading {
namespace {

// The keyword's variant: [ST][C][N][4][n]OFF; false for any other token.
bool parse_keyword(std::string_view k, bool& homogeneous, bool& dimension) {
  auto skip = [&](std::string_view prefix) {
    const bool has = k.substr(0, prefix.size()) == prefix;
    if (has) k.remove_prefix(prefix.size());
    return has;
  };
  skip("ST");
  skip("C");
  skip("N");
  homogeneous = skip("4");
  dimension = skip("n");
  return k == "OFF" || k == "off";
}

// The tokens of the lines, one after the other.
class TokenStream {
 public:
  explicit TokenStream(TokenLines& lines) : lines_(lines) {}
  bool next(std::string_view& t) {
    while (i_ >= lines_.tokens().size()) {
      if (!lines_.next()) return false;
      i_ = 0;
    }
    t = lines_.tokens()[i_++];
    return true;
  }
  bool line_done() const { return i_ >= lines_.tokens().size(); }

 private:
  TokenLines& lines_;
  size_t i_ = 0;
};

class OffReader {
 public:
  explicit OffReader(const Source& source) : source_(source), text_(source.bytes), path_(source.path) {}

  Mesh read() {
    TokenLines lines(source_, text_, '#');
    if (!lines.next()) throw Error("cannot read '" + path_ + "': the file holds no vertices");
    bool homogeneous = false, dimension = false;
    if (!parse_keyword(lines.tokens()[0], homogeneous, dimension))
      throw Error("cannot read '" + path_ + "': it does not start with the OFF keyword (it starts with '" +
                  shown(lines.tokens()[0]) + "'); the file is not OFF or is corrupt");
    if (homogeneous || dimension || (lines.tokens().size() > 1 && lines.tokens()[1] == "BINARY"))
      throw Error("cannot read '" + path_ + "': " + (homogeneous ? "4OFF (homogeneous coordinates)" : dimension ? "nOFF (a dimension before the counts)" : "binary OFF") +
                  " is not supported; save the model as ASCII OFF, OBJ, PLY or STL");
    read_counts(lines);
    builder_.reserve(size_t(nv_), size_t(nf_));
    // The faces on a second thread meanwhile, from where the vertex lines end (found by a scan
    // for line ends): the two write different parts of the builder. An error in the vertices
    // comes first, as it would reading in order. Only the vertices report progress.
    size_t faces_at = lines.offset();
    long faces_line = lines.line() + 1;
    const bool found = skip_vertex_lines(faces_at, faces_line);
    std::future<void> faces;
    if (found && nf_ > 0)
      faces = std::async(std::launch::async, [&] {
        const Source quiet{source_.bytes, source_.path, no_progress_};
        read_faces(quiet, faces_at, faces_line);
      });
    try {
      read_vertices(lines);
    } catch (...) {
      if (faces.valid()) faces.wait();
      throw;
    }
    if (faces.valid()) faces.get();
    else read_faces(source_, lines.offset(), lines.line() + 1);
    if (more_from_line_ > 0)
      source_.warn("'" + path_ + "' holds more after the " + std::to_string(nf_) + " faces its header declares (from line " +
                   std::to_string(more_from_line_) + "); that part is ignored: check the header's counts");
    return builder_.take();
  }

 private:
  Error corrupt(long line, const std::string& what) const {
    return Error("cannot read '" + path_ + "': line " + std::to_string(line) + ": " + what + " (the file is corrupt)");
  }
  Error truncated(const std::string& what, int64_t declared, int64_t held) const {
    return Error("cannot read '" + path_ + "': the file is truncated (its header declares " + std::to_string(declared) +
                 " " + what + ", it holds " + std::to_string(held) + ")");
  }

  void read_counts(TokenLines& lines) {
    TokenStream tokens(lines);
    std::string_view t;
    (void)tokens.next(t);  // the keyword
    int64_t counts[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      int64_t& c = counts[i];
      const bool line_start = tokens.line_done();
      if (!tokens.next(t)) throw Error("cannot read '" + path_ + "': the file is truncated (it ends in its header)");
      // Some writers leave out the edge count: a line of three or more values after the vertex
      // and face counts is the first vertex.
      if (i == 2 && line_start && lines.tokens().size() >= 3) {
        first_vertex_read_ = true;
        break;
      }
      if (!parse_integer(t, c))
        throw corrupt(lines.line(), "the header's vertex, face and edge counts are not three whole numbers ('" +
                                        shown(t) + "')");
      if (c < 0)
        throw Error("cannot read '" + path_ + "': its header declares a negative count (" + std::string(t) +
                    "); the file is corrupt");
    }
    if (!first_vertex_read_ && !tokens.line_done()) throw corrupt(lines.line(), "values after the vertex, face and edge counts");
    nv_ = counts[0], nf_ = counts[1];
    // A count the file cannot hold would reserve memory for nothing (a vertex line holds at
    // least 6 bytes, a face line 8).
    if (double(nv_) * 6.0 + double(nf_) * 8.0 > double(text_.size()) + 64.0 || nv_ > INT32_MAX)
      throw Error("cannot read '" + path_ + "': the file is truncated or its header is wrong (it declares " +
                  std::to_string(nv_) + " vertices and " + std::to_string(nf_) + " faces, more than its " +
                  std::to_string(text_.size()) + " bytes can hold)");
  }

  // Moves `at` (and `line`) past the next nv_ lines that hold a token, as TokenLines would;
  // false when the text ends first (read_vertices then says what is wrong).
  bool skip_vertex_lines(size_t& at, long& line) const {
    const char* base = text_.data();
    for (int64_t v = first_vertex_read_ ? 1 : 0; v < nv_;) {
      if (at >= text_.size()) return false;
      const void* nl = std::memchr(base + at, '\n', text_.size() - at);
      const size_t eol = nl ? size_t(static_cast<const char*>(nl) - base) : text_.size();
      for (size_t i = at; i < eol && base[i] != '#'; ++i)
        if (!is_space(base[i])) {
          ++v;
          break;
        }
      at = eol + 1, ++line;
    }
    return true;
  }

  void read_vertices(TokenLines& lines) {
    for (int64_t v = 0; v < nv_; ++v) {
      if (!(v == 0 && first_vertex_read_) && !lines.next()) throw truncated("vertices", nv_, v);
      const auto& t = lines.tokens();
      if (t.size() < 3) {
        if (lines.offset() >= text_.size()) throw truncated("vertices", nv_, v);  // the last line, cut
        throw corrupt(lines.line(), "vertex " + std::to_string(v) + " is not a line of three or more numbers");
      }
      double xyz[3];
      for (int k = 0; k < 3; ++k) {
        if (!parse_double(t[size_t(k)], xyz[k]))
          throw corrupt(lines.line(), "vertex " + std::to_string(v) + " has '" + shown(t[size_t(k)]) + "' for a coordinate");
        check_coordinate(xyz[k], path_, "line", lines.line());
      }
      builder_.add_vertex(xyz[0], xyz[1], xyz[2]);
    }
  }

  // A face's vertex count (1 to the vertex count) or index (below it).
  bool count(std::string_view t, int64_t& k) const { return parse_integer(t, k) && k >= 1 && k <= nv_; }
  bool index(std::string_view t, int64_t& i) const { return parse_integer(t, i) && i >= 0 && i < nv_; }
  Error bad_count(long line, int64_t f, std::string_view t) const {
    return corrupt(line, "face " + std::to_string(f) + " starts with '" + shown(t) +
                             "', not a vertex count from 1 to " + std::to_string(nv_));
  }
  Error bad_index(long line, int64_t f, std::string_view t) const {
    return corrupt(line, "face " + std::to_string(f) + " refers to vertex '" + shown(t) +
                             "', which is not an index below " + std::to_string(nv_));
  }

  // Line by line first (the common file: one face per line, nothing after its indices). Values
  // after a face's indices are either colours (cut off) or further faces (the stream).
  void read_faces(const Source& source, size_t offset, long first_line) {
    const std::string_view section = text_.substr(std::min(offset, text_.size()));
    bool cut = false;
    try {
      read_faces_by_line(source, section, first_line, false, cut);
      if (!cut) return;
    } catch (const Error&) {
      if (read_faces_as_stream(source, section, first_line)) return;
      throw;
    }
    if (read_faces_as_stream(source, section, first_line)) return;
    read_faces_by_line(source, section, first_line, true, cut);
  }

  void read_faces_by_line(const Source& source, std::string_view section, long first_line, bool cut_values, bool& cut) {
    builder_.clear_triangles();
    more_from_line_ = 0;
    TokenLines lines(source, section, '#', first_line);
    std::vector<int64_t> ids;
    for (int64_t f = 0; f < nf_; ++f) {
      if (!lines.next()) throw truncated("faces", nf_, f);
      const auto& t = lines.tokens();
      int64_t k = 0;
      if (!count(t[0], k)) throw bad_count(lines.line(), f, t[0]);
      if (int64_t(t.size()) < 1 + k) {
        if (lines.offset() >= section.size()) throw truncated("faces", nf_, f);
        throw corrupt(lines.line(), "face " + std::to_string(f) + " has fewer than its " + std::to_string(k) + " indices");
      }
      cut |= int64_t(t.size()) > 1 + k;
      if (cut && !cut_values) return;
      ids.resize(size_t(k));
      for (int64_t i = 0; i < k; ++i)
        if (!index(t[size_t(1 + i)], ids[size_t(i)])) throw bad_index(lines.line(), f, t[size_t(1 + i)]);
      builder_.add_polygon(ids.data(), ids.size());
    }
    if (lines.next()) more_from_line_ = lines.line();
  }

  // True when the face lines are exactly the declared faces as one stream of tokens.
  bool read_faces_as_stream(const Source& source, std::string_view section, long first_line) {
    builder_.clear_triangles();
    TokenLines lines(source, section, '#', first_line);
    TokenStream tokens(lines);
    std::vector<int64_t> ids;
    std::string_view t;
    for (int64_t f = 0; f < nf_; ++f) {
      int64_t k = 0;
      if (!tokens.next(t) || !count(t, k)) return false;
      ids.resize(size_t(k));
      for (int64_t i = 0; i < k; ++i)
        if (!tokens.next(t) || !index(t, ids[size_t(i)])) return false;
      builder_.add_polygon(ids.data(), ids.size());
    }
    return !tokens.next(t);
  }

  const Source& source_;
  const std::function<bool(double)> no_progress_;
  std::string_view text_;
  const std::string& path_;
  int64_t nv_ = 0, nf_ = 0;
  bool first_vertex_read_ = false;  // the header had no edge count: its next line, vertex 0, is read
  long more_from_line_ = 0;          // a line after the declared faces (read by line), or 0
  MeshBuilder builder_;
};

}  // namespace

Mesh read_off(const Source& source) { return OffReader(source).read(); }

}  // namespace cagekit::reading
