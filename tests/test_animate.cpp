// Cage animations (issue 17): playback, the file, the glTF and OBJ exports, on a real cage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <tiny_gltf.h>

#include "core/animate/animation_export.hpp"
#include "core/animate/cage_animation.hpp"
#include "core/generate/generate_cage.hpp"
#include "core/mesh/mesh_io.hpp"
#include "test_shapes.hpp"

using namespace cagekit;
using namespace cagekit::test;
namespace fs = std::filesystem;

namespace {

struct Scene {
  Mesh model, cage;
  double diag = 1.0;
};

const Scene& cow() {
  static const Scene s = [] {
    Scene s;
    s.model = load_mesh(cgal_model("cow.off"));
    s.cage = generate_cage(s.model, GenerateOptions{}).cage;
    s.diag = bounding_diagonal(s.model.V);
    return s;
  }();
  return s;
}

// Three poses of the cow's cage: rest, a leg pulled and the whole stretched, a twist.
CageAnimation three_keys(const Scene& s, Interpolation interpolation) {
  CageAnimation a(int(s.cage.V.rows()), int(s.cage.F.rows()));
  a.interpolation = interpolation;
  Points pulled = s.cage.V;
  pulled.row(3) += Eigen::RowVector3d(0.05, 0.08, -0.02);
  pulled.col(0) *= 1.3;
  const Points twisted = transformed(s.cage, rotation(0.0, 0.5, 0.2), Vec3(0.1, 0.0, 0.0)).V;
  a.set_key(0.0, s.cage.V);
  a.set_key(1.5, pulled);
  a.set_key(2.0, twisted);
  return a;
}

fs::path scratch() {
  const fs::path p = fs::temp_directory_path() / "cagekit-test-animate";
  fs::create_directories(p);
  return p;
}

// The glTF's playback at time t (seconds from the first sample): base + sum_j w_j(t) target_j,
// with w linearly interpolated between the sampler's keyframes, as a glTF viewer plays it.
Points gltf_playback(const tinygltf::Model& m, double t) {
  auto floats = [&](int accessor) {
    const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
    const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    const float* p = reinterpret_cast<const float*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
    const int width = a.type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
    return std::vector<float>(p, p + a.count * size_t(width));
  };
  const tinygltf::Primitive& prim = m.meshes[0].primitives[0];
  const std::vector<float> base = floats(prim.attributes.at("POSITION"));
  const tinygltf::AnimationSampler& s = m.animations[0].samplers[0];
  const std::vector<float> input = floats(s.input), output = floats(s.output);
  const size_t targets = prim.targets.size();
  std::vector<double> w(targets, 0.0);
  size_t i = 0;
  while (i + 1 < input.size() && input[i + 1] <= t) ++i;
  const double u = i + 1 < input.size() ? std::clamp((t - input[i]) / (input[i + 1] - input[i]), 0.0, 1.0) : 0.0;
  for (size_t j = 0; j < targets; ++j)
    w[j] = (1.0 - u) * output[i * targets + j] + (i + 1 < input.size() ? u * output[(i + 1) * targets + j] : 0.0);
  Points x(Eigen::Index(base.size() / 3), 3);
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    for (int k = 0; k < 3; ++k) x(r, k) = base[size_t(3 * r + k)];
  for (size_t j = 0; j < targets; ++j) {
    if (w[j] == 0.0) continue;
    const std::vector<float> d = floats(prim.targets[j].at("POSITION"));
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      for (int k = 0; k < 3; ++k) x(r, k) += w[j] * d[size_t(3 * r + k)];
  }
  return x;
}

tinygltf::Model load_glb(const std::string& path) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  return m;
}

double worst(const Points& a, const Points& b) { return (a - b).rowwise().norm().maxCoeff(); }

}  // namespace

TEST(CageAnimation, KeysPlayExactlyAndLinearHalfwayIsTheAveragePose) {
  const Scene& s = cow();
  const CageDeformer d(s.cage, s.model.V);
  const CageAnimation a = three_keys(s, Interpolation::Linear);
  for (const CageKey& k : a.keys()) EXPECT_LT(worst(d.deform(a.pose_at(k.time)), d.deform(k.pose)), 1e-6 * s.diag);
  const Points average = 0.5 * (a.keys()[0].pose + a.keys()[1].pose);
  EXPECT_LT(worst(d.deform(a.pose_at(0.75)), d.deform(average)), 1e-5 * s.diag);
  // Before the first key and after the last: held.
  EXPECT_EQ(a.pose_at(-1.0), a.keys().front().pose);
  EXPECT_EQ(a.pose_at(9.0), a.keys().back().pose);
}

TEST(CageAnimation, SmoothPassesThroughTheKeysAndCurvesBetweenThem) {
  const Scene& s = cow();
  const CageAnimation smooth = three_keys(s, Interpolation::Smooth), linear = three_keys(s, Interpolation::Linear);
  for (const CageKey& k : smooth.keys()) EXPECT_LT((smooth.pose_at(k.time) - k.pose).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((smooth.pose_at(1.0) - linear.pose_at(1.0)).cwiseAbs().maxCoeff(), 1e-4 * s.diag);
  // Continuous through a key (no jump just before and after it).
  EXPECT_LT((smooth.pose_at(1.5 - 1e-6) - smooth.pose_at(1.5 + 1e-6)).cwiseAbs().maxCoeff(), 1e-4 * s.diag);
}

TEST(CageAnimation, RetimedAndDeletedKeysChangePlayback) {
  const Scene& s = cow();
  CageAnimation a = three_keys(s, Interpolation::Linear);
  const Points pulled = a.keys()[1].pose;
  EXPECT_EQ(a.retime_key(1, 1.0), 1);  // 1.5 s -> 1.0 s: the pull is reached earlier
  EXPECT_LT((a.pose_at(1.0) - pulled).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.pose_at(0.5) - 0.5 * (s.cage.V + pulled)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(a.retime_key(1, 2.0), Error);  // onto another key: refused, nothing changes
  EXPECT_EQ(a.keys().size(), 3u);
  a.remove_key(1);
  EXPECT_LT((a.pose_at(1.0) - 0.5 * (a.keys()[0].pose + a.keys()[1].pose)).cwiseAbs().maxCoeff(), 1e-12);
  // Setting a key at an existing time replaces its pose.
  EXPECT_EQ(a.set_key(2.0, pulled), 1);
  EXPECT_EQ(a.keys().size(), 2u);
  EXPECT_EQ(a.keys()[1].pose, pulled);
  EXPECT_THROW(a.set_key(3.0, Points::Zero(5, 3)), Error);  // another vertex count
}

TEST(CageAnimation, FileRoundTripsAndBadFilesAreRefused) {
  const Scene& s = cow();
  const CageAnimation a = three_keys(s, Interpolation::Smooth);
  const int nv = int(s.cage.V.rows()), nf = int(s.cage.F.rows());
  const fs::path file = scratch() / "anim.json";
  save_animation(a, file.string());
  const CageAnimation b = load_animation(file.string(), nv, nf);
  ASSERT_EQ(b.keys().size(), a.keys().size());
  EXPECT_EQ(b.interpolation, Interpolation::Smooth);
  for (size_t k = 0; k < a.keys().size(); ++k) {
    EXPECT_EQ(b.keys()[k].time, a.keys()[k].time);
    EXPECT_EQ(b.keys()[k].pose, a.keys()[k].pose);  // 17 digits: the same doubles
  }
  // Equality is what tells the editor the keys are saved: the file's keys are, a changed one is not.
  EXPECT_TRUE(b == a);
  CageAnimation changed = b;
  Points pose = changed.keys()[1].pose;
  pose(0, 0) = std::nextafter(pose(0, 0), 1e300);
  changed.set_key(changed.keys()[1].time, pose);
  EXPECT_TRUE(changed != a);
  changed.interpolation = Interpolation::Linear;
  changed.set_key(changed.keys()[1].time, a.keys()[1].pose);
  EXPECT_TRUE(changed != a);  // the interpolation differs
  EXPECT_TRUE(CageAnimation(nv, nf) != CageAnimation(nv + 1, nf));
  const std::string good = animation_to_json(a);
  auto refused = [&](const std::string& text, const std::string& says, int vertices, int faces) {
    try {
      animation_from_json(text, "bad.json", vertices, faces);
      ADD_FAILURE() << "accepted: " << says;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused(good.substr(0, good.size() / 2), "not JSON", nv, nf);
  refused("{\"format\": \"something\"}", "not a cagekit animation", nv, nf);
  refused(good, "this cage has", nv + 1, nf);
  std::string swapped = good;  // the second key's time before the first's
  swapped.replace(swapped.find("\"time\": 1.5"), 11, "\"time\": -1.0");
  refused(swapped, "does not come after", nv, nf);
  std::string short_key = good;  // a key with one position fewer
  const size_t first = short_key.find("\"positions\": [[") + 14;
  short_key.erase(first, short_key.find("], [", first) + 3 - first);
  refused(short_key, "positions, the cage", nv, nf);
  EXPECT_THROW(load_animation((scratch() / "missing.json").string()), Error);
}

TEST(AnimationExport, GlbOfLinearMvcKeysReproducesThePlayback) {
  const Scene& s = cow();
  const CageDeformer d(s.cage, s.model.V);
  const CageAnimation a = three_keys(s, Interpolation::Linear);
  const fs::path glb = scratch() / "linear.glb";
  const AnimationExport e = export_glb(s.model, d, a, 24.0, glb.string());
  EXPECT_TRUE(e.exact);
  EXPECT_EQ(e.morph_targets, 3);
  EXPECT_GT(e.bytes, 0);
  const tinygltf::Model m = load_glb(glb.string());
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_EQ(m.animations[0].channels[0].target_path, "weights");
  for (double t : {0.0, 0.4, 1.5, 1.7, 2.0})  // keys and between them
    EXPECT_LT(worst(gltf_playback(m, t - a.start()), d.deform(a.pose_at(t))), 1e-5 * s.diag) << t;
  EXPECT_LT(e.max_error, 1e-5);
}

TEST(AnimationExport, SmoothOrGreenIsBakedPerFrameWithItsErrorReported) {
  const Scene& s = cow();
  BindOptions green;
  green.coordinates = Coordinates::Green;
  const CageDeformer d(s.cage, s.model.V, green);
  const CageAnimation a = three_keys(s, Interpolation::Smooth);
  const fs::path glb = scratch() / "smooth.glb";
  const AnimationExport e = export_glb(s.model, d, a, 10.0, glb.string());
  EXPECT_FALSE(e.exact);
  EXPECT_EQ(e.frames, int(frame_times(a, 10.0).size()));
  EXPECT_EQ(e.frames, 21);  // 0 to 2 s at 10 fps
  const tinygltf::Model m = load_glb(glb.string());
  for (double t : frame_times(a, 10.0))
    EXPECT_LT(worst(gltf_playback(m, t - a.start()), d.deform(a.pose_at(t))), 1e-5 * s.diag) << t;
  // The reported error is what playback shows halfway between two frames.
  const double mid = 0.05 * 25;
  const double err = worst(gltf_playback(m, mid), d.deform(a.pose_at(mid))) / s.diag;
  EXPECT_LE(err, e.max_error + 1e-6);
  EXPECT_GT(e.max_error, 0.0);
}

TEST(AnimationExport, ObjFramesAreTheDeformationAtEachFrame) {
  const Scene& s = cow();
  const CageDeformer d(s.cage, s.model.V);
  const CageAnimation a = three_keys(s, Interpolation::Linear);
  const fs::path folder = scratch() / "frames";
  fs::remove_all(folder);
  const AnimationExport e = export_obj_frames(s.model, d, a, 4.0, folder.string(), true);
  EXPECT_EQ(e.frames, 9);  // 0, 0.25, ..., 2
  EXPECT_TRUE(fs::exists(folder / "frame_0008.obj"));
  EXPECT_FALSE(fs::exists(folder / "frame_0009.obj"));
  EXPECT_TRUE(fs::exists(folder / "cage_0004.obj"));
  const Mesh f3 = load_mesh((folder / "frame_0003.obj").string());
  EXPECT_EQ(f3.F, s.model.F);
  EXPECT_LT(worst(f3.V, d.deform(a.pose_at(0.75))), 1e-6 * s.diag);
  // A span that is not a whole number of frames still ends on the last key.
  CageAnimation odd = three_keys(s, Interpolation::Linear);
  odd.retime_key(2, 2.1);
  const std::vector<double> t = frame_times(odd, 4.0);
  ASSERT_EQ(t.size(), 10u);  // 0, 0.25, ..., 2, then 2.1
  EXPECT_DOUBLE_EQ(t.back(), 2.1);
  EXPECT_NEAR(t[8], 2.0, 1e-12);
  EXPECT_THROW(export_obj_frames(s.model, d, CageAnimation(int(s.cage.V.rows()), int(s.cage.F.rows())), 4.0,
                                 folder.string()),
               Error);  // no keys
}

// Issue 25: interpolation per key. A constant segment holds its first key's pose, a linear one
// blends, a smooth one passes through the keys; the file keeps each key's own; the .glb of a
// constant segment is baked (not exact) and plays the held pose.
TEST(CageAnimation, EachKeyMayHaveItsOwnInterpolation) {
  const Scene& s = cow();
  CageAnimation a = three_keys(s, Interpolation::Linear);
  const auto& k = a.keys();
  ASSERT_EQ(k.size(), 3u);
  a.set_key_interpolation(0, Interpolation::Constant);
  const double mid0 = 0.5 * (k[0].time + k[1].time), mid1 = 0.5 * (k[1].time + k[2].time);
  EXPECT_TRUE(a.pose_at(mid0) == k[0].pose);                                            // held
  EXPECT_LT((a.pose_at(mid1) - 0.5 * (k[1].pose + k[2].pose)).cwiseAbs().maxCoeff(), 1e-12);  // linear (the default)
  EXPECT_TRUE(a.pose_at(k[1].time) == k[1].pose);
  EXPECT_FALSE(a.all_linear());
  a.set_key_interpolation(1, Interpolation::Smooth);
  EXPECT_GT((a.pose_at(mid1) - 0.5 * (k[1].pose + k[2].pose)).cwiseAbs().maxCoeff(), 1e-9);  // curves
  // Retiming keeps a key's interpolation; the file keeps every key's.
  CageAnimation moved = a;
  moved.retime_key(0, k[0].time - 0.25);
  EXPECT_EQ(moved.segment_interpolation(0), Interpolation::Constant);
  const CageAnimation back = animation_from_json(animation_to_json(a), "a.json", a.cage_vertices(), a.cage_faces());
  EXPECT_TRUE(back == a);
  EXPECT_EQ(back.segment_interpolation(0), Interpolation::Constant);
  EXPECT_EQ(back.segment_interpolation(1), Interpolation::Smooth);
  EXPECT_THROW(interpolation_from_name("cubic"), Error);
  // A constant stretch cannot be a linear blend of targets: the export bakes it.
  const fs::path glb = scratch() / "constant.glb";
  const CageDeformer d(s.cage, s.model.V);
  const AnimationExport e = export_glb(s.model, d, a, 24.0, glb.string());
  EXPECT_FALSE(e.exact);
  EXPECT_GT(e.frames, int(a.keys().size()));
}
