// A corpus of broken and awkward files, made here: each must end in a clear one-line error
// (exit 1, no output file) or a verified cage (exit 0); never a crash, a hang or exit 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/mesh/mesh_io.hpp"
#include "test_shapes.hpp"

namespace fs = std::filesystem;
using namespace cagekit;

namespace {

fs::path corpus_dir() {
  fs::path d = fs::temp_directory_path() / ("cagekit-corpus-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string off_text(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << m.V.rows() << " " << m.F.rows() << " 0\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) s << m.V(i, 0) << " " << m.V(i, 1) << " " << m.V(i, 2) << "\n";
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) s << "3 " << m.F(f, 0) << " " << m.F(f, 1) << " " << m.F(f, 2) << "\n";
  return s.str();
}

enum class Expect { Error, Cage };

struct Case {
  std::string name, text;
  Expect expect;
};

std::vector<Case> corpus() {
  const Mesh ball = test::sphere({0, 0, 0}, 1.0, 2);
  const std::string good = off_text(ball);
  std::vector<Case> c;
  c.push_back({"truncated.off", good.substr(0, good.size() / 2), Expect::Error});
  c.push_back({"truncated_header.off", "OFF\n642 1280", Expect::Error});
  c.push_back({"truncated_in_vertices.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n", Expect::Error});
  // Regression (fuzzer): a header declaring 8 million faces in a tiny file made OpenMesh reserve
  // them first (a 30 s stall under the sanitizers).
  c.push_back({"truncated_huge_face_count.off",
               "OFF\n6 8192000 0\n0 0 1\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n0 0 -1\n3 0 4 1\n3 1 5 2\n", Expect::Error});
  std::mt19937 rng(5);
  std::string noise(4096, '\0');
  for (char& ch : noise) ch = char(rng() & 0xff);
  c.push_back({"random.off", noise, Expect::Error});
  c.push_back({"random.stl", noise, Expect::Error});
  c.push_back({"random.ply", noise, Expect::Error});
  c.push_back({"random.obj", noise, Expect::Error});
  c.push_back({"wrong_header.off", "PLY\n" + good.substr(4), Expect::Error});
  c.push_back({"wrong_header.ply", "ply\nformat ascii 9.0\nend_header\n", Expect::Error});
  c.push_back({"nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", Expect::Error});
  c.push_back({"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 inf\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", Expect::Error});
  c.push_back({"huge.off", "OFF\n4 4 0\n0 0 0\n1e300 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", Expect::Error});
  c.push_back({"index_out_of_range.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 9\n3 0 3 2\n3 1 2 3\n", Expect::Error});
  c.push_back({"negative_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 -9\nf 1 4 3\nf 2 3 4\n", Expect::Error});
  // Regression (fuzzer): a face line declaring 4 billion vertices made OpenMesh allocate 16 GB.
  c.push_back({"face_count_too_large.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n4294967295 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
               Expect::Error});
  // Regression (fuzzer): "00-1.19 ..." read as 0 vertices and -1 faces, which OpenMesh reserved.
  c.push_back({"negative_count.off", "OFF\n00-1.192 0 1\n1 0 0\n3 0 4 1\n", Expect::Error});
  // Regression (fuzzer): a non-numeric vertex index in a face line made OpenMesh allocate without end.
  c.push_back({"face_index_not_a_number.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 \xd1\xd1 x 3\n3 0 3 2\n3 1 2 3\n",
               Expect::Error});
  // Regression (fuzzer): counts split over lines with too few coordinates after them.
  c.push_back({"counts_over_lines.off", "OFF\n4 \n 3 1\n3 0 2 1\n3 0 0\n0 0 0\n1 0\n-0.2 0.1 0.08\n-02\n3 1 2 3\n",
               Expect::Error});
  // Regression (fuzzer): an "OFF9" header with 2e12 vertices and no readable face count.
  c.push_back({"huge_vertex_count.off", std::string("OFF9 \n2160001920000\n-\x01\0\0\n1 5 \n", 28), Expect::Error});
  // Regression (fuzzer): "OFF\x1a" passed for a variant and was left unchecked; a second header
  // inside the vertices then made OpenMesh reserve gigabytes.
  c.push_back({"keyword_with_control_char.off",
               std::string("OFF\x1a 8 12 0\n-1 -1 -1\n-1 1 -1\n1 1 -1000 1.686\0OFF\n6 8 0\n0 1.686 0\n3 1 5 6\n", 71),
               Expect::Error});
  // Regression (fuzzer): a face count of 40 digits overflowed the stream and passed the size check.
  c.push_back({"face_count_40_digits.off",
               "OFF\n8 6666666666666666666666666666666666666661 2 0\n-1 -1 -1\n3 7 4 3\n", Expect::Error});
  // Regression (fuzzer): a coordinate with a NUL inside ("1.686\0OFF") passed as a number.
  c.push_back({"nul_inside_number.off",
               std::string("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1.686\0OFF\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", 71),
               Expect::Error});
  // Regression (fuzzer): counts on the keyword line ("OFF\v8 12 0") made OpenMesh read "-1" as
  // the vertex count; such files are legal and now load.
  c.push_back({"counts_on_keyword_line.off",
               "OFF 8 12 0\n-1 -1 -1\n-1 1 -1\n1 1 -1\n1 -1 -1\n-1 -1 1\n-1 1 1\n1 1 1\n1 -1 1\n"
               "3 0 1 2\n3 0 2 3\n3 4 6 5\n3 4 7 6\n3 0 4 5\n3 0 5 1\n3 1 5 6\n3 1 6 2\n3 2 6 7\n3 2 7 3\n3 3 7 4\n3 3 4 0\n",
               Expect::Cage});
  // Regression (fuzzer, 10-minute run): a vertex spread over two lines shifted OpenMesh's reading
  // (three coordinates, then the rest of the line skipped), so "-2" after a face's indices became
  // the next face's vertex count, read as 4 billion: a 6 GB allocation.
  c.push_back({"vertex_over_two_lines.off",
               "OFF\n8 3  0 4 1\n3  3  7 2 6\n3  4 0 3\n3  7 4 3\n3  6 4 7\n3  6 5 4\n3  \n3 1 5 2 \n3 2 3 0 \n"
               "3 3 5 4 \n3 1 2 0 -2 5 \x88\n3  2 1 6\n",
               Expect::Error});
  // Colours after a face's indices: OpenMesh would read them as the next face; they are dropped.
  c.push_back({"face_colours.off",
               "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 .7 0 0\n3 0 1 3 .7 0 0\n3 0 3 2 .7 0 0\n3 1 2 3 .7 0 0\n",
               Expect::Cage});
  // Regression (fuzzer): a face's vertex count of 61 digits overflowed the colour stripping.
  c.push_back({"face_count_61_digits_with_values.off",
               "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n4111111111111111111111111111111111111111111111111111111111111 0 1 3\n"
               "3 0 3 2\n3 1 2 3\n",
               Expect::Error});
  // Regression (fuzzer): the file ends right after a vertex line while more vertices are declared.
  c.push_back({"ends_after_a_vertex_line.off", "OFF\n6 8 0\n0.0 1.686 0.0\n1.192 .192 0.000003 2 5 \n", Expect::Error});
  // Vertex colours (COFF) and comments load.
  c.push_back({"coff_with_comments.off",
               "# a comment\nCOFF\n8 12 0\n-1 -1 -1 255 0 0 255\n-1 1 -1 255 0 0 255 # red\n1 1 -1 0 255 0 255\n"
               "1 -1 -1 0 255 0 255\n-1 -1 1 0 0 255 255\n-1 1 1 0 0 255 255\n1 1 1 9 9 9 255\n1 -1 1 9 9 9 255\n"
               "3 0 1 2\n3 0 2 3\n3 4 6 5\n3 4 7 6\n3 0 4 5\n3 0 5 1\n3 1 5 6\n3 1 6 2\n3 2 6 7\n3 2 7 3\n3 3 7 4\n3 3 4 0\n",
               Expect::Cage});
  c.push_back({"single_triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Expect::Error});
  c.push_back({"one_point.off", "OFF\n1 0 0\n0.5 0.5 0.5\n", Expect::Error});
  c.push_back({"empty_mesh.off", "OFF\n0 0 0\n", Expect::Error});
  {  // faces with a repeated vertex, and zero-area faces, among good ones
    std::string t = good;
    const size_t p = t.find(' ', 4);
    const int nf = int(ball.F.rows());
    t.replace(t.find(std::to_string(nf), p), std::to_string(nf).size(), std::to_string(nf + 2));
    t += "3 0 0 1\n3 0 1 1\n";
    c.push_back({"repeated_vertex_faces.off", t, Expect::Cage});
  }
  {
    Mesh z = ball;  // zero-area: three collinear vertices appended
    z.V.conservativeResize(z.V.rows() + 3, 3);
    z.V.row(z.V.rows() - 3) << 0, 0, 0.1;
    z.V.row(z.V.rows() - 2) << 0, 0, 0.2;
    z.V.row(z.V.rows() - 1) << 0, 0, 0.3;
    z.F.conservativeResize(z.F.rows() + 1, 3);
    z.F.row(z.F.rows() - 1) << int(z.V.rows()) - 3, int(z.V.rows()) - 2, int(z.V.rows()) - 1;
    c.push_back({"zero_area_face.off", off_text(z), Expect::Cage});
  }
  {
    Mesh d = ball;  // every vertex twice (faces use the first copies; the rest are unused)
    d.V.conservativeResize(2 * ball.V.rows(), 3);
    d.V.bottomRows(ball.V.rows()) = ball.V;
    c.push_back({"duplicated_vertices.off", off_text(d), Expect::Cage});
  }
  {
    Mesh open = ball;
    open.F.conservativeResize(open.F.rows() - 3, 3);
    c.push_back({"open_mesh.off", off_text(open), Expect::Cage});
  }
  {  // two balls sharing an edge-fan: a non-manifold edge
    Mesh nm = test::concatenate(ball, test::transformed(ball, Mat3::Identity(), {2.0, 0, 0}));
    nm.F.conservativeResize(nm.F.rows() + 1, 3);
    nm.F.row(nm.F.rows() - 1) << nm.F(0, 0), nm.F(0, 1), int(ball.V.rows());
    c.push_back({"nonmanifold_edge.off", off_text(nm), Expect::Cage});
  }
  c.push_back({"two_disjoint_models.off",
               off_text(test::concatenate(ball, test::transformed(ball, Mat3::Identity(), {5.0, 1.0, 0}))), Expect::Cage});
  {  // Regression (fuzzer): a NUL byte past the first 512 made the number scan loop forever.
    std::string t = good;
    t.insert(t.size() / 2 + 700 < t.size() ? 700 : t.size() / 2, 1, '\0');
    c.push_back({"nul_in_ascii.off", t, Expect::Error});  // corrupt: an error, and promptly
  }
  // Regression (fuzzer, 600 s): a PLY header with an unknown keyword and no end_header made
  // OpenMesh loop forever.
  c.push_back({"ply_header_without_end.ply",
               std::string("ply\nformat ascii 1.0\nek\0ment vertex 4\npropehar int vertex_indi\xff\xff\xff\n3  3\n", 71),
               Expect::Error});
  // Regression (fuzzer, second run): OpenMesh also looped forever on an unknown property type.
  c.push_back({"ply_unknown_property_type.ply",
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty doubl-1.192000 e x\nproperty double y\n"
               "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
               "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
               Expect::Error});
  // A PLY with a vertex element and no face element is a point cloud (it was refused: "a
  // negative face count").
  c.push_back({"point_cloud.ply", [&] {
                 const Mesh pc = test::sphere({0, 0, 0}, 1.0, 2);
                 std::ostringstream t;
                 t << "ply\nformat ascii 1.0\nelement vertex " << pc.V.rows()
                   << "\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
                 for (Eigen::Index i = 0; i < pc.V.rows(); ++i) t << pc.V(i, 0) << " " << pc.V(i, 1) << " " << pc.V(i, 2) << "\n";
                 return t.str();
               }(), Expect::Cage});
  c.push_back({"point_cloud.off", [&] {
                 Mesh pc;
                 pc.V = test::sphere({0, 0, 0}, 1.0, 4).V;
                 return off_text(pc);
               }(), Expect::Cage});
  // Issue 29: an OBJ cut short was caged: cut before its faces as a point cloud, cut inside a
  // face line as a partial mesh.
  {
    std::ostringstream obj;
    obj.precision(17);
    for (Eigen::Index i = 0; i < ball.V.rows(); ++i) obj << "v " << ball.V(i, 0) << " " << ball.V(i, 1) << " " << ball.V(i, 2) << "\n";
    const std::string vertices = obj.str();
    for (Eigen::Index f = 0; f < ball.F.rows(); ++f) obj << "f " << ball.F(f, 0) + 1 << "//1 " << ball.F(f, 1) + 1 << "//1 " << ball.F(f, 2) + 1 << "//1\n";
    const std::string whole = obj.str();
    c.push_back({"whole_with_normals.obj", whole, Expect::Cage});
    c.push_back({"truncated_before_faces.obj", vertices.substr(0, vertices.size() - 7), Expect::Error});
    const size_t cut = whole.find("//", whole.size() / 2);
    c.push_back({"truncated_in_face.obj", whole.substr(0, cut + 2), Expect::Error});
    c.push_back({"truncated_face_two_corners.obj", whole.substr(0, whole.find('\n', whole.size() / 2) + 1) + "f 1//1 2//1",
                 Expect::Error});
    c.push_back({"corrupt_corner.obj", vertices + "f 1 2 3/4/5/6\n", Expect::Error});
  }
  // Issue 29: extreme magnitudes of a real model (crashes and a hang before), and a binary STL
  // with coordinates up to 2e38 (valid floats: a crash inside the wrap).
  {
    const Mesh cow = load_mesh(test::cgal_model("cow.off"));
    for (const char* scale : {"1e-300", "1e-30", "1e30", "1e100", "1e149"}) {
      Mesh m = cow;
      m.V *= std::stod(scale);
      c.push_back({std::string("cow_scaled_") + scale + ".off", off_text(m), Expect::Cage});
    }
    // Tiny and huge parts in one model: beside the cow, a copy 1e6 times larger.
    const Mesh mixed = test::concatenate(cow, test::transformed(cow, Mat3::Identity() * 1e6, {3e6, 0, 0}));
    c.push_back({"cow_mixed_magnitudes.off", off_text(mixed), Expect::Cage});
    Mesh huge = cow;
    huge.V *= 2e38 / huge.V.cwiseAbs().maxCoeff();
    std::string stl(80, ' ');
    auto put = [&stl](const auto& value) { stl.append(reinterpret_cast<const char*>(&value), sizeof value); };
    put(uint32_t(huge.F.rows()));
    for (Eigen::Index f = 0; f < huge.F.rows(); ++f) {
      for (int k = 0; k < 3; ++k) put(0.0f);  // the normal
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) put(float(huge.V(huge.F(f, k), a)));
      put(uint16_t(0));
    }
    c.push_back({"cow_2e38.stl", stl, Expect::Cage});
    // A stray triangle 1e8 away: caged with the cow (a box of the span, reported as a far piece).
    c.push_back({"cow_stray_triangle.off", off_text(test::with_stray_triangle(cow)), Expect::Cage});
  }
  return c;
}

int run_cli(const std::string& args, std::string& err) {
  const std::string errfile = (corpus_dir() / "stderr.txt").string();
  const int status = std::system(("timeout 120 " + std::string(CAGEKIT_CLI) + " " + args + " >/dev/null 2>" + errfile).c_str());
  std::ifstream in(errfile);
  std::stringstream s;
  s << in.rdbuf();
  err = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ClearErrorOrVerifiedCage) {
  const Case& c = GetParam();
  const fs::path in = corpus_dir() / c.name, out = corpus_dir() / (c.name + ".cage.obj");
  std::ofstream(in, std::ios::binary) << c.text;
  fs::remove(out);
  std::string err;
  const int code = run_cli("generate " + in.string() + " -o " + out.string(), err);
  std::printf("%s -> exit %d %s", c.name.c_str(), code, err.c_str());
  if (c.expect == Expect::Error) {
    EXPECT_EQ(code, 1) << err;
    EXPECT_NE(err.find("error: "), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    EXPECT_FALSE(fs::exists(out));
    if (c.name.rfind("truncated", 0) == 0) EXPECT_NE(err.find("truncated"), std::string::npos) << err;
    if (c.name.rfind("nan", 0) == 0 || c.name.rfind("inf", 0) == 0)
      EXPECT_NE(err.find("NaN or infinite"), std::string::npos) << err;
  } else {
    EXPECT_EQ(code, 0) << err;
    EXPECT_TRUE(fs::exists(out));
    if (c.name == "cow_stray_triangle.off") EXPECT_NE(err.find("1 piece far from the rest"), std::string::npos) << err;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& ch : n) if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });
