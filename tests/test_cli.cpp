// cagekit-cli end to end: exit codes, reports, and no output file on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/deform/green_coordinates.hpp"
#include "core/mesh/mesh_io.hpp"
#include "test_shapes.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("cagekit-cli-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

int run(const std::string& args, std::string* err = nullptr) {
  const std::string errfile = (scratch() / "stderr.txt").string();
  const int status = std::system((std::string(CAGEKIT_CLI) + " " + args + " >/dev/null 2>" + errfile).c_str());
  if (err) {
    std::ifstream in(errfile);
    std::stringstream s;
    s << in.rdbuf();
    *err = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string cow = cagekit::test::cgal_model("cow.off");

}  // namespace

TEST(Cli, GenerateWritesCageAndReportAndEvaluateAgrees) {
  const fs::path cage = scratch() / "cow-cage.obj", report = scratch() / "cow.json";
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string() + " --report " + report.string()), 0);
  ASSERT_TRUE(fs::exists(cage));
  const std::string json = slurp(report);
  for (const char* key : {"\"model\"", "\"voxel_size\"", "\"grid\"", "\"voxels\"", "\"inner_groups\"",
                          "\"broad_parts\"", "\"narrow_parts\"", "\"obbs\"", "\"union_path\"", "\"auto\"", "\"finalists\"",
                          "\"timings_ms\"", "\"cage\"", "\"volume_ratio\"", "\"S\"", "\"E_c\"", "\"checks\"",
                          "\"encloses\": true", "\"vertices_outside\": 0"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(run("evaluate " + cow + " " + cage.string()), 0);
  // Which rule chose the size (issue 27): cow converges by the paper's rule at the defaults; a
  // range no f reaches leaves it to the fallback.
  EXPECT_NE(json.find("\"rule\": \"paper\""), std::string::npos) << json.substr(0, 2000);
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string() + " --report " + report.string() + " --mu0 100 --mu1 200"), 0);
  EXPECT_NE(slurp(report).find("\"rule\": \"least volume\""), std::string::npos);
}

TEST(Cli, CageThatDoesNotEncloseExitsThree) {
  const fs::path small = scratch() / "small.off";
  std::ofstream(small) << "OFF\n4 4 0\n0 0 0\n0.01 0 0\n0 0.01 0\n0 0 0.01\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_EQ(run("evaluate " + cow + " " + small.string()), 3);
}

TEST(Cli, BadInputGivesMessageAndNoOutput) {
  const fs::path out = scratch() / "never.obj";
  std::string err;
  EXPECT_EQ(run("generate /nonexistent.off -o " + out.string(), &err), 1);
  EXPECT_NE(err.find("no such file"), std::string::npos) << err;
  // Every bad option value is a bad command line (2), mu's as well as the sizes'.
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size -1", &err), 2);
  EXPECT_NE(err.find("--voxel-size needs a positive"), std::string::npos) << err;
  // 0 is not "automatic" when given.
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size 0", &err), 2);
  EXPECT_NE(err.find("positive"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size inf", &err), 2);
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --resolution 0", &err), 2);
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --mu0 0.9 --mu1 0.5", &err), 2);
  EXPECT_NE(err.find("0 < mu0 <= mu1"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --mu0 -1", &err), 2);
  // A report that cannot be written is refused before the cage is written.
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size 0.1 --report /nonexistent-dir/r.json", &err), 1);
  EXPECT_NE(err.find("cannot write '/nonexistent-dir/r.json'"), std::string::npos) << err;
  // A grid over the cap: the model rules the value out (1), and the advice names the option given.
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size 0.00001", &err), 1);
  EXPECT_NE(err.find("cap"), std::string::npos) << err;
  EXPECT_NE(err.find("give a larger --voxel-size"), std::string::npos) << err;
  EXPECT_EQ(err.find("resolution"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --resolution 100000", &err), 1);
  EXPECT_NE(err.find("give a lower --resolution"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o /nonexistent-dir/cage.obj --voxel-size 0.1", &err), 1);
  EXPECT_NE(err.find("cannot write"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --union magic", &err), 2);
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --max-vertices 3", &err), 2);
  EXPECT_NE(err.find("at least 4"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --delta nan", &err), 2);
  // A folder as the cage or the report: refused before the work (it failed after it, with
  // "cannot write '.': Success", and left the cage behind).
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --report " + scratch().string(), &err), 1);
  EXPECT_NE(err.find("it is a folder"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + scratch().string(), &err), 1);
  EXPECT_EQ(run("frobnicate", &err), 2);
  EXPECT_FALSE(fs::exists(out));
  // Help on a command is not an error.
  EXPECT_EQ(run("generate --help", &err), 0);
}

TEST(Cli, DeformMovesTheModelWithTheCageAndKeepsItsFaces) {
  const fs::path cage = scratch() / "cow-cage.off", moved = scratch() / "cow-cage-moved.off",
                 out = scratch() / "cow-deformed.off", report = scratch() / "deform.json";
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  // The deformed cage: the cage translated by (1, 2, 3), written by the library itself.
  cagekit::Mesh c = cagekit::load_mesh(cage.string());
  c.V.rowwise() += Eigen::RowVector3d(1, 2, 3);
  cagekit::save_mesh(c, moved.string());
  ASSERT_EQ(run("deform " + cow + " " + cage.string() + " " + moved.string() + " -o " + out.string() +
                " --report " + report.string()), 0);
  const cagekit::Mesh model = cagekit::load_mesh(cow), deformed = cagekit::load_mesh(out.string());
  ASSERT_EQ(deformed.V.rows(), model.V.rows());
  EXPECT_EQ(deformed.F, model.F);
  EXPECT_LT((deformed.V.rowwise() - Eigen::RowVector3d(1, 2, 3) - model.V).cwiseAbs().maxCoeff(), 1e-4);
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"bind\""), std::string::npos);
  EXPECT_NE(json.find("\"deform\""), std::string::npos);
  EXPECT_NE(json.find("\"coordinates\": \"mvc\""), std::string::npos);  // the default
}

// --coordinates green: the output agrees with the plain double evaluation of Green coordinates
// (the paper's formulas, green_coordinates.hpp) under a stretch of the cage, and says which.
TEST(Cli, DeformWithGreenCoordinatesAgreesWithTheReference) {
  const fs::path cage = scratch() / "cow-cage-green.off", moved = scratch() / "cow-cage-green-moved.off",
                 out = scratch() / "cow-green.off", report = scratch() / "green.json";
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  const cagekit::Mesh c = cagekit::load_mesh(cage.string());
  cagekit::Mesh m = c;
  m.V.col(0) *= 1.5;  // stretched along x
  m.V.row(5) += Eigen::RowVector3d(0.02, 0.05, -0.03);
  cagekit::save_mesh(m, moved.string());
  std::string err;
  ASSERT_EQ(run("deform " + cow + " " + cage.string() + " " + moved.string() + " -o " + out.string() +
                " --coordinates green --report " + report.string(), &err), 0) << err;
  const cagekit::Mesh model = cagekit::load_mesh(cow), deformed = cagekit::load_mesh(out.string());
  const cagekit::Points terms = cagekit::green_face_terms(c, m.V);
  const double diag = cagekit::bounding_diagonal(model.V);
  double worst = 0.0;
  for (Eigen::Index p = 0; p < model.V.rows(); p += 97) {
    const cagekit::GreenCoordinates g = cagekit::green_coordinates(c, cagekit::vertex(model, int(p)));
    const cagekit::Vec3 expect = m.V.transpose() * g.phi + terms.transpose() * g.psi;
    worst = std::max(worst, (deformed.V.row(p).transpose() - expect).norm());
  }
  EXPECT_LT(worst, 1e-5 * diag);
  EXPECT_NE(slurp(report).find("\"coordinates\": \"green\""), std::string::npos);
  EXPECT_EQ(run("deform " + cow + " " + cage.string() + " " + moved.string() + " -o " + out.string() +
                " --coordinates harmonic", &err), 2);
  EXPECT_NE(err.find("mvc or green"), std::string::npos) << err;
}

// animate (issue 17): keys from deformed cages to a .glb and to OBJ frames; bad input refused
// before any work, with nothing written.
TEST(Cli, AnimateWritesGlbAndFramesAndRefusesBadKeys) {
  const fs::path cage = scratch() / "anim-cage.off", moved = scratch() / "anim-moved.off",
                 glb = scratch() / "anim.glb", frames = scratch() / "anim-frames", report = scratch() / "anim.json";
  fs::remove_all(frames);
  fs::remove(glb);
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  cagekit::Mesh c = cagekit::load_mesh(cage.string());
  c.V.row(2) += Eigen::RowVector3d(0.05, 0.05, 0.0);
  cagekit::save_mesh(c, moved.string());
  const std::string keys = " --key 0 " + cage.string() + " --key 1 " + moved.string();
  std::string err;
  ASSERT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o " + glb.string() + " --report " + report.string(),
                &err), 0) << err;
  EXPECT_GT(fs::file_size(glb), 1000u);
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"exact\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"morph_targets\": 2"), std::string::npos) << json;
  ASSERT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o " + frames.string() + "/ --fps 5", &err), 0) << err;
  EXPECT_TRUE(fs::exists(frames / "frame_0005.obj"));  // 0 to 1 s at 5 fps: 6 frames
  EXPECT_FALSE(fs::exists(frames / "frame_0006.obj"));
  const fs::path never = scratch() / "never.glb";
  fs::remove(never);
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + " --key 1 " + cage.string() + " --key 0.5 " + moved.string() +
                " -o " + never.string(), &err), 2);
  EXPECT_NE(err.find("strictly increase"), std::string::npos) << err;
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + " --key 0 " + cage.string() + " --key 1 " + cow + " -o " +
                never.string(), &err), 1);
  EXPECT_NE(err.find("does not match the cage"), std::string::npos) << err;
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o " + never.string() + " --fps 0", &err), 2);
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o /nonexistent-dir/a.glb", &err), 1);
  EXPECT_FALSE(fs::exists(never));
}

// Issue 29: an output folder that holds inputs or earlier frames is refused (nothing changes in
// it), and so is a frame count no export can take, before any binding.
TEST(Cli, AnimateRefusesAFolderWithFramesAndAHugeFrameCount) {
  const fs::path cage = scratch() / "anim2-cage.off", pf = scratch() / "anim2-pf";
  fs::remove_all(pf);
  fs::create_directories(pf);
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  cagekit::Mesh c = cagekit::load_mesh(cage.string());
  cagekit::save_mesh(c, (pf / "cage_0000.obj").string());
  c.V.row(2) += Eigen::RowVector3d(0.05, 0.05, 0.0);
  const fs::path pose = pf / "frame_0001.obj";
  cagekit::save_mesh(c, pose.string());
  const std::string pose_before = slurp(pose), rest_before = slurp(pf / "cage_0000.obj");
  std::string err;
  // The bug: the pose and the rest cage, inputs in the output folder, were overwritten by frames.
  EXPECT_EQ(run("animate " + cow + " " + (pf / "cage_0000.obj").string() + " --key 1 " + pose.string() + " -o " +
                pf.string() + "/ --cage-frames", &err), 1);
  EXPECT_NE(err.find("already holds frames"), std::string::npos) << err;
  EXPECT_EQ(slurp(pose), pose_before);
  EXPECT_EQ(slurp(pf / "cage_0000.obj"), rest_before);
  EXPECT_EQ(std::distance(fs::directory_iterator(pf), fs::directory_iterator()), 2);
  // 1e9 s at 24 fps: 2.4e10 frames. Refused at once, whatever the output.
  const fs::path out = scratch() / "anim2-out", glb = scratch() / "anim2.glb";
  fs::remove_all(out);
  fs::remove(glb);
  const std::string keys = " --key 0 " + cage.string() + " --key 1e9 " + pose.string();
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o " + out.string() + "/", &err), 1);
  EXPECT_NE(err.find("frames, more than the 100000"), std::string::npos) << err;
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " --interpolation smooth -o " + glb.string(), &err), 1);
  EXPECT_NE(err.find("frames"), std::string::npos) << err;
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " --coordinates green -o " + glb.string(), &err), 1);
  EXPECT_FALSE(fs::exists(glb));
  EXPECT_FALSE(fs::exists(out / "frame_0000.obj"));
  // Linear mean value coordinates need one target per key only: the long span is fine there.
  EXPECT_EQ(run("animate " + cow + " " + cage.string() + keys + " -o " + glb.string(), &err), 0) << err;
}

// edit (issue 24): each op on a roomy cage around the cow (an icosphere) is written and passes
// `evaluate`; each refusal exits as documented with nothing written.
TEST(Cli, EditAppliesEachOpAndRefusesWhatBreaksAGuarantee) {
  const cagekit::Mesh model = cagekit::load_mesh(cow);
  const Eigen::RowVector3d centre = 0.5 * (model.V.colwise().minCoeff() + model.V.colwise().maxCoeff());
  const double reach = (model.V.rowwise() - centre).rowwise().norm().maxCoeff();
  const cagekit::Mesh ball = cagekit::test::sphere(centre.transpose(), 1.3 * reach, 1);
  const fs::path cage = scratch() / "edit-cage.off", ops = scratch() / "ops.json", out = scratch() / "edited.off",
                 report = scratch() / "edit.json";
  cagekit::save_mesh(ball, cage.string());
  const int a = ball.F(0, 0), b = ball.F(0, 1), c = ball.F(0, 2), n = int(ball.V.rows());
  auto edit = [&](const std::string& json, std::string* err, const std::string& extra = "") {
    std::ofstream(ops) << json;
    fs::remove(out);
    return run("edit " + cow + " " + cage.string() + " -o " + out.string() + " --ops " + ops.string() + extra, err);
  };
  auto num = [](int v) { return std::to_string(v); };
  auto pt = [](const Eigen::RowVector3d& p) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
    return s.str();
  };
  std::string err;
  const std::vector<std::pair<std::string, int>> good = {  // an op and the vertex count it gives
      {"{\"op\": \"move\", \"vertex\": 3, \"to\": " + pt(centre + 1.1 * (ball.V.row(3) - centre)) + "}", n},
      {"{\"op\": \"split_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}", n + 1},
      {"{\"op\": \"subdivide_face\", \"face\": [" + num(a) + ", " + num(b) + ", " + num(c) + "]}", n + 1},
      {"{\"op\": \"collapse_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}", n - 1},
      {"{\"op\": \"delete_vertex\", \"vertex\": 5}", n - 1},
      {"{\"op\": \"flip_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}", n},
  };
  for (const auto& [op, vertices] : good) {
    ASSERT_EQ(edit("[" + op + "]", &err, " --report " + report.string()), 0) << op << "\n" << err;
    EXPECT_EQ(cagekit::load_mesh(out.string()).V.rows(), vertices) << op;
    EXPECT_EQ(run("evaluate " + cow + " " + out.string(), &err), 0) << op << "\n" << err;
    EXPECT_NE(slurp(report).find("\"all_pass\": true"), std::string::npos) << slurp(report);
  }
  // Ops in sequence use the numbers of the cage as it is then: the split's new vertex is n.
  EXPECT_EQ(edit("[{\"op\": \"split_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}, {\"op\": \"move\", \"vertex\": " +
                     num(n) + ", \"to\": " + pt(centre + 1.05 * (0.5 * (ball.V.row(a) + ball.V.row(b)) - centre)) + "}]",
                 &err), 0) << err;
  // Mirrored: a move of a vertex off the plane x = centre moves its partner too.
  int v = 0;
  while (std::abs(ball.V(v, 0) - centre.x()) < 1e-3 * reach) ++v;
  ASSERT_EQ(edit("[{\"op\": \"move\", \"vertex\": " + num(v) + ", \"to\": " + pt(centre + 1.1 * (ball.V.row(v) - centre)) +
                     "}]", &err, " --mirror x --report " + report.string()), 0) << err;
  EXPECT_NE(slurp(report).find("\"mirrored_ops\": 1"), std::string::npos) << slurp(report);
  const cagekit::Mesh mirrored = cagekit::load_mesh(out.string());
  EXPECT_EQ(((mirrored.V - ball.V).rowwise().norm().array() > 1e-9).count(), 2);  // the vertex and its partner

  // Refusals: a guarantee broken (exit 3, the op named), nothing written.
  EXPECT_EQ(edit("[{\"op\": \"split_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}, {\"op\": \"move\", \"vertex\": 7, "
                 "\"to\": " + pt(centre) + "}]", &err), 3);
  EXPECT_NE(err.find("op 2 (move) broke a guarantee: "), std::string::npos) << err;
  EXPECT_NE(err.find(" model vertices outside"), std::string::npos) << err;  // with its count
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(edit("[{\"op\": \"subdivide_face\", \"face\": [" + num(a) + ", " + num(b) + ", " + num(c) +
                 "]}, {\"op\": \"collapse_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}]", &err), 3);
  EXPECT_NE(err.find("op 2 (collapse_edge) refused"), std::string::npos) << err;
  EXPECT_NE(err.find("non-manifold"), std::string::npos) << err;
  EXPECT_EQ(edit("[{\"op\": \"subdivide_face\", \"face\": [" + num(a) + ", " + num(b) + ", " + num(c) +
                 "]}, {\"op\": \"collapse_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}]", &err,
                 " --report " + report.string()), 3);
  EXPECT_NE(slurp(report).find("\"refused\": true"), std::string::npos) << slurp(report);  // a report on a refusal too
  EXPECT_NE(slurp(report).find("\"broken_by_op\": 2"), std::string::npos) << slurp(report);
  EXPECT_EQ(edit("[{\"op\": \"subdivide_face\", \"face\": [" + num(a) + ", " + num(b) + ", " + num(c) +
                 "]}, {\"op\": \"flip_edge\", \"edge\": [" + num(a) + ", " + num(n) + "]}]", &err), 3);
  EXPECT_NE(err.find("it is an edge already"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // A bad ops file: exit 1 with the op's position.
  EXPECT_EQ(edit("[{\"op\": \"split_edge\", \"edge\": [" + num(a) + ", " + num(b) + "]}, {\"op\": \"twist\"}]", &err), 1);
  EXPECT_NE(err.find("op 2: unknown op 'twist'"), std::string::npos) << err;
  EXPECT_EQ(edit("[{\"op\": \"delete_vertex\", \"vertex\": 5000}]", &err), 1);
  EXPECT_NE(err.find("op 1 (delete_vertex): vertex 5000 does not exist"), std::string::npos) << err;
  std::set<int> around_a{a};  // a and its neighbours
  for (Eigen::Index f = 0; f < ball.F.rows(); ++f)
    if ((ball.F.row(f).array() == a).any()) around_a.insert(ball.F.row(f).data(), ball.F.row(f).data() + 3);
  int far = 0;
  while (around_a.count(far)) ++far;
  EXPECT_EQ(edit("[{\"op\": \"flip_edge\", \"edge\": [" + num(a) + ", " + num(far) + "]}]", &err), 1);
  EXPECT_NE(err.find("is not an edge"), std::string::npos) << err;
  EXPECT_EQ(edit("[{\"op\": \"delete_vertex\", \"vertex\": 1, \"extra\": 1}]", &err), 1);
  EXPECT_NE(err.find("not \"extra\""), std::string::npos) << err;
  EXPECT_EQ(edit("[]", &err, " --mirror w"), 2);
  EXPECT_FALSE(fs::exists(out));
}

// Issue 29's command-line findings: each refused with a clear message, nothing written.
TEST(Cli, OptionValuesAndOutputsThatWereMisread) {
  const fs::path out = scratch() / "misread.obj", folder = scratch() / "a-folder";
  fs::remove(out);
  fs::create_directories(folder);
  std::string err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " -o " + (scratch() / "b.obj").string(), &err), 2);
  EXPECT_NE(err.find("-o is given twice"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --mu1 inf", &err), 2);
  EXPECT_NE(err.find("--mu1 needs a decimal number, got 'inf'"), std::string::npos) << err;
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size 0x10", &err), 2);  // was 16
  EXPECT_EQ(run("generate " + cow + " -o " + folder.string(), &err), 1);
  EXPECT_NE(err.find("it is a folder"), std::string::npos) << err;  // was "unsupported format"
  // A voxel larger than the model made a cage near 1e300 that evaluate could not read back.
  EXPECT_EQ(run("generate " + cow + " -o " + out.string() + " --voxel-size 1e300", &err), 1);
  EXPECT_NE(err.find("larger than the model"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // One face turned over in a pose: said so (it was "its faces use other vertex numbers").
  const fs::path cage = scratch() / "misread-cage.off", turned = scratch() / "misread-turned.off";
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  cagekit::Mesh c = cagekit::load_mesh(cage.string());
  std::swap(c.F(5, 1), c.F(5, 2));
  cagekit::save_mesh(c, turned.string());
  EXPECT_EQ(run("deform " + cow + " " + cage.string() + " " + turned.string() + " -o " + out.string(), &err), 1);
  EXPECT_NE(err.find("face 5 has the cage's corners in another order"), std::string::npos) << err;
  // --help gives each option's meaning and default.
  const fs::path help = scratch() / "help.txt";
  ASSERT_EQ(std::system((std::string(CAGEKIT_CLI) + " --help > " + help.string()).c_str()), 0);
  const std::string text = slurp(help);
  for (const char* option : {"--voxel-size S", "default 0.8 and 1.2", "--max-vertices N", "--coordinates mvc|green",
                             "--fps N", "default 24", "--mirror-tolerance F", "--ops OPS.json"})
    EXPECT_NE(text.find(option), std::string::npos) << option;
}

TEST(Cli, DeformRefusesACageWithOtherVerticesOrFaces) {
  const fs::path cage = scratch() / "cow-cage2.off", other = scratch() / "other.off", out = scratch() / "never2.off";
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string()), 0);
  std::ofstream(other) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  std::string err;
  EXPECT_EQ(run("deform " + cow + " " + cage.string() + " " + other.string() + " -o " + out.string(), &err), 1);
  EXPECT_NE(err.find("does not match"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("deform " + cow + " " + cage.string(), &err), 2);
}

TEST(Cli, VertexBudgetIsReportedAndAMissedOneWarns) {
  const fs::path cage = scratch() / "cow-budget.obj", report = scratch() / "cow-budget.json";
  std::string err;
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string() + " --resolution 32 --max-vertices 65 --report " + report.string(), &err), 0);
  EXPECT_NE(slurp(report).find("\"vertex_budget\": {\"max\": 65, \"met\": true}"), std::string::npos) << slurp(report);
  EXPECT_LE(cagekit::load_mesh(cage.string()).V.rows(), 65);
  ASSERT_EQ(run("generate " + cow + " -o " + cage.string() + " --resolution 32 --max-vertices 4", &err), 0);
  EXPECT_NE(err.find("over the budget of 4"), std::string::npos) << err;
}

TEST(Cli, OutputsNeverReplaceTheInputsOrEachOther) {
  const fs::path model = scratch() / "model-copy.off", cage = scratch() / "same.obj";
  fs::copy_file(cow, model, fs::copy_options::overwrite_existing);
  const std::string before = slurp(model);
  std::string err;
  EXPECT_EQ(run("generate " + model.string() + " -o " + model.string(), &err), 1);
  EXPECT_NE(err.find("it is the input mesh"), std::string::npos) << err;
  EXPECT_EQ(slurp(model), before);
  EXPECT_EQ(run("generate " + model.string() + " -o " + cage.string() + " --report " + cage.string(), &err), 1);
  EXPECT_FALSE(fs::exists(cage));
  EXPECT_EQ(run("deform " + model.string() + " " + cow + " " + cow + " -o " + model.string(), &err), 1);
  EXPECT_EQ(slurp(model), before);
  EXPECT_EQ(run("evaluate " + model.string() + " " + cow + " --report " + model.string(), &err), 1);
  EXPECT_EQ(slurp(model), before);
  // The same new file spelt two ways: the report wrote over the cage and exited 0.
  const fs::path fresh = scratch() / "fresh.obj";
  fs::remove(fresh);
  EXPECT_EQ(run("generate " + model.string() + " -o " + fresh.string() + " --report " +
                (scratch() / "." / "fresh.obj").string(), &err), 1);
  EXPECT_FALSE(fs::exists(fresh));
}

TEST(Cli, BudgetPicksTheFinalistWithinItAndSaysWhyWhenRefinementIsOff) {
  const std::string hand = cagekit::test::cgal_model("hand.off");
  const fs::path cage = scratch() / "hand-budget.off";
  std::string err;
  // hand's two auto-size finalists: the better E_c had 58 vertices, the other met 45.
  ASSERT_EQ(run("generate " + hand + " -o " + cage.string() + " --max-vertices 45", &err), 0);
  EXPECT_LE(cagekit::load_mesh(cage.string()).V.rows(), 45) << err;
  ASSERT_EQ(run("generate " + hand + " -o " + cage.string() + " --no-refine --max-vertices 20", &err), 0);
  EXPECT_NE(err.find("refinement is off"), std::string::npos) << err;
}

// deform --report says whether the deformed cage folds (issue 18): a mild edit does not; one
// vertex pulled through the far side of the cage makes its faces cross others and turn over.
TEST(Cli, DeformReportSaysWhenTheDeformedCageFolds) {
  const cagekit::Mesh ball = cagekit::test::sphere({0, 0, 0}, 1.0, 2);
  const cagekit::Mesh cage = cagekit::test::sphere({0, 0, 0}, 1.3, 1);
  const fs::path model_path = scratch() / "fold-ball.off", cage_path = scratch() / "fold-cage.off",
                 moved_path = scratch() / "fold-moved.off", out = scratch() / "fold-out.off",
                 report = scratch() / "fold.json";
  cagekit::save_mesh(ball, model_path.string());
  cagekit::save_mesh(cage, cage_path.string());
  auto deform_with = [&](const cagekit::Mesh& moved, std::string* err) {
    cagekit::save_mesh(moved, moved_path.string());
    EXPECT_EQ(run("deform " + model_path.string() + " " + cage_path.string() + " " + moved_path.string() + " -o " +
                      out.string() + " --report " + report.string(),
                  err),
              0);
    return slurp(report);
  };
  cagekit::Mesh mild = cage;
  mild.V.row(0) *= 1.1;  // a little outwards
  std::string err;
  std::string json = deform_with(mild, &err);
  EXPECT_NE(json.find("\"deformed_cage\": {\"self_intersecting\": false, \"intersecting_faces\": [], "
                      "\"inverted_faces\": []}"),
            std::string::npos)
      << json;
  EXPECT_EQ(err.find("folds"), std::string::npos) << err;
  cagekit::Mesh through = cage;
  through.V.row(0) = -1.5 * cage.V.row(0);  // through the centre, out beyond the far side
  json = deform_with(through, &err);
  EXPECT_NE(json.find("\"self_intersecting\": true"), std::string::npos) << json;
  EXPECT_EQ(json.find("\"intersecting_faces\": []"), std::string::npos) << json;
  EXPECT_EQ(json.find("\"inverted_faces\": []"), std::string::npos) << json;
  // Every face around the moved vertex is listed as turned over.
  const size_t from = json.find("\"inverted_faces\": [") + std::string("\"inverted_faces\": [").size();
  std::istringstream list(json.substr(from, json.find(']', from) - from));
  std::set<int> inverted;
  for (std::string id; std::getline(list, id, ',');) inverted.insert(std::stoi(id));
  for (Eigen::Index f = 0; f < cage.F.rows(); ++f)
    if (cage.F(f, 0) == 0 || cage.F(f, 1) == 0 || cage.F(f, 2) == 0) EXPECT_EQ(inverted.count(int(f)), 1u) << "face " << f;
  EXPECT_NE(err.find("the deformed cage folds"), std::string::npos) << err;
}

// A model without faces is caged as a point cloud; the run says so and prints no number for the
// measures that need the model's volume (they printed "nan"). A file with data past its declared
// faces warns that the rest was ignored.
TEST(Cli, PointCloudAndDataPastTheCountsAreSaid) {
  const fs::path points = scratch() / "points.off", cage = scratch() / "points-cage.obj";
  {
    std::ofstream out(points);
    out << "OFF\n8 0 0\n";
    for (int i = 0; i < 8; ++i) out << (i & 1) << " " << ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
  }
  const std::string out_file = (scratch() / "stdout.txt").string();
  const std::string err_file = (scratch() / "stderr.txt").string();
  auto run_out = [&](const std::string& args, std::string* err) {  // as run, keeping the output
    const int status = std::system((std::string(CAGEKIT_CLI) + " " + args + " >" + out_file + " 2>" + err_file).c_str());
    *err = slurp(err_file);
    return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out_file));
  };
  std::string err;
  auto [code, out] = run_out("generate " + points.string() + " -o " + cage.string(), &err);
  ASSERT_EQ(code, 0) << err;
  EXPECT_NE(err.find("has no faces: its points are caged as a point cloud"), std::string::npos) << err;
  EXPECT_NE(out.find("E_c n/a"), std::string::npos) << out;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
  std::tie(code, out) = run_out("evaluate " + points.string() + " " + cage.string(), &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_NE(out.find("volume ratio n/a, S n/a, E_c n/a"), std::string::npos) << out;

  // cow.off with its face count lowered by one: the last face is past the count.
  std::string text = slurp(cow);
  const size_t counts = text.find("5804");
  ASSERT_NE(counts, std::string::npos);
  text.replace(counts, 4, "5803");
  const fs::path short_count = scratch() / "short-count.off";
  std::ofstream(short_count) << text;
  std::tie(code, out) = run_out("generate " + short_count.string() + " -o " + (scratch() / "c.obj").string(), &err);
  EXPECT_NE(err.find("warning: '" + short_count.string() + "' holds more after the 5803 faces"), std::string::npos) << err;
}
