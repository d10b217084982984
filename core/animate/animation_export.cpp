#include "core/animate/animation_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include <tiny_gltf.h>

#include "core/mesh/mesh_io.hpp"

namespace cagekit {
namespace {

void check_exportable(const Mesh& model, const CageDeformer& deformer, const CageAnimation& animation, double fps) {
  if (animation.empty()) throw Error("the animation has no keys: insert at least one");
  if (model.F.rows() == 0) throw Error("the model has no faces to animate");
  if (animation.cage_vertices() != deformer.cage_vertices())
    throw Error("the animation moves a cage of " + std::to_string(animation.cage_vertices()) +
                " vertices, the model is bound to one of " + std::to_string(deformer.cage_vertices()));
  if (!(fps > 0.0) || fps > 1000.0) throw Error("frames per second must be above 0 and at most 1000");
}

Points deformed_at(const CageDeformer& deformer, const CageAnimation& animation, double time) {
  return deformer.deform(animation.pose_at(time));
}

// Appends the bytes of `values` to the buffer (4-byte aligned) and a view of them; returns the view.
template <class T>
int add_view(tinygltf::Model& m, const std::vector<T>& values, int target) {
  std::vector<unsigned char>& data = m.buffers[0].data;
  while (data.size() % 4) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  m.bufferViews.push_back(view);
  return int(m.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, size_t count, std::vector<double> min = {},
                 std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

// A VEC3 float accessor of `p` (rows), with its bounds (glTF requires them for positions).
int add_positions(tinygltf::Model& m, const Points& p) {
  std::vector<float> v(size_t(p.rows()) * 3);
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      const float x = float(p(i, k));
      v[size_t(3 * i + k)] = x;
      lo[size_t(k)] = std::min(lo[size_t(k)], double(x)), hi[size_t(k)] = std::max(hi[size_t(k)], double(x));
    }
  return add_accessor(m, add_view(m, v, TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                      TINYGLTF_TYPE_VEC3, size_t(p.rows()), lo, hi);
}

}  // namespace

int64_t frame_count(const CageAnimation& animation, double fps) {
  if (animation.empty() || !(fps > 0.0)) return 0;
  const double whole = std::floor((animation.end() - animation.start()) * fps + 1e-9);
  if (!(whole < 1e15)) return std::numeric_limits<int64_t>::max();
  const int64_t frames = int64_t(whole) + 1;
  return frames + (animation.start() + double(frames - 1) / fps < animation.end() - 1e-9 ? 1 : 0);
}

void check_export_size(const CageAnimation& animation, double fps, int64_t model_vertices, int64_t model_faces,
                       bool glb, bool exact, const std::string& folder) {
  const int64_t frames = frame_count(animation, fps);
  const double span = animation.end() - animation.start();
  auto gb = [](double bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g GB", bytes / 1e9);
    return std::string(buf);
  };
  if (frames > kMaxExportFrames && !(glb && exact))
    throw Error("the animation spans " + std::to_string(span) + " s: at " + std::to_string(fps) + " fps that is " +
                (frames == std::numeric_limits<int64_t>::max() ? std::string("too many") : std::to_string(frames)) +
                " frames, more than the " + std::to_string(kMaxExportFrames) +
                " an export takes; lower the frame rate or the keys' times");
  if (glb) {
    // Positions as float per sample, and a weight per sample and target in the animation.
    const double samples = exact ? double(animation.keys().size()) : double(frames);
    const double bytes = samples * double(model_vertices) * 12.0 + samples * samples * 4.0 + double(model_faces) * 12.0;
    if (bytes > 2147483648.0)
      throw Error("the .glb would take about " + gb(bytes) + " (" + std::to_string(int64_t(samples)) +
                  " morph targets of " + std::to_string(model_vertices) +
                  " vertices), more than 2 GB; lower the frame rate, shorten the animation, or export OBJ frames");
    return;
  }
  // An OBJ frame: about 36 bytes a vertex line, 22 a face line.
  const double bytes = double(frames) * (double(model_vertices) * 36.0 + double(model_faces) * 22.0);
  std::error_code ec;
  std::filesystem::path at = folder.empty() ? std::filesystem::path(".") : std::filesystem::path(folder);
  while (!at.empty() && !std::filesystem::exists(at, ec)) at = at.parent_path();
  const std::filesystem::space_info space = std::filesystem::space(at.empty() ? "." : at, ec);
  if (!ec && bytes > double(space.available))
    throw Error("the " + std::to_string(frames) + " OBJ frames would take about " + gb(bytes) + ", the disk has " +
                gb(double(space.available)) + " free; lower the frame rate or shorten the animation");
}

std::vector<double> frame_times(const CageAnimation& animation, double fps) {
  std::vector<double> times;
  if (animation.empty() || !(fps > 0.0)) return times;
  const long frames = long(std::floor((animation.end() - animation.start()) * fps + 1e-9)) + 1;
  for (long f = 0; f < frames; ++f) times.push_back(animation.start() + double(f) / fps);
  if (times.back() < animation.end() - 1e-9) times.push_back(animation.end());  // the last key too
  return times;
}

AnimationExport export_glb(const Mesh& model, const CageDeformer& deformer, const CageAnimation& animation, double fps,
                           const std::string& path) {
  check_exportable(model, deformer, animation, fps);
  AnimationExport out;
  out.exact = deformer.coordinates() == Coordinates::MeanValue && animation.all_linear();
  check_export_size(animation, fps, model.V.rows(), model.F.rows(), true, out.exact);
  std::vector<double> times;
  if (out.exact)
    for (const CageKey& k : animation.keys()) times.push_back(k.time);
  else
    times = frame_times(animation, fps);
  std::vector<Points> frames;
  for (double t : times) frames.push_back(deformed_at(deformer, animation, t));
  // Halfway between samples glTF blends the two neighbours linearly: how far that is from the
  // deformation there.
  const double diag = std::max(bounding_diagonal(model.V), 1e-300);
  for (size_t i = 0; i + 1 < times.size(); ++i) {
    const Points played = 0.5 * (frames[i] + frames[i + 1]);
    const Points truth = deformed_at(deformer, animation, 0.5 * (times[i] + times[i + 1]));
    out.max_error = std::max(out.max_error, (played - truth).rowwise().norm().maxCoeff() / diag);
  }

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "cagekit";
  m.buffers.resize(1);
  std::vector<uint32_t> indices;
  for (Eigen::Index f = 0; f < model.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices.push_back(uint32_t(model.F(f, k)));
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.indices = add_accessor(m, add_view(m, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
  prim.attributes["POSITION"] = add_positions(m, model.V);
  for (const Points& frame : frames) prim.targets.push_back({{"POSITION", add_positions(m, frame - model.V)}});
  tinygltf::Mesh mesh;
  mesh.name = "model";
  mesh.primitives.push_back(prim);
  mesh.weights.assign(frames.size(), 0.0);
  mesh.weights[0] = 1.0;  // a viewer without animation shows the first sample
  m.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = "model";
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  // One animation: at sample i, weight 1 on target i and 0 elsewhere, blended linearly between.
  const double t0 = times.front();
  std::vector<float> input, weights;
  for (size_t i = 0; i < times.size(); ++i) {
    input.push_back(float(times[i] - t0));
    for (size_t j = 0; j < times.size(); ++j) weights.push_back(i == j ? 1.0f : 0.0f);
  }
  tinygltf::AnimationSampler sampler;
  sampler.input = add_accessor(m, add_view(m, input, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                               input.size(), {double(input.front())}, {double(input.back())});
  sampler.output =
      add_accessor(m, add_view(m, weights, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, weights.size());
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  tinygltf::Animation anim;
  anim.name = "cage animation";
  anim.samplers.push_back(sampler);
  anim.channels.push_back(channel);
  m.animations.push_back(anim);

  out.frames = int(times.size());
  out.morph_targets = int(frames.size());
  // Written next to the target, then renamed over it: a failure leaves the old file whole.
  const std::string tmp = path + ".part";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&m, tmp, true, true, false, true)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error("cannot write '" + path + "': the glTF writer failed (is the folder writable?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error("cannot write '" + path + "': " + ec.message());
  }
  out.bytes = int64_t(std::filesystem::file_size(path, ec));
  return out;
}

AnimationExport export_obj_frames(const Mesh& model, const CageDeformer& deformer, const CageAnimation& animation,
                                  double fps, const std::string& folder, bool cage_frames) {
  check_exportable(model, deformer, animation, fps);
  check_export_size(animation, fps, model.V.rows(), model.F.rows(), false, false, folder);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder, ec)) throw Error("cannot write to '" + folder + "': not a folder");
  AnimationExport out;
  Mesh frame = model, cage = deformer.rest_cage();
  const std::vector<double> times = frame_times(animation, fps);
  for (size_t f = 0; f < times.size(); ++f) {
    char name[32];
    const Points pose = animation.pose_at(times[f]);
    frame.V = deformer.deform(pose);
    std::snprintf(name, sizeof name, "frame_%04zu.obj", f);
    const std::string p = (std::filesystem::path(folder) / name).string();
    save_mesh(frame, p);
    out.bytes += int64_t(std::filesystem::file_size(p, ec));
    if (cage_frames) {
      cage.V = pose;
      std::snprintf(name, sizeof name, "cage_%04zu.obj", f);
      const std::string c = (std::filesystem::path(folder) / name).string();
      save_mesh(cage, c);
      out.bytes += int64_t(std::filesystem::file_size(c, ec));
    }
  }
  out.frames = int(times.size());
  return out;
}

}  // namespace cagekit
