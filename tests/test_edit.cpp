// Cage edits (core/edit, issue 24): every op keeps the cage closed, 2-manifold and oriented, and on
// a roomy cage every check passes after it; refusals say why and change nothing; vertex maps carry
// any pose along; mirrored ops edit the partner too.
#include <gtest/gtest.h>

#include "core/deform/cage_deformer.hpp"
#include "core/edit/cage_validity.hpp"
#include "core/edit/edit_script.hpp"
#include "core/edit/snap_to_model.hpp"
#include "core/edit/soft_selection.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/cage_checks.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/mesh_topology.hpp"
#include "test_shapes.hpp"

using namespace cagekit;

namespace {

// A roomy cage (an icosphere of radius 2, 42 vertices) around a ball of radius 0.6.
const Mesh& cage() {
  static const Mesh c = test::sphere({0, 0, 0}, 2.0, 1);
  return c;
}
const Mesh& model() {
  static const Mesh m = test::sphere({0, 0, 0}, 0.6, 2);
  return m;
}

// `moved`: the edit moved a vertex (else the map reproduces every position).
void expect_valid(const EditResult& r, const Mesh& before, bool moved = false) {
  const TopologyReport t = check_topology(r.cage);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  const CageChecks c = check_cage(r.cage, model());
  EXPECT_TRUE(c.all_pass()) << c.failures();
  EXPECT_EQ(r.map.new_of_old.size(), size_t(before.V.rows()));
  EXPECT_EQ(r.map.new_count(), r.cage.V.rows());
  const Points carried = apply_vertex_map(before.V, r.map);
  ASSERT_EQ(carried.rows(), r.cage.V.rows());
  if (!moved) EXPECT_TRUE(carried == r.cage.V);
  // Euler characteristic of a sphere: V - E + F = 2, E = 3F/2.
  EXPECT_EQ(r.cage.V.rows() - r.cage.F.rows() * 3 / 2 + r.cage.F.rows(), 2);
}

template <class F>
void expect_refused(F&& edit, const std::string& says, bool names_nothing) {
  try {
    (void)edit();
    ADD_FAILURE() << "accepted, expected: " << says;
  } catch (const EditRefused& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    EXPECT_EQ(e.names_nothing, names_nothing) << e.what();
  }
}

int edge_count_of(const Mesh& m) { return int(m.F.rows() * 3 / 2); }

}  // namespace

TEST(CageEdit, SplitEdgeAddsTheMidpointAndKeepsTheSurface) {
  const Mesh& c = cage();
  const int i = c.F(0, 0), j = c.F(0, 1);
  const EditResult r = split_edge(c, i, j);
  expect_valid(r, c);
  ASSERT_EQ(r.cage.V.rows(), c.V.rows() + 1);
  EXPECT_TRUE(r.cage.V.row(c.V.rows()).isApprox(0.5 * (c.V.row(i) + c.V.row(j))));
  EXPECT_NEAR(signed_volume(r.cage), signed_volume(c), 1e-12);  // the same surface
  EXPECT_EQ(edge_count_of(r.cage), edge_count_of(c) + 3);
  EXPECT_THROW(edge_faces(r.cage, i, j), EditRefused);  // the edge is two now
}

TEST(CageEdit, SubdivideFaceAddsTheCentroid) {
  const Mesh& c = cage();
  const EditResult r = subdivide_face(c, c.F(3, 2), c.F(3, 0), c.F(3, 1));  // any corner order
  expect_valid(r, c);
  EXPECT_TRUE(r.cage.V.row(c.V.rows()).isApprox((c.V.row(c.F(3, 0)) + c.V.row(c.F(3, 1)) + c.V.row(c.F(3, 2))) / 3.0));
  EXPECT_NEAR(signed_volume(r.cage), signed_volume(c), 1e-12);
  EXPECT_EQ(r.cage.F.rows(), c.F.rows() + 2);
}

TEST(CageEdit, CollapseEdgeRemovesTheSecondVertexAndRenumbers) {
  const Mesh& c = cage();
  const int i = c.F(0, 0), j = c.F(0, 1);
  const EditResult r = collapse_edge(c, i, j);
  expect_valid(r, c);
  EXPECT_EQ(r.cage.V.rows(), c.V.rows() - 1);
  EXPECT_EQ(r.map.new_of_old[size_t(j)], -1);
  EXPECT_TRUE(r.cage.V.row(r.map.new_of_old[size_t(i)]) == c.V.row(i));  // i keeps its place
  for (int v = 0; v < c.V.rows(); ++v)
    if (v != j) EXPECT_EQ(r.map.new_of_old[size_t(v)], v < j ? v : v - 1);
}

TEST(CageEdit, SplitThenDeleteTheNewVertexGivesTheCageBack) {
  const Mesh& c = cage();
  const EditResult split = split_edge(c, c.F(5, 0), c.F(5, 1));
  const EditResult r = delete_vertex(split.cage, int(c.V.rows()));
  expect_valid(r, split.cage);
  EXPECT_EQ(r.cage.V.rows(), c.V.rows());
  EXPECT_TRUE(r.cage.V == c.V);
  EXPECT_NEAR(signed_volume(r.cage), signed_volume(c), 1e-12);
}

TEST(CageEdit, DeleteVertexFillsItsHole) {
  const Mesh& c = cage();
  const EditResult r = delete_vertex(c, 7);
  expect_valid(r, c);
  EXPECT_EQ(r.cage.V.rows(), c.V.rows() - 1);
  EXPECT_LT(signed_volume(r.cage), signed_volume(c));  // a convex cage loses a corner
}

TEST(CageEdit, FlipEdgeReplacesTheDiagonal) {
  const Mesh& c = cage();
  const int i = c.F(2, 0), j = c.F(2, 1);
  const EditResult r = flip_edge(c, i, j);
  expect_valid(r, c);
  EXPECT_THROW(edge_faces(r.cage, i, j), EditRefused);
  const EditResult back = flip_edge(r.cage, r.cage.F(2, 0), r.cage.F(2, 2));  // the new diagonal (a, b)
  EXPECT_NO_THROW(edge_faces(back.cage, i, j));
}

TEST(CageEdit, MoveKeepsTopologyAndTheChecksSeeAVertexInsideTheModel) {
  const Mesh& c = cage();
  const EditResult out = move_vertex(c, 4, 1.1 * c.V.row(4).transpose());
  expect_valid(out, c, true);
  const EditResult in = move_vertex(c, 4, Vec3::Zero());  // into the ball
  const CageChecks checks = check_cage(in.cage, model());
  EXPECT_FALSE(checks.all_pass());
  EXPECT_TRUE(checks.surfaces_intersect);
}

TEST(CageEdit, RefusalsSayWhyAndChangeNothing) {
  const Mesh c = cage();
  const Mesh copy = c;
  expect_refused([&] { return split_edge(c, 0, 999); }, "vertex 999 does not exist", true);
  expect_refused([&] { return move_vertex(c, 1, Vec3(NAN, 0, 0)); }, "NaN", true);
  expect_refused([&] { return subdivide_face(c, 0, 1, 999); }, "does not exist", true);
  // A flip onto an edge that exists: after subdividing a face, the centroid's spoke flips onto the
  // face's own edge.
  const EditResult sub = subdivide_face(c, c.F(0, 0), c.F(0, 1), c.F(0, 2));
  const int centre = int(c.V.rows());
  expect_refused([&] { return flip_edge(sub.cage, c.F(0, 0), centre); }, "it is an edge already", false);
  // A collapse that makes a non-manifold edge: an edge of the subdivided face (both corners are
  // joined to the face's third corner and to the centroid).
  expect_refused([&] { return collapse_edge(sub.cage, c.F(0, 0), c.F(0, 1)); }, "non-manifold", false);
  // A tetrahedron cannot lose a vertex.
  Mesh tet;
  tet.V.resize(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.F.resize(4, 3);
  tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  expect_refused([&] { return collapse_edge(tet, 0, 1); }, "fewer than four", false);
  expect_refused([&] { return delete_vertex(tet, 0); }, "fewer than four", false);
  // An open mesh is not a cage to edit.
  Mesh open = c;
  open.F.conservativeResize(open.F.rows() - 1, 3);
  expect_refused([&] { return split_edge(open, open.F(0, 0), open.F(0, 1)); }, "not a closed", false);
  EXPECT_TRUE(c.V == copy.V && c.F == copy.F);
}

TEST(CageEdit, VertexMapCarriesAnyPoseTheSameWay) {
  // A posed cage (an affine map of the rest cage) gets its new vertices where the same map puts
  // the rest cage's: blends commute with affine maps. Split, then subdivide a face of the new vertex.
  const Mesh& c = cage();
  const Mat3 a = test::rotation(0.3, -0.2, 0.5) * 1.7;
  const Vec3 t(0.4, -1.0, 2.0);
  const EditResult split = split_edge(c, c.F(0, 0), c.F(0, 1));
  const EditResult sub = subdivide_face(split.cage, split.cage.F(0, 0), split.cage.F(0, 1), split.cage.F(0, 2));
  const Points posed = test::transformed(c, a, t).V;
  const Points posed_after = apply_vertex_map(apply_vertex_map(posed, split.map), sub.map);
  const Points expected = test::transformed(sub.cage, a, t).V;
  ASSERT_EQ(posed_after.rows(), c.V.rows() + 2);
  EXPECT_LT((posed_after - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(apply_vertex_map(posed, sub.map), Error);  // a pose of another cage
  // Composed maps carry a pose as the steps do, also through a removal of a kept and of a new vertex.
  const EditResult del = delete_vertex(sub.cage, 3);
  const EditResult del_new = delete_vertex(del.cage, int(del.cage.V.rows()) - 2);  // the split's vertex
  const VertexMap all = compose(compose(compose(split.map, sub.map), del.map), del_new.map);
  const Points stepwise = apply_vertex_map(apply_vertex_map(posed_after, del.map), del_new.map);
  EXPECT_TRUE(apply_vertex_map(posed, all) == stepwise);
  EXPECT_EQ(all.new_count(), int(c.V.rows()));
}

TEST(EditScript, MirroredOpsEditThePartnerToo) {
  // The icosphere is symmetric across x = 0: every vertex has a partner.
  const Mesh& c = cage();
  const MirrorPlane plane = axis_mirror_plane(model().V, 0);
  const std::vector<int> partner = mirror_partners(c.V, plane, 1e-9);
  for (int v = 0; v < c.V.rows(); ++v) ASSERT_GE(partner[size_t(v)], 0) << v;
  int v = 0;
  while (std::abs(c.V(v, 0)) < 1e-6) ++v;  // off the plane
  EditOp move;
  move.kind = EditOp::Kind::Move;
  move.v[0] = v;
  move.to = 1.2 * c.V.row(v).transpose();
  bool mirrored = false;
  const EditResult r = apply_edit_op(c, move, plane, 1e-9, &mirrored);
  EXPECT_TRUE(mirrored);
  const Vec3 image = plane.reflect(move.to);
  EXPECT_LT((r.cage.V.row(partner[size_t(v)]).transpose() - image).norm(), 1e-12);
  // A split: two new vertices, mirror images of each other, and the cage stays symmetric.
  int i = -1, j = -1;
  for (Eigen::Index f = 0; f < c.F.rows() && i < 0; ++f)
    if (c.V(c.F(f, 0), 0) > 1e-6 && c.V(c.F(f, 1), 0) > 1e-6) i = c.F(f, 0), j = c.F(f, 1);
  ASSERT_GE(i, 0);
  EditOp split;
  split.kind = EditOp::Kind::SplitEdge;
  split.v = {i, j, -1};
  const EditResult s = apply_edit_op(c, split, plane, 1e-9, &mirrored);
  EXPECT_TRUE(mirrored);
  ASSERT_EQ(s.cage.V.rows(), c.V.rows() + 2);
  const std::vector<int> after = mirror_partners(s.cage.V, plane, 1e-9);
  EXPECT_EQ(after[size_t(c.V.rows())], int(c.V.rows()) + 1);
  EXPECT_TRUE(apply_vertex_map(c.V, s.map).isApprox(s.cage.V));
  EXPECT_TRUE(check_cage(s.cage, model()).all_pass());
}

TEST(EditScript, OpsFileErrorsNameThePosition) {
  const std::string good = R"([{"op": "split_edge", "edge": [0, 1]}, {"op": "move", "vertex": 2, "to": [0, 0, 3]}])";
  const std::vector<EditOp> ops = parse_edit_ops(good, "ops.json");
  ASSERT_EQ(ops.size(), 2u);
  EXPECT_EQ(ops[1].to.z(), 3.0);
  auto says = [](const std::string& text, const std::string& what) {
    try {
      parse_edit_ops(text, "ops.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  says("[{\"op\": \"move\", \"vertex\": 0, \"to\": [0, 0, 0]}, {\"op\": \"twist\"}]", "op 2: unknown op 'twist'");
  says("[{\"op\": \"split_edge\", \"edge\": [1]}]", "op 1: \"edge\" is a list of 2");
  says("[{\"op\": \"move\", \"vertex\": 0}]", "move needs \"to\"");
  says("[{\"op\": \"delete_vertex\", \"vertex\": -3}]", "does not exist");
  says("{\"op\": \"move\"}", "JSON array");
  says("[{", "not JSON");
}

// A topology edit of a posed cage keeps the pose (issue 24, 3): the rest and posed cages both get
// the new vertex through the map, the model is bound to the new rest cage, and the deformed
// model does not move (the posed surface and its linear interpolant are unchanged), with mean
// value and with Green coordinates.
TEST(PosedEdit, SplittingAnEdgeOfAPosedCageKeepsTheDeformedModel) {
  const Mesh model = load_mesh(test::cgal_model("cow.off"));
  const Mesh rest = generate_cage(model, GenerateOptions{}).cage;
  // A pose: the vertices on the +x side turned 20 degrees about z and lifted.
  Points posed = rest.V;
  const Mat3 turn = test::rotation(0, 0, 0.35);
  for (Eigen::Index v = 0; v < posed.rows(); ++v)
    if (posed(v, 0) > 0.0) posed.row(v) = (turn * rest.V.row(v).transpose() + Vec3(0, 0.05, 0)).transpose();
  const double diag = bounding_diagonal(model.V);
  for (const Coordinates kind : {Coordinates::MeanValue, Coordinates::Green}) {
    BindOptions o;
    o.coordinates = kind;
    const Points before = CageDeformer(rest, model.V, o).deform(posed);
    // Edges in the moved part, the still part, and between (found by where their faces lie: the
    // cage's face count follows the auto size).
    std::vector<int> faces;
    for (int side : {3, 0, 1}) {  // corners on the +x side: all three, none, some
      for (Eigen::Index f = 0; f < rest.F.rows(); ++f) {
        int moved = 0;
        for (int k = 0; k < 3; ++k) moved += posed(rest.F(f, k), 0) != rest.V(rest.F(f, k), 0);
        if (side == 1 ? moved == 1 || moved == 2 : moved == side) {
          faces.push_back(int(f));
          break;
        }
      }
    }
    ASSERT_EQ(faces.size(), 3u);
    for (int f : faces) {
      const EditResult split = split_edge(rest, rest.F(f, 0), rest.F(f, 1));
      const Points posed_after = apply_vertex_map(posed, split.map);
      const Points after = CageDeformer(split.cage, model.V, o).deform(posed_after);
      EXPECT_LT((after - before).rowwise().norm().maxCoeff(), 1e-6 * diag) << coordinates_name(kind) << " face " << f;
    }
  }
}

// The live checks agree with check_cage and name the faces: a vertex pushed into the ball makes
// the faces around it meet the model (and leaves ball vertices outside); one pulled through the
// opposite side turns faces over and makes the cage meet itself.
TEST(CageValidity, AgreesWithTheChecksAndNamesTheFaces) {
  const Mesh& c = cage();
  const ModelClearance clearance(model());
  const CageValidity ok = check_cage_validity(c, model(), clearance, &c.V);
  EXPECT_TRUE(ok.valid()) << ok.summary();
  EXPECT_EQ(ok.summary(), "valid");
  std::vector<int> around;  // the faces of vertex 0
  for (Eigen::Index f = 0; f < c.F.rows(); ++f)
    if ((c.F.row(f).array() == 0).any()) around.push_back(int(f));
  const Mesh in = move_vertex(c, 0, Vec3(0.1 * c.V.row(0).transpose())).cage;  // into the ball
  const CageValidity bad = check_cage_validity(in, model(), clearance, &c.V);
  const CageChecks truth = check_cage(in, model());
  EXPECT_EQ(bad.checks.all_pass(), truth.all_pass());
  EXPECT_EQ(bad.checks.surfaces_intersect, truth.surfaces_intersect);
  EXPECT_EQ(bad.checks.vertices_outside, truth.vertices_outside);
  EXPECT_GT(bad.checks.vertices_outside, 0);
  EXPECT_EQ(bad.faces_meeting_model, around);
  EXPECT_NE(bad.summary().find("faces meet the model"), std::string::npos) << bad.summary();
  const Mesh through = move_vertex(c, 0, Vec3(-3.0 * c.V.row(0).transpose())).cage;  // out the other side
  const CageValidity folded = check_cage_validity(through, model(), clearance, &c.V);
  EXPECT_FALSE(folded.valid());
  EXPECT_FALSE(folded.faces_turned.empty());
  EXPECT_EQ(folded.checks.self_intersecting, check_cage(through, model()).self_intersecting);
  for (int f : folded.faces_turned) EXPECT_TRUE(std::count(around.begin(), around.end(), f)) << f;
}

// Snapping puts each point at the clearance outside the model's surface, nearest where it was:
// on a ball, radially, at radius + clearance (up to the polygon's flatness), whichever side it
// came from.
TEST(SnapToModel, PointsLandAtTheClearanceOutsideTheSurface) {
  const Mesh ball = test::sphere({1, 2, 3}, 1.0, 4);
  Points p(3, 3);
  p << 4, 2, 3, 1, 2.2, 3, 1, 2, 0.5;  // outside, inside, outside
  const Points snapped = snap_to_model(ball, p, 0.05);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const Vec3 c(1, 2, 3), from = p.row(i).transpose() - c, to = snapped.row(i).transpose() - c;
    EXPECT_NEAR(to.norm(), 1.05, 2e-3) << i;
    EXPECT_GT(from.normalized().dot(to.normalized()), 0.999) << i;
  }
  EXPECT_THROW(snap_to_model(Mesh{ball.V, {}}, p, 0.05), Error);
  EXPECT_THROW(snap_to_model(ball, p, -1.0), Error);
}

TEST(SoftSelection, WeightsFallFromTheSelectionToZeroAtTheRadius) {
  Points p(6, 3);
  p << 0, 0, 0, 0.25, 0, 0, 0.5, 0, 0, 0.75, 0, 0, 1.0, 0, 0, 3.0, 0, 0;
  const std::vector<char> sel{1, 0, 0, 0, 0, 0};
  for (const Falloff f : {Falloff::Smooth, Falloff::Linear, Falloff::Sharp}) {
    const std::vector<double> w = soft_selection_weights(p, sel, 1.0, f);
    EXPECT_EQ(w[0], 1.0);
    for (int i = 1; i < 4; ++i) EXPECT_LT(w[size_t(i + 1)], w[size_t(i)]) << int(f);  // falls with distance
    EXPECT_EQ(w[4], 0.0);  // at the radius
    EXPECT_EQ(w[5], 0.0);  // beyond
  }
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::Linear, 0.25), 0.75);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::Sharp, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(falloff_weight(Falloff::Smooth, 0.5), 0.5);  // symmetric about the middle
  EXPECT_NEAR(falloff_weight(Falloff::Smooth, 1e-4), 1.0, 1e-7);  // flat at the selection
  EXPECT_EQ(soft_selection_weights(p, sel, 0.0, Falloff::Smooth)[1], 0.0);  // no radius: the selection alone
}
