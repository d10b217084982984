// The editor's project file (issue 25): it round-trips the whole state bit for bit, notices a
// changed model, and refuses broken files with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/mesh/mesh_io.hpp"
#include "core/project/project_file.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("cagekit-project-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

Project sample(const std::string& model_path) {
  Project p;
  p.model_path = model_path;
  p.model_hash = file_fingerprint(model_path, &p.model_bytes);
  p.settings.auto_size = false;
  p.settings.voxel_size = 0.0412345678901234;
  p.settings.mu0 = 0.7;
  p.settings.max_vertices = 90;
  p.settings.nef_union = true;
  p.z_up = true;
  p.cage = test::sphere({0.1, 0.2, 0.3}, 1.7, 1);
  p.cage_source = "generated";
  p.green = true;
  p.pose = p.cage->V * 1.1;
  p.pose(3, 0) = 1.0 / 3.0;  // a double that needs 17 digits
  p.animation = CageAnimation(int(p.cage->V.rows()), int(p.cage->F.rows()));
  p.animation.set_key(0.0, p.cage->V);
  p.animation.set_key(1.0 / 3.0, p.pose);
  p.animation.interpolation = Interpolation::Smooth;
  p.view.target = Vec3(0.5, -1, 2);
  p.view.distance = 3.25;
  p.view.yaw = 0.3;
  p.view.pitch = -0.2;
  return p;
}

}  // namespace

TEST(ProjectFile, RoundTripsTheWholeState) {
  const fs::path model = scratch() / "ball.off", file = scratch() / "p.cagekit";
  save_mesh(test::sphere({0, 0, 0}, 1.0, 2), model.string());
  const Project p = sample(model.string());
  save_project(p, file.string());
  const Project q = load_project(file.string());
  EXPECT_TRUE(same_document(p, q));
  EXPECT_TRUE(q.pose == p.pose);  // bit for bit
  EXPECT_EQ(q.view.target, p.view.target);
  EXPECT_EQ(q.view.distance, p.view.distance);
  EXPECT_EQ(q.animation.keys().size(), 2u);
  EXPECT_EQ(q.animation.interpolation, Interpolation::Smooth);
  EXPECT_EQ(model_change(q), "");
  // A change is a different document.
  Project moved = q;
  moved.pose(0, 1) += 1e-12;
  EXPECT_FALSE(same_document(p, moved));
  Project other = q;
  other.settings.max_vertices = 91;
  EXPECT_FALSE(same_document(p, other));
  // No cage yet: no pose or animation either.
  Project bare = p;
  bare.cage.reset();
  bare.pose.resize(0, 3);
  bare.animation = CageAnimation();
  save_project(bare, file.string());
  EXPECT_FALSE(load_project(file.string()).cage.has_value());
}

TEST(ProjectFile, AChangedOrMissingModelIsReported) {
  const fs::path model = scratch() / "changing.off";
  save_mesh(test::sphere({0, 0, 0}, 1.0, 2), model.string());
  const Project p = sample(model.string());
  EXPECT_EQ(model_change(p), "");
  save_mesh(test::sphere({0, 0, 0}, 1.0001, 2), model.string());  // the same size, other bytes
  EXPECT_NE(model_change(p).find("changed since the project was saved"), std::string::npos) << model_change(p);
  fs::remove(model);
  EXPECT_NE(model_change(p).find("missing"), std::string::npos) << model_change(p);
}

TEST(ProjectFile, BrokenFilesAreRefusedWithAMessage) {
  const fs::path model = scratch() / "ball2.off";
  save_mesh(test::sphere({0, 0, 0}, 1.0, 2), model.string());
  const std::string good = project_to_json(sample(model.string()));
  auto refused = [](const std::string& text, const std::string& says) {
    try {
      project_from_json(text, "bad.cagekit");
      ADD_FAILURE() << "accepted: " << says;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("{", "not JSON");
  refused("{\"format\": \"cagekit-animation\"}", "not a cagekit project");
  std::string v2 = good;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  refused(v2, "version 2");
  std::string short_pose = good;
  const size_t pose = short_pose.find("\"pose\": [");
  short_pose.replace(pose, 9, "\"pose\": [[0, 0, 0], ");  // one vertex more
  refused(short_pose, "its pose has");
  std::string bad_face = good;
  const size_t faces = bad_face.find("\"faces\": [");
  const size_t first = bad_face.find('[', faces + 10);
  bad_face.replace(first, 1, "[9999, 0, 1], [");
  refused(bad_face, "names a vertex that does not exist");
}

// Regression (a new user's trial): reopening a project put the saved pose (of 0.5 s) into the key
// at 0 s. The project keeps the time, and a pose the keys give at it is no unsaved change.
TEST(ProjectFile, KeepsTheTimeAndScrubbingIsNoChange) {
  const fs::path model = scratch() / "ball3.off", file = scratch() / "t.cagekit";
  save_mesh(test::sphere({0, 0, 0}, 1.0, 2), model.string());
  Project p = sample(model.string());
  p.animation.interpolation = Interpolation::Linear;
  p.time = 1.0 / 6.0;  // between the keys at 0 and 1/3 s
  p.pose = p.animation.pose_at(p.time);
  save_project(p, file.string());
  const Project q = load_project(file.string());
  EXPECT_EQ(q.time, p.time);
  EXPECT_TRUE(q.pose == q.animation.pose_at(q.time));
  Project scrubbed = q;
  scrubbed.time = 0.3;
  scrubbed.pose = scrubbed.animation.pose_at(scrubbed.time);
  EXPECT_TRUE(same_document(q, scrubbed));
  Project edited = scrubbed;
  edited.pose(0, 0) += 0.01;  // off the keys: an edit to keep
  EXPECT_FALSE(same_document(q, edited));
}
