#include "core/mesh/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/mesh/mesh_reading.hpp"

namespace cagekit {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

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

// The whole file as bytes, in one read.
std::string read_file(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::FILE* f = ec ? nullptr : std::fopen(path.c_str(), "rb");
  if (!f) throw Error("cannot open '" + path + "': permission denied or unreadable");
  std::string bytes(size_t(size), '\0');
  const size_t read = std::fread(bytes.data(), 1, bytes.size(), f);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed || read != bytes.size()) throw Error("cannot read '" + path + "': reading the file failed (it changed or the disk failed)");
  return bytes;
}

// Writes ASCII OBJ, OFF or PLY with 17 digits (float's 7 digits, as OpenMesh 9 writes, move a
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

}  // namespace

bool is_supported_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

void check_mesh_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot open '" + path + "': no such file");
  if (fs::is_directory(path, ec)) throw Error("cannot open '" + path + "': it is a folder, not a mesh file");
  if (!is_supported_mesh_extension(path))
    throw Error("cannot open '" + path + "': unsupported format (use .obj, .off, .ply or .stl)");
  if (!std::ifstream(path, std::ios::binary)) throw Error("cannot open '" + path + "': permission denied or unreadable");
  if (fs::file_size(path, ec) == 0 && !ec) throw Error("cannot open '" + path + "': the file is empty");
}

Mesh load_mesh(const std::string& path, const LoadProgress& progress, std::vector<std::string>* warnings) {
  check_mesh_file(path);
  const std::string bytes = read_file(path);
  if (bytes.empty()) throw Error("cannot open '" + path + "': the file is empty");
  const std::string ext = lower_extension(path);
  // A UTF-8 byte-order mark before a text header is skipped; an OFF or OBJ file with old Mac
  // line ends (CR alone) is read with them as line ends.
  std::string_view text = bytes;
  if (ext != ".stl" && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::string lines_ended;
  if ((ext == ".off" || ext == ".obj") && text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos) {
    lines_ended = std::string(text);
    std::replace(lines_ended.begin(), lines_ended.end(), '\r', '\n');
    text = lines_ended;
  }
  const reading::Source source{text, path, progress, warnings};
  Mesh mesh = ext == ".off"   ? reading::read_off(source)
              : ext == ".obj" ? reading::read_obj(source)
              : ext == ".ply" ? reading::read_ply(source)
                              : reading::read_stl(source);
  source.report(text.size());  // done
  if (mesh.V.rows() == 0) throw Error("cannot read '" + path + "': the file holds no vertices");
  return mesh;
}

void save_mesh(const Mesh& mesh, const std::string& path) {
  if (!is_supported_mesh_extension(path))
    throw Error("cannot write '" + path + "': unsupported format (use .obj, .off, .ply or .stl)");
  // Nothing written that load_mesh refuses.
  for (Eigen::Index i = 0; i < mesh.V.size(); ++i)
    if (!(std::abs(mesh.V.data()[i]) <= reading::kMaxAbsCoordinate))
      throw Error("cannot write '" + path + "': a coordinate (" + std::to_string(mesh.V.data()[i]) +
                  ") is beyond the 1e150 that cagekit reads; rescale the model");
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
