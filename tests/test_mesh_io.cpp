#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "core/mesh/mesh_io.hpp"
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
    if (std::string(ext) != ".stl") {  // STL has no shared vertices; OpenMesh re-merges them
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
