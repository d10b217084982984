// What the format readers (read_off, read_obj, read_ply, read_stl) share: a text read as lines
// of tokens, numbers read with std::from_chars (exact doubles, no locale), the checks every
// coordinate gets, and the mesh being built. Internal to core/mesh; load_mesh is the interface.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit::reading {

constexpr double kMaxAbsCoordinate = 1e150;  // beyond this squared distances overflow

// White space as std::isspace has it in the C locale.
inline bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// A token as it can be shown in a one-line message (control and non-ASCII bytes as '?', cut).
std::string shown(std::string_view token, size_t max_chars = 24);

// The whole token as a double (a leading '+' allowed); false for anything else. A value too
// large for a double reads as infinity, one too small as 0 (strtod's results).
bool parse_double(std::string_view token, double& value);
// The whole token as a decimal integer; false for anything else, and for values beyond int64.
bool parse_integer(std::string_view token, int64_t& value);

// Throws the loader's error for a coordinate that is not finite or beyond 1e150; `kind` and
// `number` name its place ("line", 12; "vertex", 3).
[[noreturn]] void refuse_coordinate(double value, const std::string& path, const char* kind, int64_t number);
inline void check_coordinate(double value, const std::string& path, const char* kind, int64_t number) {
  if (!(std::abs(value) <= kMaxAbsCoordinate)) refuse_coordinate(value, path, kind, number);
}

// A text (the file) as lines of tokens separated by white space; from `comment` (0: none) to the
// end of a line is ignored. Lines without a token are skipped. A NUL byte in the text is refused
// (a text format holds none: the file is binary or corrupt).
// What a reader reads: the file's bytes, its name for messages, and whom to tell how far it got.
struct Source {
  std::string_view bytes;
  const std::string& path;
  const std::function<bool(double)>& progress;  // may be empty
  std::vector<std::string>* warnings = nullptr;  // what was read but looks wrong; may be null
  void warn(std::string what) const {
    if (warnings) warnings->push_back(std::move(what));
  }
  // Tells `progress` the fraction done (at byte `at`); throws Cancelled when it says stop.
  void report(size_t at) const {
    if (progress && !progress(bytes.empty() ? 1.0 : double(at) / double(bytes.size()))) throw Cancelled();
  }
};

class TokenLines {
 public:
  // `text` is part of source.bytes (from `first_line` on); progress is reported every 64k lines.
  TokenLines(const Source& source, std::string_view text, char comment, long first_line = 1);
  // Moves to the next line with a token; false at the end of the text.
  bool next();
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  long line() const { return line_; }  // 1-based number of the current line
  // Where reading stopped: the rest of the text after the current line.
  size_t offset() const { return at_; }

 private:
  const Source& source_;
  std::string_view text_;
  char comment_;
  const std::string& path_;
  size_t at_ = 0;
  long line_ = 0, next_line_ = 1;
  std::vector<std::string_view> tokens_;
};

// The mesh a reader builds: vertices, then polygons, fan-triangulated; a triangle with a
// repeated vertex bounds no area and is dropped. Reserves no more than the file can hold.
class MeshBuilder {
 public:
  void reserve(size_t vertices, size_t triangles);
  void add_vertex(double x, double y, double z) { xyz_.insert(xyz_.end(), {x, y, z}); }
  size_t vertices() const { return xyz_.size() / 3; }
  const double* vertex(size_t i) const { return xyz_.data() + 3 * i; }  // x, y, z of vertex i
  // Corner indices must be valid (readers check them against their own counts).
  void add_polygon(const int64_t* ids, size_t n) {
    for (size_t k = 1; k + 1 < n; ++k) add_triangle(int(ids[0]), int(ids[k]), int(ids[k + 1]));
  }
  void add_triangle(int a, int b, int c) {
    if (a != b && b != c && a != c) corners_.insert(corners_.end(), {a, b, c});
  }
  void clear_triangles() { corners_.clear(); }
  Mesh take();

 private:
  std::vector<double> xyz_;
  std::vector<int> corners_;
};

// One reader per format, from the file's bytes (read once by load_mesh); its path is shown in
// the errors. Each checks the file's structure, counts, indices and coordinates and throws Error
// with one line that names the problem.
Mesh read_off(const Source& source);
Mesh read_obj(const Source& source);
Mesh read_ply(const Source& source);
Mesh read_stl(const Source& source);

}  // namespace cagekit::reading
