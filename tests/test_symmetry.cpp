// Symmetric cages (issue 26): exactly mirror-symmetric, enclosing the model and its mirror image,
// within the budget; models without symmetry get today's cage.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/generate/generate_cage.hpp"
#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_io.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;

namespace {

Mesh reflected(const Mesh& m, const MirrorPlane& plane) {
  Mesh out = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) out.V.row(v) = plane.reflect(m.V.row(v).transpose()).transpose();
  out.F.col(1) = m.F.col(2);
  out.F.col(2) = m.F.col(1);
  return out;
}

// The definition of a symmetric cage: every vertex off the plane has a partner within 1e-12 of
// the diagonal of its mirror image, the plane's vertices lie on it, each vertex is in exactly
// one of the two lists, and faces map to faces. Then the checks, on the model and its image.
void expect_exactly_symmetric(const CageResult& r, const Mesh& model, const char* what) {
  ASSERT_TRUE(r.symmetry.symmetric_cage) << what << ": " << r.symmetry.reason;
  const MirrorPlane& plane = r.symmetry.plane.plane;
  const double tol = 1e-12 * bounding_diagonal(model.V);
  const Mesh& c = r.cage;
  std::vector<int> image(size_t(c.V.rows()), -1);
  for (const auto& [i, j] : r.symmetry.pairs) {
    ASSERT_EQ(image[size_t(i)], -1);
    ASSERT_EQ(image[size_t(j)], -1);
    image[size_t(i)] = j, image[size_t(j)] = i;
    EXPECT_LE((plane.reflect(vertex(c, i)) - vertex(c, j)).norm(), tol) << what << ": pair " << i << ", " << j;
    EXPECT_GT(std::abs((vertex(c, i) - plane.point).dot(plane.normal)), tol);
  }
  for (const int k : r.symmetry.on_plane) {
    ASSERT_EQ(image[size_t(k)], -1);
    image[size_t(k)] = k;
    EXPECT_LE(std::abs((vertex(c, k) - plane.point).dot(plane.normal)), tol) << what << ": plane vertex " << k;
  }
  for (const int i : image) ASSERT_GE(i, 0) << what << ": a vertex in neither list";
  std::set<std::array<int, 3>> faces;
  auto key = [](int a, int b, int c) {
    std::array<int, 3> k{a, b, c};
    std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());
    return k;
  };
  for (Eigen::Index f = 0; f < c.F.rows(); ++f) faces.insert(key(c.F(f, 0), c.F(f, 1), c.F(f, 2)));
  for (Eigen::Index f = 0; f < c.F.rows(); ++f)
    EXPECT_TRUE(faces.count(key(image[size_t(c.F(f, 0))], image[size_t(c.F(f, 2))], image[size_t(c.F(f, 1))])))
        << what << ": face " << f << "'s image is no face";
  EXPECT_TRUE(r.evaluation.checks.encloses) << what << ": " << r.evaluation.checks.failures();
  const CageChecks image_checks = check_cage(c, reflected(model, plane));
  EXPECT_TRUE(image_checks.encloses) << what << ", the model's mirror image: " << image_checks.failures();
}

}  // namespace

TEST(SymmetricCage, CowGetsAnExactlySymmetricCageWithinTheBudget) {
  const Mesh cow = load_mesh(cgal_model("cow.off"));
  GenerateOptions opt;
  opt.symmetry = SymmetryMode::Auto;
  opt.max_cage_vertices = 102;
  const CageResult r = generate_cage(cow, opt);
  expect_exactly_symmetric(r, cow, "cow");
  EXPECT_LE(r.cage.V.rows(), 102);
  EXPECT_EQ(int(r.cage.V.rows()), 2 * int(r.symmetry.pairs.size()) + int(r.symmetry.on_plane.size()));
  EXPECT_TRUE(r.symmetry.plane.symmetric);
  std::printf("cow, symmetric at 102: %d vertices (%zu pairs, %zu on the plane), volume ratio %.3f\n",
              int(r.cage.V.rows()), r.symmetry.pairs.size(), r.symmetry.on_plane.size(), r.evaluation.volume_ratio);
}

// The plane and the cage move with the model: a turned and moved cow's symmetric cage is exact in
// world coordinates, across the turned plane.
TEST(SymmetricCage, APosedCowsCageIsSymmetricAcrossThePosedPlane) {
  const Mesh cow = load_mesh(cgal_model("cow.off"));
  const Mat3 rot = rotation(0.4, -0.3, 1.1);
  const Vec3 t(3, -2, 0.5);
  const Mesh posed = transformed(cow, rot, t);
  GenerateOptions opt;
  opt.symmetry = SymmetryMode::Auto;
  const CageResult at_rest = generate_cage(cow, opt);
  const CageResult r = generate_cage(posed, opt);
  expect_exactly_symmetric(r, posed, "posed cow");
  EXPECT_GT(std::abs(r.symmetry.plane.plane.normal.dot(rot * at_rest.symmetry.plane.plane.normal)), 0.999);
  EXPECT_LT(std::abs((r.symmetry.plane.plane.point - (rot * at_rest.symmetry.plane.plane.point + t))
                         .dot(r.symmetry.plane.plane.normal)),
            1e-3 * bounding_diagonal(cow.V));
}

// A model without symmetry: auto measures it, says why not, and gives today's cage bit for bit.
TEST(SymmetricCage, ArmadilloIsNotSymmetricAndGetsTodaysCage) {
  const Mesh armadillo = load_mesh(cgal_model("armadillo.off"));
  GenerateOptions off;
  off.max_cage_vertices = 120;
  GenerateOptions autom = off;
  autom.symmetry = SymmetryMode::Auto;
  const CageResult a = generate_cage(armadillo, off), b = generate_cage(armadillo, autom);
  EXPECT_FALSE(a.symmetry.measured);
  EXPECT_TRUE(b.symmetry.measured);
  EXPECT_FALSE(b.symmetry.plane.symmetric);
  EXPECT_FALSE(b.symmetry.symmetric_cage);
  EXPECT_NE(b.symmetry.reason.find("not symmetric"), std::string::npos) << b.symmetry.reason;
  EXPECT_TRUE(a.cage.V == b.cage.V);
  EXPECT_TRUE(a.cage.F == b.cage.F);
}

// A plane asked for on a model that is not symmetric across it: the cage is symmetric all the
// same and holds the model and its image (the budget counts a pair twice, a plane vertex once).
TEST(SymmetricCage, AForcedPlaneOnAnAsymmetricModelHoldsTheModelAndItsImage) {
  const Mesh elephant = load_mesh(cgal_model("elephant.off"));
  for (const SymmetryMode mode : {SymmetryMode::X, SymmetryMode::Z}) {
    GenerateOptions opt;
    opt.symmetry = mode;
    opt.max_cage_vertices = 90;
    const CageResult r = generate_cage(elephant, opt);
    expect_exactly_symmetric(r, elephant, mode == SymmetryMode::X ? "elephant, x" : "elephant, z");
    EXPECT_LE(r.cage.V.rows(), 90);
    const Vec3 axis = Vec3::Unit(mode == SymmetryMode::X ? 0 : 2);
    EXPECT_GT(std::abs(r.symmetry.plane.plane.normal.dot(axis)), std::cos(10.0 * M_PI / 180.0));
  }
}
