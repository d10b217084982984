#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "core/mesh/mesh_io.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("cagekit-io-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string write_text(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    load_mesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeshIo, RoundTripsEveryFormat) {
  const Mesh m = sphere({1, 2, 3}, 0.5, 2);
  for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
    const std::string path = (scratch() / (std::string("ball") + ext)).string();
    save_mesh(m, path);
    const Mesh back = load_mesh(path);
    EXPECT_EQ(back.F.rows(), m.F.rows()) << ext;
    if (std::string(ext) != ".stl") {  // STL has no shared vertices: corners are merged by position
      ASSERT_EQ(back.V.rows(), m.V.rows()) << ext;
      EXPECT_LT((back.V - m.V).cwiseAbs().maxCoeff(), 1e-5) << ext;
    }
  }
}

// Regression: OpenMesh reads and writes ASCII coordinates as float, which moved a model 1e5 from
// the origin by up to 0.004 (its cage could leave it when saved).
TEST(MeshIo, AsciiFormatsKeepDoublesFarFromTheOrigin) {
  const Mesh m = sphere({3e4, -5e4, 7e4}, 1.0, 2);
  for (const char* ext : {".obj", ".off", ".ply"}) {
    const std::string path = (scratch() / (std::string("far") + ext)).string();
    save_mesh(m, path);
    const Mesh back = load_mesh(path);
    ASSERT_EQ(back.V.rows(), m.V.rows()) << ext;
    EXPECT_EQ(back.V, m.V) << ext;
    EXPECT_EQ(back.F, m.F) << ext;
  }
}

// The faces of an OFF file as one stream of tokens, on one line or two per line, are the
// file's faces (regression: they were cut as colours after the first face, and OpenMesh then
// repeated that face for every declared one).
TEST(MeshIo, OffFacesSharingLinesLoadAsTheyAre) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 1);
  std::ostringstream vertices, one_line, two_per_line;
  vertices.precision(17);
  vertices << "OFF\n" << m.V.rows() << " " << m.F.rows() << " 0\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) vertices << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const std::string face = "3 " + std::to_string(m.F(f, 0)) + " " + std::to_string(m.F(f, 1)) + " " + std::to_string(m.F(f, 2));
    one_line << face << " ";
    two_per_line << face << (f % 2 ? "\n" : " ");
  }
  for (const std::string& faces : {one_line.str() + "\n", two_per_line.str()}) {
    const Mesh back = load_mesh(write_text("shared_lines.off", vertices.str() + faces));
    ASSERT_EQ(back.F.rows(), m.F.rows());
    EXPECT_EQ(back.F, m.F);
  }
}

// Regression: a file cut in its face section loaded: OpenMesh repeated the last OFF face it read
// for the missing ones and read a cut ASCII PLY as far as it went (the cow gave an open model and
// a convex-hull cage).
TEST(MeshIo, FileCutInItsFacesIsTruncated) {
  for (const char* ext : {".off", ".ply"}) {
    const std::string path = (scratch() / (std::string("whole") + ext)).string();
    save_mesh(sphere({0, 0, 0}, 1.0, 2), path);
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string error = error_of(write_text(std::string("cut") + ext, text.substr(0, text.size() - 200)));
    EXPECT_NE(error.find("truncated"), std::string::npos) << ext << ": " << error;
  }
}

TEST(MeshIo, BadFilesAreClearErrors) {
  EXPECT_NE(error_of("/nonexistent/x.off").find("no such file"), std::string::npos);
  EXPECT_NE(error_of(write_text("empty.off", "")).find("empty"), std::string::npos);
  EXPECT_NE(error_of(write_text("x.xyz", "1 2 3")).find("unsupported"), std::string::npos);
  EXPECT_FALSE(error_of(write_text("garbage.off", "\x01\x02garbage\xff\xfe")).empty());
  EXPECT_FALSE(error_of(write_text("truncated.off", "OFF\n8 12 0\n0 0 0\n1 0 0\n")).empty());
  EXPECT_NE(error_of(write_text("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")).find("NaN"),
            std::string::npos);
  EXPECT_NE(error_of(write_text("huge.off", "OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n")).find("1e150"),
            std::string::npos);
  EXPECT_FALSE(error_of(write_text("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")).empty());
  EXPECT_FALSE(error_of(scratch().string() + "/").empty());
}

TEST(MeshIo, PointCloudLoadsWithoutFaces) {
  const Mesh m = load_mesh(write_text("cloud.off", "OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"));
  EXPECT_EQ(m.V.rows(), 4);
  EXPECT_EQ(m.F.rows(), 0);
}

TEST(MeshIo, FailedWriteLeavesNoFileAndKeepsTheOldOne) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 1);
  EXPECT_THROW(save_mesh(m, "/nonexistent-dir/cage.obj"), Error);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/cage.obj"));
  // Overwriting replaces the file whole and leaves no temporary behind.
  const fs::path dir = scratch() / "atomic";
  fs::create_directories(dir);
  save_mesh(m, (dir / "cage.off").string());
  save_mesh(sphere({0, 0, 0}, 1.0, 2), (dir / "cage.off").string());
  EXPECT_EQ(load_mesh((dir / "cage.off").string()).F.rows(), 320);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(MeshIo, AFolderIsNoFileAndALinkStaysALink) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 1);
  const fs::path dir = scratch() / "folder.obj";
  fs::create_directories(dir);
  EXPECT_THROW(save_mesh(m, dir.string()), Error);
  EXPECT_THROW(check_writable(dir.string()), Error);
  EXPECT_TRUE(fs::is_directory(dir));
  // A link (here dangling, to a relative name) is written through: its target gets the mesh.
  const fs::path link = scratch() / "link.off", target = scratch() / "target.off";
  fs::remove(link);
  fs::remove(target);
  fs::create_symlink("target.off", link);
  save_mesh(m, link.string());
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(load_mesh(target.string()).F.rows(), m.F.rows());
  // A chain of links: the last target is written, both links stay.
  const fs::path outer = scratch() / "outer.off";
  fs::remove(outer);
  fs::create_symlink("link.off", outer);
  save_mesh(sphere({0, 0, 0}, 1.0, 2), outer.string());
  EXPECT_TRUE(fs::is_symlink(outer));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(load_mesh(target.string()).F.rows(), 320);
  EXPECT_TRUE(same_file(outer.string(), target.string()));
  EXPECT_TRUE(same_file((scratch() / "none.off").string(), (scratch() / "." / "none.off").string()));
}

// The same mesh in any vertex and face order sorts to one mesh, with every face kept (same
// corners, same orientation).
TEST(SortCanonically, AnyOrderGivesTheSameMesh) {
  const Mesh ball = cagekit::test::sphere({0.1, -0.2, 0.3}, 1.0, 2);
  std::mt19937 rng(7);
  std::vector<int> perm(static_cast<size_t>(ball.V.rows()));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Mesh shuffled = ball;
  for (Eigen::Index i = 0; i < ball.V.rows(); ++i) shuffled.V.row(perm[size_t(i)]) = ball.V.row(i);
  for (Eigen::Index f = 0; f < ball.F.rows(); ++f) {
    const int r = int(rng() % 3);  // also start each face at another corner
    for (int k = 0; k < 3; ++k) shuffled.F(f, k) = perm[size_t(ball.F(f, (k + r) % 3))];
  }
  for (Eigen::Index f = ball.F.rows() - 1; f > 0; --f) shuffled.F.row(f).swap(shuffled.F.row(Eigen::Index(rng() % uint32_t(f + 1))));
  Mesh a = ball, b = shuffled;
  sort_canonically(a);
  sort_canonically(b);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
  // Vertices ascend; the faces are the input's, as oriented corner triples.
  for (Eigen::Index i = 1; i < a.V.rows(); ++i)
    EXPECT_TRUE(std::lexicographical_compare(a.V.row(i - 1).data(), a.V.row(i - 1).data() + 3, a.V.row(i).data(), a.V.row(i).data() + 3));
  auto corner_triples = [](const Mesh& m) {
    std::set<std::array<double, 9>> out;
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      int k0 = 0;  // start at the lexicographically smallest corner, keeping the cycle
      for (int k = 1; k < 3; ++k)
        if (std::lexicographical_compare(m.V.row(m.F(f, k)).data(), m.V.row(m.F(f, k)).data() + 3,
                                         m.V.row(m.F(f, k0)).data(), m.V.row(m.F(f, k0)).data() + 3))
          k0 = k;
      std::array<double, 9> t;
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) t[size_t(3 * k + c)] = m.V(m.F(f, (k0 + k) % 3), c);
      out.insert(t);
    }
    return out;
  };
  EXPECT_EQ(corner_triples(a), corner_triples(ball));
}


// Regression (issue 18, bug 5): a PNG renamed to .stl said "the file holds no vertices".
TEST(MeshIo, NonStlFileNamedStlSaysItIsNotStl) {
  const std::string path = (fs::temp_directory_path() / "cagekit-renamed-image.stl").string();
  {
    std::ofstream out(path, std::ios::binary);
    const char png[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x02\0\0\0";
    out.write(png, sizeof png - 1);
    for (int i = 0; i < 300; ++i) out.put(char(i * 37));
  }
  try {
    (void)load_mesh(path);
    ADD_FAILURE() << "a PNG loaded as STL";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not an STL file"), std::string::npos) << what;
    EXPECT_NE(what.find("PNG"), std::string::npos) << what;
  }
  // Real STL files, binary and ASCII, still load.
  const Mesh ball = sphere({0, 0, 0}, 1.0, 1);
  save_mesh(ball, path);
  EXPECT_EQ(load_mesh(path).F.rows(), ball.F.rows());
  {
    std::ofstream out(path);
    out << "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
           "  endloop\n endfacet\nendsolid t\n";
  }
  EXPECT_EQ(load_mesh(path).F.rows(), 1);
  fs::remove(path);
}

namespace {

// ASCII STL of `m` (corners as floats, 9 digits), keywords in lowercase or in capitals.
std::string ascii_stl(const Mesh& m, bool capitals) {
  auto word = [capitals](std::string w) {
    if (capitals) std::transform(w.begin(), w.end(), w.begin(), [](char c) { return char(std::toupper(c)); });
    return w;
  };
  std::ostringstream ascii;
  ascii.precision(9);
  ascii << word("solid ball\n");
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    ascii << word(" facet normal 0 0 0\n  outer loop\n");
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f p = m.V.row(m.F(f, k)).cast<float>();
      ascii << word("   vertex ") << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    ascii << word("  endloop\n endfacet\n");
  }
  ascii << word("endsolid ball\n");
  return ascii.str();
}

// A little- or big-endian binary PLY of `m`: double x, y, z with an extra float property between
// them, an "edge" element before the faces, int indices with a uchar count.
std::string binary_ply(const Mesh& m, bool big_endian) {
  std::ostringstream h;
  h << "ply\nformat " << (big_endian ? "binary_big_endian" : "binary_little_endian") << " 1.0\ncomment made by a test\n"
    << "element vertex " << m.V.rows() << "\nproperty double x\nproperty float confidence\nproperty double y\n"
    << "property double z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nelement face " << m.F.rows()
    << "\nproperty list uchar int vertex_indices\nproperty uchar flags\nend_header\n";
  std::string bytes = h.str();
  auto put = [&](const void* p, size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (big_endian) std::reverse(b.begin(), b.end());
    bytes += b;
  };
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const float confidence = 0.5f;
    put(&m.V(v, 0), 8), put(&confidence, 4), put(&m.V(v, 1), 8), put(&m.V(v, 2), 8);
  }
  const int edge[2] = {0, 1};
  put(&edge[0], 4), put(&edge[1], 4);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const unsigned char three = 3, flags = 7;
    put(&three, 1);
    for (int k = 0; k < 3; ++k) put(&m.F(f, k), 4);
    put(&flags, 1);
  }
  return bytes;
}

}  // namespace

// Binary PLY in both byte orders, with properties and elements the mesh does not use, reads as
// the mesh it was written from, exactly (doubles); cut anywhere in its data it is truncated.
TEST(MeshIo, BinaryPlyInBothByteOrders) {
  const Mesh m = sphere({3e4, -2, 5}, 0.7, 2);
  for (const bool big : {false, true}) {
    const std::string bytes = binary_ply(m, big);
    const Mesh back = load_mesh(write_text(big ? "big.ply" : "little.ply", bytes));
    EXPECT_EQ(back.V, m.V) << big;
    EXPECT_EQ(back.F, m.F) << big;
    for (const size_t cut : {size_t(1), size_t(17), bytes.size() / 2})
      EXPECT_NE(error_of(write_text("cut.ply", bytes.substr(0, bytes.size() - cut))).find("truncated"), std::string::npos);
  }
  // A header that declares more than the file holds is refused before anything is read.
  const std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n" + std::string(64, '\0');
  EXPECT_NE(error_of(write_text("huge.ply", huge)).find("truncated or its header is wrong"), std::string::npos);
  // A list length below zero, and an index out of range.
  std::string bad = binary_ply(m, false);
  const size_t faces = bad.size() - size_t(m.F.rows()) * 14;
  bad[faces + 1] = char(0xff), bad[faces + 2] = char(0xff), bad[faces + 3] = char(0xff), bad[faces + 4] = char(0x7f);
  EXPECT_NE(error_of(write_text("bad_index.ply", bad)).find("not an index below"), std::string::npos);
}

// Issue 29: PLY triangle strips ("tristrips", as igea.ply stores its faces) were skipped and the
// model caged as a point cloud. A ball as strips of pairs of its triangles, -1 between strips:
// the same closed, consistently oriented ball.
TEST(MeshIo, PlyTriangleStripsAreRead) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 2);
  std::ostringstream t;
  t << "ply\nformat ascii 1.0\nelement vertex " << m.V.rows()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement tristrips 1\n"
       "property list int int vertex_indices\nend_header\n";
  t.precision(17);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) t << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
  std::vector<int> strip;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    if (!strip.empty()) strip.push_back(-1);
    strip.insert(strip.end(), {m.F(f, 0), m.F(f, 1), m.F(f, 2)});
  }
  t << strip.size();
  for (int i : strip) t << " " << i;
  t << "\n";
  const Mesh back = load_mesh(write_text("strips.ply", t.str()));
  EXPECT_EQ(back.F.rows(), m.F.rows());
  EXPECT_TRUE(check_topology(back).closed && check_topology(back).oriented);
  EXPECT_NEAR(signed_volume(back), signed_volume(m), 1e-12);
  // One strip over a quad: (0 1 2) and (2 1 3), both facing +z.
  const std::string quad = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                           "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 2 3\n";
  const Mesh q = load_mesh(write_text("quad.ply", quad));
  ASSERT_EQ(q.F.rows(), 2);
  EXPECT_EQ(q.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(q.F.row(1), Eigen::RowVector3i(2, 1, 3));
}

// STL gives each triangle its corners by position: ASCII and binary STL of one mesh read as the
// same mesh, corners at one position one vertex (first appearance order), faces as written.
TEST(MeshIo, StlCornersBecomeSharedVertices) {
  const Mesh m = sphere({0, 0, 0}, 1.0, 2);
  const std::string binary = (scratch() / "ball.stl").string();
  save_mesh(m, binary);
  const std::string ascii = ascii_stl(m, false);
  const Mesh a = load_mesh(binary), b = load_mesh(write_text("ascii.stl", ascii));
  ASSERT_EQ(a.V.rows(), m.V.rows());
  EXPECT_EQ(a.F.rows(), m.F.rows());
  EXPECT_LT((a.V - b.V).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(check_topology(a).closed, true);
  // Each face's corners are the original corners (to float precision).
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_LT((a.V.row(a.F(f, k)) - m.V.row(m.F(f, k))).cwiseAbs().maxCoeff(), 1e-6);
  // Cut inside a facet: truncated.
  EXPECT_NE(error_of(write_text("cut.stl", ascii.substr(0, ascii.find("endloop", ascii.size() / 2)))).find("truncated"),
            std::string::npos);
}

// OBJ corners as i, i/t, i/t/n, i//n and negative (relative) numbers; polygons fanned; other
// lines ignored; a corner beyond the vertices refused.
TEST(MeshIo, ObjCornerFormsAndPolygons) {
  const std::string text =
      "# a square pyramid\nmtllib x.mtl\no pyramid\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1 1.0\n"
      "vt 0 0\nvn 0 0 1\ng sides\nusemtl grey\ns off\nf 1/1 4/1 3/1 2/1\nf 1//1 2//1 5//1\nf 2/1/1 3/1/1 5/1/1\n"
      "f -2 -1 -3\nf 4 1 5\nl 1 2\n";
  const Mesh m = load_mesh(write_text("pyramid.obj", text));
  ASSERT_EQ(m.V.rows(), 5);
  ASSERT_EQ(m.F.rows(), 6);  // the square as two triangles, four sides
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 3, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 1));
  EXPECT_EQ(m.F.row(4), Eigen::RowVector3i(3, 4, 2));  // -2 -1 -3 after five vertices
  EXPECT_TRUE(check_topology(m).closed);
  EXPECT_NE(error_of(write_text("beyond.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of(write_text("word.obj", "v 0 0 zero\n")).find("'zero' for a coordinate"), std::string::npos);
}

// Loading reports progress, in order, and stops when asked.
TEST(MeshIo, LoadingReportsProgressAndCancels) {
  const std::string path = (scratch() / "dense.off").string();
  save_mesh(sphere({0, 0, 0}, 1.0, 6), path);  // 40962 vertices, 81920 faces: over 64k lines
  std::vector<double> seen;
  const Mesh m = load_mesh(path, [&](double f) { return seen.push_back(f), true; });
  EXPECT_EQ(m.F.rows(), 81920);
  ASSERT_GE(seen.size(), 1u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_THROW(load_mesh(path, [](double) { return false; }), Cancelled);
}

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void expect_same_mesh(const Mesh& got, const Mesh& want, const std::string& what) {
  ASSERT_EQ(got.V.rows(), want.V.rows()) << what;
  ASSERT_EQ(got.F.rows(), want.F.rows()) << what;
  EXPECT_LT((got.V - want.V).cwiseAbs().maxCoeff(), 1e-5) << what;
  EXPECT_EQ(got.F, want.F) << what;
}

}  // namespace

// What writers produce besides the plain forms: a UTF-8 byte-order mark, OFF without its unused
// edge count or with a lowercase keyword, old Mac line ends (CR alone), ASCII STL in capitals,
// binary STL with its count left at 0 or a few bytes of padding. Each reads as the mesh written.
TEST(MeshIo, WritersVariantsReadAsTheMesh) {
  const Mesh m = sphere({1, 2, 3}, 0.5, 2);
  std::map<std::string, std::string> file;
  for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
    const std::string path = (scratch() / (std::string("plain") + ext)).string();
    save_mesh(m, path);
    file[ext] = read_bytes(path);
  }
  const Mesh from_stl = load_mesh(write_text("plain-copy.stl", file[".stl"]));
  for (const char* ext : {".obj", ".off", ".ply"})
    expect_same_mesh(load_mesh(write_text(std::string("bom") + ext, "\xEF\xBB\xBF" + file[ext])), m, std::string("BOM ") + ext);

  std::string off = file[".off"];
  const size_t counts_end = off.find('\n', off.find('\n') + 1);  // "OFF\nV F E\n" as written
  const std::string counts = off.substr(off.find('\n') + 1, counts_end - off.find('\n') - 1);
  const std::string no_edges = "OFF\n" + counts.substr(0, counts.rfind(' ')) + off.substr(counts_end);
  expect_same_mesh(load_mesh(write_text("no-edges.off", no_edges)), m, "OFF without the edge count");
  expect_same_mesh(load_mesh(write_text("lower.off", "off" + off.substr(3))), m, "lowercase off");
  for (const char* ext : {".obj", ".off"}) {
    std::string cr = file[ext];
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    expect_same_mesh(load_mesh(write_text(std::string("cr") + ext, cr)), m, std::string("CR line ends ") + ext);
  }

  expect_same_mesh(load_mesh(write_text("caps.stl", "\xEF\xBB\xBF" + ascii_stl(from_stl, true))), from_stl,
                   "ASCII STL in capitals, with a byte-order mark");
  std::string count0 = file[".stl"];
  std::fill(count0.begin() + 80, count0.begin() + 84, '\0');
  expect_same_mesh(load_mesh(write_text("count0.stl", count0)), from_stl, "binary STL, count 0");
  expect_same_mesh(load_mesh(write_text("padded.stl", file[".stl"] + std::string(4, '\0'))), from_stl, "binary STL, padded");
}

// Headers whose counts do not match the data. Data after the declared elements is read as
// declared (as other readers do: CGAL's prim.off has a triangle past its face count) and said in
// a warning, so it is not lost silently; a binary STL cut short says it is truncated.
TEST(MeshIo, DataPastTheDeclaredCountsIsWarnedAbout) {
  const Mesh m = sphere({1, 2, 3}, 0.5, 2);
  const Eigen::Index nf = m.F.rows(), fewer = nf - 5;
  for (const char* ext : {".off", ".ply", ".stl"}) save_mesh(m, (scratch() / (std::string("ball") + ext)).string());
  auto load_warned = [](const std::string& path, Eigen::Index faces, const std::string& warning) {
    std::vector<std::string> warnings;
    const Mesh got = load_mesh(path, {}, &warnings);
    EXPECT_EQ(got.F.rows(), faces) << path;
    ASSERT_EQ(warnings.size(), 1u) << path;
    EXPECT_NE(warnings[0].find(warning), std::string::npos) << warnings[0];
  };
  std::string off = read_bytes((scratch() / "ball.off").string());
  const std::string declared = " " + std::to_string(nf) + " ";
  ASSERT_NE(off.find(declared), std::string::npos);
  off.replace(off.find(declared), declared.size(), " " + std::to_string(fewer) + " ");
  load_warned(write_text("fewer.off", off), fewer, "holds more after the " + std::to_string(fewer) + " faces its header declares");
  std::string ply = read_bytes((scratch() / "ball.ply").string());
  const std::string face_line = "element face " + std::to_string(nf);
  ASSERT_NE(ply.find(face_line), std::string::npos);
  ply.replace(ply.find(face_line), face_line.size(), "element face " + std::to_string(fewer));
  load_warned(write_text("fewer.ply", ply), fewer, "after the elements its header declares");
  for (const bool big : {false, true}) {
    const std::string bin = binary_ply(m, big);
    load_warned(write_text("extra.ply", bin + "junk"), nf, "holds more (4 bytes)");
    std::vector<std::string> warnings;
    EXPECT_EQ(load_mesh(write_text("newline.ply", bin + "\n"), {}, &warnings).F.rows(), nf);
    EXPECT_TRUE(warnings.empty()) << big;  // a line end after the data is padding
  }
  // The plain files warn about nothing.
  for (const char* ext : {".off", ".ply", ".stl"}) {
    std::vector<std::string> warnings;
    (void)load_mesh((scratch() / (std::string("ball") + ext)).string(), {}, &warnings);
    EXPECT_TRUE(warnings.empty()) << ext;
  }
  const std::string stl = read_bytes((scratch() / "ball.stl").string());
  const std::string cut = error_of(write_text("cut-binary.stl", stl.substr(0, stl.size() / 2)));
  EXPECT_NE(cut.find("declares " + std::to_string(nf) + " triangles"), std::string::npos) << cut;
  EXPECT_NE(cut.find("truncated"), std::string::npos) << cut;
}
