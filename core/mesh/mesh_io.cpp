#include "core/mesh/mesh_io.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <cctype>
#include <set>
#include <sstream>
#include <string_view>

namespace cagekit {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

constexpr double kMaxAbsCoordinate = 1e150;  // beyond this squared distances overflow

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// OpenMesh reports problems on its own error stream; collect them instead of printing.
// The stream is global, so loads are serialised.
std::mutex& openmesh_stream_mutex() {
  static std::mutex m;
  return m;
}

// Connected once for the whole program (OpenMesh's connect() allocates and disconnect() never
// frees, so connecting per call leaks; found by the fuzzer). Holds the messages of one call at
// a time: use it only under openmesh_stream_mutex().
std::ostringstream& openmesh_messages() {
  static std::ostringstream* text = [] {
    auto* t = new std::ostringstream;
    omerr().disconnect(std::cerr);
    omerr().connect(*t);
    omlog().disable();  // "[OBJWriter] : write file" and the like
    return t;
  }();
  return *text;
}

struct CapturedOpenMeshErrors {
  std::ostringstream& text = openmesh_messages();
  CapturedOpenMeshErrors() { text.str(""); }
  ~CapturedOpenMeshErrors() { omerr().flush(); }
};

std::string temporary_sibling(const std::string& path) {
  std::filesystem::path p(path);
  std::random_device rd;
  std::string name = "." + p.stem().string() + ".tmp" + std::to_string(rd() % 1000000) +
                     p.extension().string();
  return (p.parent_path() / name).string();
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error("cannot write '" + path + "': " + ec.message());
  }
}

// OpenMesh reads ASCII coordinates as float and stops at a token it cannot parse, which then
// surfaces as an unrelated error (or as infinity for 1e300). Scan text files first so that such
// files get an error that names the real problem.
// Token separators of the ASCII formats (NUL included: a stray one must not stop the scan; found
// by the fuzzer, which hung here when strchr matched the terminator).
inline bool is_separator(char c) {
  return c == '\n' || c == ' ' || c == '\t' || c == '\r' || c == '/' || c == '\0';
}

// The whole file as bytes (empty when it cannot be read). One read: the checks below scan the
// text in memory (reading a 60 MB OFF file token by token through streams took 1.5 s).
std::string read_file(const std::string& path) {
  std::string text;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return text;
  char buffer[1 << 16];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

void check_ascii_numbers(const std::string& path, const std::string& text) {
  if (text.find('\0', 0) < std::min<size_t>(text.size(), 512)) return;  // binary: checked after loading
  long line = 1;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (is_separator(c)) {
      line += (c == '\n');
      ++i;
      continue;
    }
    // Only tokens that can be NaN, infinity or a huge number need a closer look.
    size_t end = i;
    bool maybe_special = false;
    for (; end < text.size() && !is_separator(text[end]); ++end) {
      const char t = text[end];
      maybe_special |= t == 'n' || t == 'N' || t == 'e' || t == 'E';
    }
    const char* tok = text.c_str() + i;
    if (maybe_special || end - i > 24) {
      std::string t(tok, end - i);
      std::string lower = t;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (lower[0] == '-' || lower[0] == '+') lower = lower.substr(1);
      if (lower == "nan" || lower == "inf" || lower == "infinity" || lower.rfind("nan(", 0) == 0)
        throw Error("cannot use '" + path + "': line " + std::to_string(line) +
                    " has a NaN or infinite coordinate");
      char* stop = nullptr;
      const double v = std::strtod(t.c_str(), &stop);
      if (stop && *stop == '\0' && std::abs(v) > kMaxAbsCoordinate)
        throw Error("cannot use '" + path + "': line " + std::to_string(line) +
                    " has a coordinate beyond 1e150; rescale the model");
    }
    i = end;
  }
}

// Writes ASCII OBJ, OFF or PLY with 17 digits (OpenMesh 9 writes float: 7 digits, which moves a
// cage far from the origin off its place), or binary STL (float by the format). The vertex order
// and faces are the mesh's, manifold or not.
void write_mesh_text(const Mesh& m, const std::string& path) {
  const std::string ext = lower_extension(path);
  std::ostringstream out;
  out.precision(17);
  const Eigen::Index nv = m.V.rows(), nf = m.F.rows();
  if (ext == ".stl") {
    std::string bin(80, ' ');
    auto put = [&](const void* p, size_t n) { bin.append(static_cast<const char*>(p), n); };
    const uint32_t count = uint32_t(nf);
    put(&count, 4);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Vec3 a = vertex(m, m.F(f, 0)), b = vertex(m, m.F(f, 1)), c = vertex(m, m.F(f, 2));
      const Eigen::Vector3f n = (b - a).cross(c - a).normalized().cast<float>();
      put(n.data(), 12);
      for (const Vec3* v : {&a, &b, &c}) {
        const Eigen::Vector3f q = v->cast<float>();
        put(q.data(), 12);
      }
      const uint16_t attr = 0;
      put(&attr, 2);
    }
    write_file_atomically(path, bin);
    return;
  }
  if (ext == ".off") out << "OFF\n" << nv << " " << nf << " 0\n";
  if (ext == ".ply")
    out << "ply\nformat ascii 1.0\nelement vertex " << nv << "\nproperty double x\nproperty double y\n"
        << "property double z\nelement face " << nf << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (Eigen::Index v = 0; v < nv; ++v)
    out << (ext == ".obj" ? "v " : "") << m.V(v, 0) << " " << m.V(v, 1) << " " << m.V(v, 2) << "\n";
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (ext == ".obj") out << "f " << m.F(f, 0) + 1 << " " << m.F(f, 1) + 1 << " " << m.F(f, 2) + 1 << "\n";
    else out << "3 " << m.F(f, 0) << " " << m.F(f, 1) << " " << m.F(f, 2) << "\n";
  }
  write_file_atomically(path, out.str());
}

// The vertex and face counts an OFF or PLY header declares; false where there is no header to
// read (the counts are then -1). Counts may be negative: the caller refuses those.
bool header_counts(const std::string& path, long& vertices, long& faces) {
  vertices = faces = -1;
  bool found = false;
  std::ifstream in(path, std::ios::binary);
  const std::string ext = lower_extension(path);
  if (ext == ".off") {
    std::string word;
    if (!(in >> word) || word.find("OFF") == std::string::npos) return false;
    // Counts as strtol reads them: a count too large for a long saturates (and then cannot fit
    // in the file) instead of failing the stream (found by the fuzzer: 40 digits of faces).
    auto count = [&](long& c) {
      std::string t;
      if (!(in >> t)) return false;
      char* end = nullptr;
      c = std::strtol(t.c_str(), &end, 10);
      return end != t.c_str();
    };
    long nv = -1, nf = -1;
    if (count(nv)) {  // a vertex count alone is enough to judge the file's size by
      vertices = nv, found = true;
      faces = count(nf) ? nf : 0;
    }
  } else if (ext == ".ply") {
    std::string line;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {
      std::istringstream l(line);
      std::string a, b;
      long n = -1;
      if (l >> a >> b >> n && a == "element") {
        if (b == "vertex") vertices = n, found = true;
        if (b == "face") faces = n, found = true;
      }
    }
    if (vertices >= 0 && faces < 0) faces = 0;  // no face element: a point cloud
  }
  return found;
}

// The vertex count of the file: what an OFF/PLY header declares, the "v" lines of an OBJ (-1 for
// STL or a header that cannot be read). Tells a truncated file from other damage, and which
// vertices OpenMesh added itself.
long declared_vertex_count(const std::string& path) {
  if (lower_extension(path) == ".obj") {
    std::ifstream in(path, std::ios::binary);
    long n = 0;
    for (std::string line; std::getline(in, line);) n += line.size() > 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t');
    return n;
  }
  long vertices, faces;
  header_counts(path, vertices, faces);
  return vertices;
}

// ASCII OFF, checked as OpenMesh 9 reads it, before OpenMesh reads it: it reserves counts
// before reading and reads on from a failed stream, so a corrupt file can make it allocate
// gigabytes (found by the fuzzer: a face count of 4 billion, a non-numeric index, counts split
// over lines, a negative vertex count in a face read as 4 billion). OpenMesh reads the three
// counts as tokens; per vertex three coordinates as tokens (variants: colours, normals, ...
// after them) and then skips to the end of the line; faces as one stream of tokens, a vertex
// count then that many indices, so values after a face's indices on its line (colours) are read
// as the next face (load_mesh strips them first). Checked here: the counts, each vertex on one
// line starting with three numbers, and each face's vertex count (1 to the vertex count) and
// indices (below it), in OpenMesh's order; a file that ends before its last face is truncated
// (OpenMesh would repeat the last face it read). Comments (from '#' to the end of a line) are
// ignored. Binary OFF is left to OpenMesh.
// Fills `coordinates` with the vertices' first three numbers as doubles (4OFF excepted).
// White space as std::isspace has it in the C locale (and streams in the classic locale).
inline bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// The non-empty lines of a text as whitespace-separated tokens, comments (from '#' to the end of
// a line) removed, read one line at a time with one line of look-ahead.
class TokenLines {
 public:
  explicit TokenLines(const std::string& text) : text_(text) { has_ = read(current_); }
  bool has() const { return has_; }  // a current line
  const std::vector<std::string_view>& tokens() const { return current_; }
  void advance() {
    if (peeked_) {
      std::swap(current_, next_);
      has_ = has_next_;
      peeked_ = false;
    } else {
      has_ = read(current_);
    }
  }
  bool is_last() {  // the current line is the last one
    if (!peeked_) has_next_ = read(next_), peeked_ = true;
    return !has_next_;
  }

 private:
  bool read(std::vector<std::string_view>& out) {
    while (at_ < text_.size()) {
      const size_t eol = std::min(text_.find('\n', at_), text_.size());
      const void* hash = std::memchr(text_.data() + at_, '#', eol - at_);
      const size_t end = hash ? size_t(static_cast<const char*>(hash) - text_.data()) : eol;
      out.clear();
      for (size_t i = at_; i < end;) {
        while (i < end && is_space(text_[i])) ++i;
        const size_t start = i;
        while (i < end && !is_space(text_[i])) ++i;
        if (i > start) out.emplace_back(text_.data() + start, i - start);
      }
      at_ = eol + 1;
      if (!out.empty()) return true;
    }
    return false;
  }
  const std::string& text_;
  size_t at_ = 0;
  std::vector<std::string_view> current_, next_;
  bool has_ = false, peeked_ = false, has_next_ = false;
};

void check_off_structure(const std::string& text, const std::string& shown, std::vector<Vec3>& coordinates) {
  TokenLines lines(text);
  // The keyword first (OpenMesh, like us, ignores what follows it on its line, e.g. a stray
  // control character); variants put letters before it (COFF, NOFF, STOFF, 4OFF, nOFF).
  if (!lines.has()) return;
  const std::string keyword(lines.tokens()[0]);
  const size_t at = keyword.find("OFF");
  if (at == std::string::npos || at > 2) return;
  if (keyword.find('n') < at) return;  // nOFF: a dimension before the counts; left to OpenMesh
  if (lines.tokens().size() > 1 && lines.tokens()[1] == "BINARY") return;
  auto shown_token = [](std::string_view v) {  // as it can be printed in a one-line message
    std::string t(v);
    for (char& c : t)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return t.size() > 24 ? t.substr(0, 24) + "..." : t;
  };
  auto corrupt = [&](const std::string& what) {
    return Error("cannot read '" + shown + "': " + what + " (the file is corrupt)");
  };
  // Tokens end at white space, a '#' or the end of the text (a NUL-terminated string), so the
  // C parsers stop at their end at the latest.
  auto integer = [](std::string_view t, long& v) {
    char* end = nullptr;
    v = std::strtol(t.data(), &end, 10);
    return end != t.data() && end == t.data() + t.size();  // all of it (a NUL inside is not)
  };
  size_t ti = 1;  // next token: lines.tokens()[ti]
  auto next = [&](std::string_view& t) {
    while (lines.has() && ti >= lines.tokens().size()) lines.advance(), ti = 0;
    if (!lines.has()) return false;
    t = lines.tokens()[ti++];
    return true;
  };
  std::string_view t;
  long counts[3] = {0, 0, 0};
  for (long& c : counts)
    if (!next(t) || !integer(t, c) || c < 0) throw corrupt("the header's vertex, face and edge counts are not three counts");
  const long nv = counts[0], nf = counts[1];
  for (long v = 0; v < nv; ++v) {
    if (lines.has() && ti >= lines.tokens().size()) lines.advance(), ti = 0;  // a vertex starts a line
    // The file ends in its vertices (OpenMesh would read zeros for the missing ones).
    if (!lines.has() || (ti == 0 && lines.tokens().size() < 3 && lines.is_last()))
      throw Error("cannot read '" + shown + "': the file is truncated (its header declares " + std::to_string(nv) +
                  " vertices, it holds " + std::to_string(v) + ")");
    if (ti != 0 || lines.tokens().size() < 3)
      throw corrupt("vertex " + std::to_string(v) + " is not a line of three or more numbers");
    Vec3 xyz;
    for (size_t k = 0; k < 3; ++k) {
      const std::string_view c = lines.tokens()[k];
      char* end = nullptr;
      xyz[int(k)] = std::strtod(c.data(), &end);
      if (end == c.data() || end != c.data() + c.size())
        throw corrupt("vertex " + std::to_string(v) + " has '" + shown_token(c) + "' for a coordinate");
    }
    if (keyword.find('4') >= at) coordinates.push_back(xyz);  // 4OFF is homogeneous: OpenMesh's reading stands
    lines.advance(), ti = 0;  // the rest of the line is skipped
  }
  auto truncated = [&](long f) {
    return Error("cannot read '" + shown + "': the file is truncated (its header declares " + std::to_string(nf) +
                 " faces, it holds " + std::to_string(f) + ")");
  };
  for (long f = 0; f < nf; ++f) {
    long k = 0;
    if (!next(t)) throw truncated(f);  // OpenMesh would repeat the last face
    if (!integer(t, k) || k < 1 || k > nv)
      throw corrupt("face " + std::to_string(f) + " starts with '" + shown_token(t) + "', not a vertex count from 1 to " +
                    std::to_string(nv));
    for (long i = 0; i < k; ++i) {
      long id = 0;
      if (!next(t)) throw truncated(f);
      if (!integer(t, id) || id < 0 || id >= nv)
        throw corrupt("face " + std::to_string(f) + " refers to vertex '" + shown_token(t) +
                      "', which is not an index below " + std::to_string(nv));
    }
  }
}

// An ASCII OFF file as OpenMesh can read it: comments and blank lines dropped, "OFF 8 12 0"
// split after the keyword, and (with cut_face_values) values after a face's indices on its
// line (colours) cut off.
struct OffCopy {
  std::string text;
  bool rewritten = false;          // text differs from the file
  bool cut_values = false;         // some face line had values cut off
  bool faces_form_stream = false;  // the face lines, uncut, are exactly the declared faces as
                                   // one stream of tokens (a vertex count, then its indices)
};

OffCopy cleaned_off(const std::string& text, bool cut_face_values) {
  OffCopy copy;
  std::string clean;
  clean.reserve(text.size() + 16);
  bool first = true, counts_read = false, stream_ok = true;
  long vertex_lines = 0;   // once the counts are read: vertex lines still to come, then faces
  long face_count = 0;     // declared
  long stream_faces = 0;   // faces read so far as a stream of tokens
  long stream_need = 0;    // indices the stream's current face still needs
  std::string line;
  for (size_t at = 0; at < text.size();) {  // the lines as std::getline splits them
    const size_t eol = std::min(text.find('\n', at), text.size());
    line.assign(text, at, eol - at);
    at = eol + 1;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash), copy.rewritten = true;
    if (line.find_first_not_of(" \t\r\v\f") == std::string::npos) continue;
    if (!counts_read) {  // on the keyword line after the keyword, or alone on the next line
      std::istringstream fields(line);
      std::vector<std::string> tokens;
      for (std::string t; fields >> t;) tokens.push_back(t);
      if ((first && tokens.size() == 4) || (!first && tokens.size() == 3)) {
        counts_read = true;
        vertex_lines = std::strtol(tokens[first ? 1 : 0].c_str(), nullptr, 10);
        face_count = std::strtol(tokens[first ? 2 : 1].c_str(), nullptr, 10);
      }
    } else if (vertex_lines > 0) {
      --vertex_lines;
    } else {  // a face line: its vertex count and that many indices
      const char* p = line.c_str();
      char* end = nullptr;
      auto whole = [&] { return end != p && (*end == '\0' || std::isspace(static_cast<unsigned char>(*end))); };
      const long k = std::strtol(p, &end, 10);
      long read = 0;
      if (whole() && k >= 1)
        for (p = end; read < k; ++read, p = end) {  // each index a whole token
          std::strtol(p, &end, 10);
          if (!whole()) break;
        }
      const size_t indices_end = size_t(p - line.c_str());
      const bool more = read == k && k >= 1 && std::string_view(p).find_first_not_of(" \t\r\v\f") != std::string_view::npos;
      if (stream_need == 0 && read == k && k >= 1 && !more) {
        ++stream_faces;  // one face, alone on its line
      } else if (stream_ok) {  // the line's tokens as a stream: counts and indices
        for (p = line.c_str();; p = end) {
          const long v = std::strtol(p, &end, 10);
          if (end == p) break;
          if (!whole()) {
            stream_ok = false;
            break;
          }
          if (stream_need > 0) --stream_need;
          else if (v >= 1) stream_need = v, ++stream_faces;
          else stream_ok = false;
        }
        if (std::string_view(end).find_first_not_of(" \t\r\v\f") != std::string_view::npos) stream_ok = false;
      }
      if (more) {
        copy.cut_values = true;
        if (cut_face_values) line.resize(indices_end), copy.rewritten = true;
      }
    }
    if (first) {
      // OpenMesh reads the counts from the line after the keyword; "OFF 8 12 0" on one line
      // (legal OFF) would have it read a coordinate as a count (found by the fuzzer).
      first = false;
      std::istringstream l(line);
      std::string keyword, rest;
      l >> keyword;
      std::getline(l, rest);
      if (rest.find_first_not_of(" \t\r\v\f") != std::string::npos) {
        clean.append(keyword).append(1, '\n').append(rest).append(1, '\n');
        copy.rewritten = true;
        continue;
      }
    }
    clean.append(line).append(1, '\n');
  }
  copy.faces_form_stream = stream_ok && stream_need == 0 && stream_faces == face_count;
  copy.text = std::move(clean);
  return copy;
}

// PLY, before OpenMesh reads it. The header must be well formed: "ply", a format line (version
// 1.0), then comment, obj_info, element (name, count) and property (type and name, or list, two
// types and name) lines with known types, and end_header; OpenMesh 9 loops forever on some
// malformed headers (found by the fuzzer: an unknown keyword and no end; an unknown property
// type). ASCII PLY has one line per element, so a file with fewer data lines than its header
// declares elements is truncated (OpenMesh reads what is there and reports success: a cut file
// gave an open model). Binary data is left to OpenMesh. Fills `coordinates` with x, y and z of
// an ASCII file's first element when it is "vertex" (doubles; OpenMesh reads floats).
void check_ply_structure(const std::string& path, const std::string& shown, std::vector<Vec3>& coordinates) {
  static const std::set<std::string> types = {"char",  "uchar", "short",  "ushort", "int",    "uint",
                                              "float", "double", "int8",  "uint8",  "int16",  "uint16",
                                              "int32", "uint32", "float32", "float64"};
  std::ifstream in(path, std::ios::binary);
  auto corrupt = [&](long number, const std::string& line) {
    std::string shown_line = line.substr(0, 40);
    for (char& c : shown_line)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return Error("cannot read '" + shown + "': its PLY header is corrupt at line " + std::to_string(number) + " ('" +
                 shown_line + "')");
  };
  long declared = 0, number = 0, vertices = -1;  // vertices: the count of a first "vertex" element
  int columns[3] = {-1, -1, -1}, column = 0;     // of x, y and z among its properties
  bool ascii = false, ended = false, in_element = false, in_vertex = false, scalar_vertex = true;
  std::string line;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream l(line);
    std::vector<std::string> w;
    for (std::string t; l >> t;) w.push_back(t);
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") throw corrupt(number, line);
      continue;
    }
    if (w.empty()) throw corrupt(number, line);
    if (w[0] == "end_header" && w.size() == 1) {
      ended = true;
      break;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    char* end = nullptr;
    if (w[0] == "format" && w.size() == 3 && number == 2 &&
        (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian")) {
      if (w[2] != "1.0")
        throw Error("cannot read '" + shown + "': PLY version " + w[2].substr(0, 12) + " is not supported (1.0 is)");
      ascii = w[1] == "ascii";
    } else if (w[0] == "element" && w.size() == 3) {
      const long n = std::strtol(w[2].c_str(), &end, 10);
      if (end != w[2].c_str() + w[2].size() || n < 0) throw corrupt(number, line);
      in_vertex = !in_element && w[1] == "vertex";
      if (in_vertex) vertices = n;
      declared += n;
      in_element = true;
    } else if (w[0] == "property" && in_element &&
               ((w.size() == 3 && types.count(w[1])) ||
                (w.size() == 5 && w[1] == "list" && types.count(w[2]) && types.count(w[3])))) {
      if (in_vertex) {
        if (w[1] == "list") scalar_vertex = false;
        else if (w[2] == "x" || w[2] == "y" || w[2] == "z") columns[w[2][0] - 'x'] = column;
        ++column;
      }
    } else {
      throw corrupt(number, line);
    }
  }
  if (!ended)
    throw Error("cannot read '" + shown + "': its PLY header has no end_header line (the file is truncated or corrupt)");
  if (!ascii) return;
  const bool exact = vertices >= 0 && scalar_vertex && columns[0] >= 0 && columns[1] >= 0 && columns[2] >= 0;
  long lines = 0;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r\v\f") == std::string::npos) continue;
    if (exact && lines < vertices) {
      Vec3 xyz = Vec3::Zero();
      const char* p = line.c_str();
      for (int c = 0; c < column; ++c) {
        char* stop = nullptr;
        const double value = std::strtod(p, &stop);
        for (int k = 0; k < 3; ++k)
          if (columns[k] == c) xyz[k] = value;
        p = stop;
      }
      coordinates.push_back(xyz);
    }
    ++lines;
  }
  if (lines < declared)
    throw Error("cannot read '" + shown + "': the file is truncated (its header declares " + std::to_string(declared) +
                " vertices and faces, it holds " + std::to_string(lines) + " lines of them)");
}

// The vertex coordinates of an OBJ file ("v" lines) as doubles, in file order; empty if a "v"
// line does not start with three numbers.
std::vector<Vec3> exact_obj_coordinates(const std::string& path) {
  std::vector<Vec3> out;
  std::ifstream in(path, std::ios::binary);
  for (std::string line; std::getline(in, line);) {
    if (line.size() <= 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    Vec3 xyz;
    const char* p = line.c_str() + 2;
    for (int k = 0; k < 3; ++k) {
      char* stop = nullptr;
      xyz[k] = std::strtod(p, &stop);
      if (stop == p) return {};
      p = stop;
    }
    out.push_back(xyz);
  }
  return out;
}

}  // namespace

bool is_supported_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

namespace {

// A .stl file is ASCII STL ("solid", then facets) or binary STL (80-byte header, a triangle
// count, 50 bytes a triangle: the size says which). Anything else (a renamed image, say) is
// refused as what it is, not read as an empty mesh.
void check_stl_format(const std::string& path, const std::string& text) {
  if (text.size() >= 84) {
    uint32_t triangles = 0;
    std::memcpy(&triangles, text.data() + 80, 4);  // little-endian, as the format and x86
    if (84.0 + 50.0 * double(triangles) == double(text.size())) return;
  }
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start != std::string::npos && text.compare(start, 5, "solid") == 0 &&
      (text.find("facet", start) != std::string::npos || text.find("endsolid", start + 5) != std::string::npos))
    return;
  std::string what = "it is neither ASCII STL (\"solid\" and facets) nor binary STL (84 bytes plus 50 a triangle)";
  if (text.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) what = "it is a PNG image";
  else if (text.compare(0, 3, "\xff\xd8\xff") == 0) what = "it is a JPEG image";
  throw Error("cannot read '" + path + "': not an STL file (" + what + "); open a mesh in OBJ, OFF, PLY or STL format");
}

}  // namespace

Mesh load_mesh(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot open '" + path + "': no such file");
  if (fs::is_directory(path, ec)) throw Error("cannot open '" + path + "': it is a folder, not a mesh file");
  if (!is_supported_mesh_extension(path))
    throw Error("cannot open '" + path + "': unsupported format (use .obj, .off, .ply or .stl)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error("cannot open '" + path + "': permission denied or unreadable");
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw Error("cannot open '" + path + "': the file is empty");
  }
  const std::string text = read_file(path);
  if (lower_extension(path) == ".stl") check_stl_format(path, text);
  check_ascii_numbers(path, text);

  // OpenMesh wants the OFF keyword first and alone on its line, no comments (files from CGAL
  // tools have '#' lines), and nothing after a face's indices (it reads face colours as the next
  // face): such files are read from a cleaned temporary copy, without the colours.
  std::string read_path = path, stripped;
  OffCopy copy;  // an OFF file's text as OpenMesh reads it, if rewritten
  struct RemoveOnExit {  // the comment-free copy goes however loading ends
    const std::string& file;
    ~RemoveOnExit() {
      std::error_code ec;
      if (!file.empty()) std::filesystem::remove(file, ec);
    }
  } remove_stripped{stripped};
  if (lower_extension(path) == ".off") {
    copy = cleaned_off(text, true);
    // Values after face indices that are really the next faces (several faces on one line):
    // the file reads right as a stream of faces, uncut.
    if (copy.cut_values && copy.faces_form_stream) copy = cleaned_off(text, false);
    if (copy.rewritten) {
      stripped = temporary_sibling(
          (std::filesystem::temp_directory_path() / std::filesystem::path(path).filename()).string());
      write_file_atomically(stripped, copy.text);
      read_path = stripped;
    }
  }
  {
    // A header that declares more than the file can hold would have OpenMesh reserve memory for
    // it first (found by the fuzzer: 8 million faces declared in a 200-byte file).
    long vertices, faces;
    if (header_counts(read_path, vertices, faces) && (vertices < 0 || faces < 0))
      throw Error("cannot read '" + path + "': its header declares a negative count (" + std::to_string(vertices) +
                  " vertices, " + std::to_string(faces) + " faces); the file is corrupt");
    std::error_code ec;
    const double bytes = double(std::filesystem::file_size(read_path, ec));
    const double needed = 6.0 * double(std::max(0L, vertices)) + 8.0 * double(std::max(0L, faces));
    if (!ec && needed > bytes + 64.0)
      throw Error("cannot read '" + path + "': the file is truncated or its header is wrong (it declares " +
                  std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                  " faces, more than its " + std::to_string(long(bytes)) + " bytes can hold)");
  }
  // OpenMesh 9 reads ASCII coordinates as float: 7 digits, which moves the vertices of a model far
  // from the origin by a visible part of its size. The file's own digits replace them below.
  std::vector<Vec3> exact;
  if (lower_extension(path) == ".off") check_off_structure(copy.rewritten ? copy.text : text, path, exact);
  if (lower_extension(path) == ".ply") check_ply_structure(read_path, path, exact);
  if (lower_extension(path) == ".obj") exact = exact_obj_coordinates(read_path);
  OMesh om;
  std::string messages;
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(openmesh_stream_mutex());
    CapturedOpenMeshErrors captured;
    OpenMesh::IO::Options opt;
    try {
      ok = OpenMesh::IO::read_mesh(om, read_path, opt);
    } catch (const std::exception& e) {
      ok = false;
      captured.text << e.what();
    }
    omerr().flush();
    messages = captured.text.str();
  }
  const long declared = declared_vertex_count(read_path);
  auto first_line = [](const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    return line.empty() ? std::string("not a valid mesh file (truncated or corrupt?)") : line;
  };
  if (declared > 0 && long(om.n_vertices()) < declared)
    throw Error("cannot read '" + path + "': the file is truncated (its header declares " +
                std::to_string(declared) + " vertices, it holds " + std::to_string(om.n_vertices()) + ")");
  if (!ok) throw Error("cannot read '" + path + "': " + first_line(messages));
  if (messages.find("invalid vertex index") != std::string::npos)
    throw Error("cannot read '" + path + "': a face refers to a vertex index out of range");
  if (om.n_vertices() == 0) throw Error("cannot read '" + path + "': the file holds no vertices");

  // Faces OpenMesh cannot connect (non-manifold, or oriented against their neighbours) get
  // copies of their vertices appended; point them back at the file's own vertices, so that the
  // mesh is the file's (vertex order and count) and its connectivity survives.
  std::vector<int> file_index(om.n_vertices());
  for (size_t i = 0; i < file_index.size(); ++i) file_index[i] = int(i);
  size_t kept = om.n_vertices();
  if (declared > 0 && long(om.n_vertices()) > declared) {
    std::map<std::array<double, 3>, int> first;
    for (long i = 0; i < declared; ++i) {
      const auto& p = om.point(OMesh::VertexHandle(int(i)));
      first.emplace(std::array<double, 3>{p[0], p[1], p[2]}, int(i));
    }
    for (size_t i = size_t(declared); i < file_index.size(); ++i) {
      const auto& p = om.point(OMesh::VertexHandle(int(i)));
      auto it = first.find({p[0], p[1], p[2]});
      if (it != first.end()) file_index[i] = it->second;
    }
    kept = size_t(declared);
    for (size_t i = size_t(declared); i < file_index.size(); ++i)
      if (file_index[i] == int(i)) kept = file_index.size();  // no twin found: keep everything
  }

  Mesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(kept), 3);
  for (auto vh : om.vertices()) {
    if (size_t(vh.idx()) >= kept) break;
    const auto& p = om.point(vh);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]))
        throw Error("cannot use '" + path + "': vertex " + std::to_string(vh.idx()) +
                    " has a NaN or infinite coordinate");
      if (std::abs(p[k]) > kMaxAbsCoordinate)
        throw Error("cannot use '" + path + "': vertex " + std::to_string(vh.idx()) +
                    " has a coordinate beyond 1e150; rescale the model");
      mesh.V(vh.idx(), k) = p[k];
    }
  }
  // The file's digits, where they are OpenMesh's vertices to float precision (a vertex OpenMesh
  // read otherwise, or skipped, keeps OpenMesh's reading for all).
  const Eigen::Index exact_rows = std::min<Eigen::Index>(Eigen::Index(std::max(0L, declared)), mesh.V.rows());
  bool exact_matches = exact_rows > 0 && exact.size() >= size_t(exact_rows);
  for (Eigen::Index i = 0; i < exact_rows && exact_matches; ++i)
    exact_matches = ((exact[size_t(i)] - mesh.V.row(i).transpose()).array().abs() <=
                     1e-6 * (1.0 + mesh.V.row(i).transpose().array().abs()))
                        .all();
  if (exact_matches)
    for (Eigen::Index i = 0; i < exact_rows; ++i) mesh.V.row(i) = exact[size_t(i)].transpose();
  std::vector<std::array<int, 3>> tris;
  tris.reserve(om.n_faces());
  for (auto fh : om.faces()) {
    std::vector<int> ids;
    for (auto vh : om.fv_range(fh)) ids.push_back(file_index[size_t(vh.idx())]);
    for (size_t k = 1; k + 1 < ids.size(); ++k) {
      std::array<int, 3> t{ids[0], ids[k], ids[k + 1]};
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) tris.push_back(t);
    }
  }
  mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) mesh.F(static_cast<Eigen::Index>(i), k) = tris[i][k];
  return mesh;
}

void save_mesh(const Mesh& mesh, const std::string& path) {
  if (!is_supported_mesh_extension(path))
    throw Error("cannot write '" + path + "': unsupported format (use .obj, .off, .ply or .stl)");
  write_mesh_text(mesh, path);
}

namespace {

// Where writing `path` goes (see file_written_by). A folder is an error (the rename failed
// late, with "cannot write '.': Success").
std::string write_target(const std::string& path) {
  std::error_code ec;
  if (path.empty() || path.back() == '/' || std::filesystem::is_directory(path, ec))
    throw Error("cannot write '" + path + "': it is a folder; give a file name");
  return file_written_by(path);
}

}  // namespace

std::string file_written_by(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return path;
  for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {  // a chain of links, as the kernel follows
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  const fs::path normal = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : normal.string();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) return std::filesystem::equivalent(a, b, ec);
  return file_written_by(a) == file_written_by(b);
}

void check_writable(const std::string& path) {
  const std::string tmp = temporary_sibling(write_target(path));
  if (!std::ofstream(tmp, std::ios::binary))
    throw Error("cannot write '" + path + "': the folder does not exist or is not writable");
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string target = write_target(path);
  const std::string tmp = temporary_sibling(target);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw Error("cannot write '" + path + "': the folder does not exist or is not writable");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Error("cannot write '" + path + "': write failed (disk full?)");
    }
  }
  rename_into_place(tmp, target);
}

}  // namespace cagekit
