// PLY 1.0, ASCII or binary (either byte order). The header must be well formed: "ply", a format
// line, then comment, obj_info, element (name, count) and property (type and name, or list, two
// types and name) lines with known types, and end_header. The positions are the x, y and z
// properties of the "vertex" element; the polygons the "vertex_indices" (or "vertex_index")
// list of the "face" element, or of a "tristrips" element (triangle strips, -1 restarting one);
// other elements and properties are skipped. ASCII PLY holds one
// element per line: a file with fewer lines than its header declares elements is truncated; data
// after them is ignored with a warning.
#include <array>
#include <cstring>
#include <map>
#include <string>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit::reading {
namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

const std::map<std::string_view, Type>& type_names() {
  static const std::map<std::string_view, Type> names = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  return names;
}

size_t size_of(Type t) {
  switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::UInt8, type = Type::Float32;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
  // What the mesh takes from it: the property numbers of x, y, z, or of the corner list.
  std::array<int, 3> xyz{-1, -1, -1};
  int corners = -1;
  bool strips = false;  // "tristrips": each list is a triangle strip, -1 restarting it
};

struct Header {
  bool ascii = false, big_endian = false;
  std::vector<Element> elements;
  size_t data_offset = 0;  // the first byte after end_header's line
};

Header read_header(std::string_view bytes, const std::string& path) {
  Header h;
  long number = 0;
  auto corrupt = [&](std::string_view line) {
    return Error("cannot read '" + path + "': its PLY header is corrupt at line " + std::to_string(number) + " ('" +
                 shown(line, 40) + "')");
  };
  for (size_t at = 0; at < bytes.size();) {
    const size_t eol = std::min(bytes.find('\n', at), bytes.size());
    std::string_view line = bytes.substr(at, eol - at);
    at = eol + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::vector<std::string_view> w;
    for (size_t i = 0; i < line.size();) {
      while (i < line.size() && is_space(line[i])) ++i;
      const size_t start = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      if (i > start) w.push_back(line.substr(start, i - start));
    }
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") throw corrupt(line);
      continue;
    }
    if (w.empty()) throw corrupt(line);
    if (w[0] == "end_header" && w.size() == 1) {
      if (number < 3) throw corrupt(line);  // no format line
      h.data_offset = std::min(at, bytes.size());
      return h;
    }
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    const auto& types = type_names();
    if (w[0] == "format" && w.size() == 3 && number == 2 &&
        (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian")) {
      if (w[2] != "1.0")
        throw Error("cannot read '" + path + "': PLY version " + shown(w[2], 12) + " is not supported (1.0 is)");
      h.ascii = w[1] == "ascii";
      h.big_endian = w[1] == "binary_big_endian";
    } else if (w[0] == "element" && w.size() == 3 && number > 2) {
      Element e;
      e.name = std::string(w[1]);
      if (!parse_integer(w[2], e.count) || e.count < 0) throw corrupt(line);
      h.elements.push_back(e);
    } else if (w[0] == "property" && !h.elements.empty() &&
               ((w.size() == 3 && types.count(w[1])) ||
                (w.size() == 5 && w[1] == "list" && types.count(w[2]) && types.count(w[3])))) {
      Element& e = h.elements.back();
      Property p;
      p.list = w.size() == 5;
      p.name = std::string(w.back());
      if (p.list) p.count_type = types.at(w[2]), p.type = types.at(w[3]);
      else p.type = types.at(w[1]);
      const int n = int(e.properties.size());
      if (e.name == "vertex" && !p.list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
        e.xyz[size_t(p.name[0] - 'x')] = n;
      if ((e.name == "face" || e.name == "tristrips") && p.list &&
          (p.name == "vertex_indices" || p.name == "vertex_index"))
        e.corners = n, e.strips = e.name == "tristrips";
      if (p.list && p.count_type >= Type::Float32) throw corrupt(line);  // a list's length is a whole number
      e.properties.push_back(p);
    } else {
      throw corrupt(line);
    }
  }
  throw Error("cannot read '" + path + "': its PLY header has no end_header line (the file is truncated or corrupt)");
}

// Binary values, either byte order.
class BinaryData {
 public:
  BinaryData(std::string_view bytes, bool big_endian) : bytes_(bytes), swap_(big_endian) {}
  bool has(size_t n) const { return bytes_.size() - at_ >= n; }
  double value(Type t) {  // the caller checked has(size_of(t))
    unsigned char b[8];
    const size_t n = size_of(t);
    std::memcpy(b, bytes_.data() + at_, n);
    at_ += n;
    if (swap_)
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::Int8: return double(int8_t(b[0]));
      case Type::UInt8: return double(b[0]);
      case Type::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::UInt16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::UInt32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }
  void skip(size_t n) { at_ += n; }
  size_t left() const { return bytes_.size() - at_; }

 private:
  std::string_view bytes_;
  bool swap_;
  size_t at_ = 0;
};

class PlyReader {
 public:
  explicit PlyReader(const Source& source)
      : source_(source), bytes_(source.bytes), path_(source.path), header_(read_header(bytes_, path_)) {}

  Mesh read() {
    bool has_vertex = false;
    for (const Element& e : header_.elements) {
      if (e.name == "vertex") {
        if (has_vertex) throw Error("cannot read '" + path_ + "': its PLY header has two vertex elements (the file is corrupt)");
        has_vertex = true;
        if (e.xyz[0] < 0 || e.xyz[1] < 0 || e.xyz[2] < 0)
          throw Error("cannot read '" + path_ + "': its PLY vertex element has no x, y and z properties");
        vertices_ = e.count;
      }
      if (e.name == "face" && e.count > 0 && e.corners < 0)
        throw Error("cannot read '" + path_ + "': its PLY face element has no vertex_indices list");
    }
    check_size();
    if (header_.ascii) read_ascii();
    else read_binary();
    return builder_.take();
  }

 private:
  Error truncated(int64_t held) const {
    int64_t declared = 0;
    for (const Element& e : header_.elements) declared += e.count;
    return Error("cannot read '" + path_ + "': the file is truncated (its header declares " + std::to_string(declared) +
                 " vertices, faces and other elements, it holds " + std::to_string(held) + ")");
  }

  // The least the declared elements take (ASCII: two bytes a value and line; binary: their
  // fixed-size values and list lengths, and a byte for an element without properties, so that
  // a count of billions of nothings is no loop of billions); a header that declares more than
  // the file holds is refused before anything is reserved for it.
  void check_size() {
    double least = 0.0;
    for (const Element& e : header_.elements) {
      double per = 0.0;
      for (const Property& p : e.properties) per += header_.ascii ? 2.0 : double(size_of(p.list ? p.count_type : p.type));
      least += double(e.count) * std::max(per, header_.ascii ? 2.0 : 1.0);
    }
    if (least > double(bytes_.size() - header_.data_offset) || vertices_ > INT32_MAX)
      throw Error("cannot read '" + path_ + "': the file is truncated or its header is wrong (its elements take at least " +
                  std::to_string(int64_t(least)) + " bytes, its data holds " +
                  std::to_string(bytes_.size() - header_.data_offset) + ")");
    int64_t faces = 0;
    for (const Element& e : header_.elements) faces += e.corners >= 0 && !e.strips ? e.count : 0;
    builder_.reserve(size_t(vertices_), size_t(faces));
  }

  void add_corners(const Element& e, int64_t element, const std::vector<int64_t>& ids) {
    if (e.strips) return add_strip(element, ids);
    for (int64_t i : ids)
      if (i < 0 || i >= vertices_)
        throw Error("cannot read '" + path_ + "': face " + std::to_string(element) + " refers to vertex " +
                    std::to_string(i) + ", which is not an index below " + std::to_string(vertices_) + " (the file is corrupt)");
    builder_.add_polygon(ids.data(), ids.size());
  }

  // A triangle strip (igea.ply stores its faces so): every three consecutive indices a triangle,
  // every other one turned to keep the orientation; -1 starts a new strip.
  void add_strip(int64_t element, const std::vector<int64_t>& ids) {
    size_t start = 0;
    for (size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] == -1) {
        start = i + 1;
        continue;
      }
      if (ids[i] < 0 || ids[i] >= vertices_)
        throw Error("cannot read '" + path_ + "': triangle strip " + std::to_string(element) + " refers to vertex " +
                    std::to_string(ids[i]) + ", which is not an index below " + std::to_string(vertices_) +
                    " (the file is corrupt)");
      if (i < start + 2) continue;
      const bool odd = (i - start) % 2 == 1;
      const int64_t t[3] = {ids[odd ? i - 1 : i - 2], ids[odd ? i - 2 : i - 1], ids[i]};
      builder_.add_polygon(t, 3);
    }
  }

  void read_ascii() {
    TokenLines lines(source_, bytes_.substr(header_.data_offset), 0);
    std::vector<int64_t> ids;
    int64_t held = 0;
    for (const Element& e : header_.elements) {
      for (int64_t n = 0; n < e.count; ++n, ++held) {
        if (!lines.next()) throw truncated(held);
        const auto& t = lines.tokens();
        size_t at = 0;
        double xyz[3] = {0, 0, 0};
        auto too_few = [&] {
          if (lines.offset() >= bytes_.size() - header_.data_offset) return truncated(held);  // the last line, cut
          return Error("cannot read '" + path_ + "': data line " + std::to_string(lines.line()) + " (" + e.name + " " +
                       std::to_string(n) + ") has too few values (the file is corrupt)");
        };
        for (size_t p = 0; p < e.properties.size(); ++p) {
          const Property& prop = e.properties[p];
          if (at >= t.size()) throw too_few();
          if (!prop.list) {
            const int k = int(p) == e.xyz[0] ? 0 : int(p) == e.xyz[1] ? 1 : int(p) == e.xyz[2] ? 2 : -1;
            if (k >= 0) {
              if (!parse_double(t[at], xyz[k]))
                throw Error("cannot read '" + path_ + "': data line " + std::to_string(lines.line()) + " has '" +
                            shown(t[at]) + "' for a coordinate (the file is corrupt)");
              check_coordinate(xyz[k], path_, "vertex", n);
            }
            ++at;
            continue;
          }
          int64_t count = 0;
          if (!parse_integer(t[at], count) || count < 0)
            throw Error("cannot read '" + path_ + "': data line " + std::to_string(lines.line()) + " has '" +
                        shown(t[at]) + "' for a list's length (the file is corrupt)");
          if (int64_t(t.size() - at - 1) < count) throw too_few();
          if (int(p) == e.corners) {
            ids.resize(size_t(count));
            for (int64_t i = 0; i < count; ++i)
              if (!parse_integer(t[at + 1 + size_t(i)], ids[size_t(i)]))
                throw Error("cannot read '" + path_ + "': data line " + std::to_string(lines.line()) + " has '" +
                            shown(t[at + 1 + size_t(i)]) + "' for a vertex index (the file is corrupt)");
            add_corners(e, n, ids);
          }
          at += 1 + size_t(count);
        }
        if (e.name == "vertex") builder_.add_vertex(xyz[0], xyz[1], xyz[2]);
      }
    }
    if (lines.next()) more_than_declared("data line " + std::to_string(lines.line()) + " on");
  }

  // Data after the declared elements: the header's counts are wrong or the file is corrupt (a
  // file cut short is refused as truncated; this one is read as declared, with a warning).
  void more_than_declared(const std::string& what) const {
    source_.warn("'" + path_ + "' holds more (" + what + ") after the elements its header declares; that part is " +
                 "ignored: check the header's counts");
  }

  void read_binary() {
    BinaryData data(bytes_.substr(header_.data_offset), header_.big_endian);
    std::vector<int64_t> ids;
    int64_t held = 0;
    for (const Element& e : header_.elements) {
      for (int64_t n = 0; n < e.count; ++n, ++held) {
        if ((held & 0xffff) == 0) source_.report(bytes_.size() - data.left());
        double xyz[3] = {0, 0, 0};
        for (size_t p = 0; p < e.properties.size(); ++p) {
          const Property& prop = e.properties[p];
          if (!prop.list) {
            if (!data.has(size_of(prop.type))) throw truncated(held);
            const int k = int(p) == e.xyz[0] ? 0 : int(p) == e.xyz[1] ? 1 : int(p) == e.xyz[2] ? 2 : -1;
            if (k < 0) {
              data.skip(size_of(prop.type));
              continue;
            }
            xyz[k] = data.value(prop.type);
            check_coordinate(xyz[k], path_, "vertex", n);
            continue;
          }
          if (!data.has(size_of(prop.count_type))) throw truncated(held);
          const double count = data.value(prop.count_type);
          if (count < 0.0)
            throw Error("cannot read '" + path_ + "': " + e.name + " " + std::to_string(n) +
                        " has a negative list length (the file is corrupt)");
          const size_t item = size_of(prop.type);
          if (double(data.left()) < count * double(item)) throw truncated(held);
          if (int(p) != e.corners) {
            data.skip(size_t(count) * item);
            continue;
          }
          ids.resize(size_t(count));
          for (int64_t& i : ids) {
            const double v = data.value(prop.type);
            if (v != std::floor(v) || std::abs(v) > 9e15)
              throw Error("cannot read '" + path_ + "': face " + std::to_string(n) + " has a vertex index that is not a whole number (the file is corrupt)");
            i = int64_t(v);
          }
          add_corners(e, n, ids);
        }
        if (e.name == "vertex") builder_.add_vertex(xyz[0], xyz[1], xyz[2]);
      }
    }
    // Line ends or zero bytes after the data are padding.
    const std::string_view rest = bytes_.substr(bytes_.size() - data.left());
    if (rest.find_first_not_of(std::string_view("\r\n \t\0", 5)) != std::string_view::npos)
      more_than_declared(std::to_string(rest.size()) + " bytes");
  }

  const Source& source_;
  std::string_view bytes_;
  const std::string& path_;
  Header header_;
  int64_t vertices_ = 0;
  MeshBuilder builder_;
};

}  // namespace

Mesh read_ply(const Source& source) { return PlyReader(source).read(); }

}  // namespace cagekit::reading
