#include "core/edit/edit_script.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace cagekit {
namespace {

using Kind = EditOp::Kind;

constexpr std::pair<Kind, const char*> kNames[] = {
    {Kind::Move, "move"},
    {Kind::SplitEdge, "split_edge"},
    {Kind::SubdivideFace, "subdivide_face"},
    {Kind::CollapseEdge, "collapse_edge"},
    {Kind::DeleteVertex, "delete_vertex"},
    {Kind::FlipEdge, "flip_edge"},
};

int corners(Kind k) {
  switch (k) {
    case Kind::Move:
    case Kind::DeleteVertex: return 1;
    case Kind::SubdivideFace: return 3;
    default: return 2;
  }
}

EditResult apply_plain(const Mesh& cage, const EditOp& op) {
  switch (op.kind) {
    case Kind::Move: return move_vertex(cage, op.v[0], op.to);
    case Kind::SplitEdge: return split_edge(cage, op.v[0], op.v[1]);
    case Kind::SubdivideFace: return subdivide_face(cage, op.v[0], op.v[1], op.v[2]);
    case Kind::CollapseEdge: return collapse_edge(cage, op.v[0], op.v[1]);
    case Kind::DeleteVertex: return delete_vertex(cage, op.v[0]);
    case Kind::FlipEdge: return flip_edge(cage, op.v[0], op.v[1]);
  }
  throw Error("unknown edit");
}

}  // namespace

const char* edit_op_name(Kind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::vector<EditOp> parse_edit_ops(const std::string& text, const std::string& shown) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error("cannot read '" + shown + "': not JSON (" + e.what() + ")");
  }
  if (!j.is_array()) throw Error("cannot read '" + shown + "': it must be a JSON array of ops");
  std::vector<EditOp> ops;
  for (size_t n = 0; n < j.size(); ++n) {
    const nlohmann::json& o = j[n];
    auto bad = [&](const std::string& why) {
      return Error("'" + shown + "', op " + std::to_string(n + 1) + ": " + why);
    };
    if (!o.is_object() || !o.contains("op") || !o["op"].is_string()) throw bad("an op is an object with an \"op\" name");
    const std::string name = o["op"];
    EditOp op;
    const auto it = std::find_if(std::begin(kNames), std::end(kNames), [&](const auto& k) { return name == k.second; });
    if (it == std::end(kNames))
      throw bad("unknown op '" + name + "' (move, split_edge, subdivide_face, collapse_edge, delete_vertex, flip_edge)");
    op.kind = it->first;
    const int count = corners(op.kind);
    const char* field = count == 1 ? "vertex" : count == 2 ? "edge" : "face";
    for (const auto& [key, value] : o.items())  // a misspelt field was silently ignored
      if (key != "op" && key != field && !(op.kind == Kind::Move && key == "to"))
        throw bad(name + " takes \"" + field + "\"" + (op.kind == Kind::Move ? " and \"to\"" : "") + ", not \"" + key + "\"");
    if (!o.contains(field)) throw bad(name + " needs \"" + field + "\"");
    const nlohmann::json& f = o[field];
    auto index = [&](const nlohmann::json& v) {
      if (!v.is_number_integer()) throw bad(std::string("\"") + field + "\" takes vertex numbers (whole numbers)");
      const int64_t i = v.get<int64_t>();
      if (i < 0 || i > int64_t(1) << 30) throw bad(name + ": vertex " + std::to_string(i) + " does not exist");
      return int(i);
    };
    if (count == 1) op.v[0] = index(f);
    else {
      if (!f.is_array() || int(f.size()) != count)
        throw bad(std::string("\"") + field + "\" is a list of " + std::to_string(count) + " vertex numbers");
      for (int k = 0; k < count; ++k) op.v[size_t(k)] = index(f[size_t(k)]);
      for (int a = 0; a < count; ++a)
        for (int b = a + 1; b < count; ++b)
          if (op.v[size_t(a)] == op.v[size_t(b)]) throw bad(std::string("the ") + field + " names a vertex twice");
    }
    if (op.kind == Kind::Move) {
      if (!o.contains("to") || !o["to"].is_array() || o["to"].size() != 3) throw bad("move needs \"to\": [x, y, z]");
      for (int k = 0; k < 3; ++k) {
        const nlohmann::json& x = o["to"][size_t(k)];
        if (!x.is_number() || !std::isfinite(x.get<double>())) throw bad("\"to\" takes three finite numbers");
        op.to[k] = x.get<double>();
      }
    }
    ops.push_back(op);
  }
  return ops;
}

EditResult apply_edit_op(const Mesh& cage, const EditOp& op, const std::optional<MirrorPlane>& mirror, double tolerance,
                         bool* mirrored) {
  if (mirrored) *mirrored = false;
  EditResult first = apply_plain(cage, op);
  if (!mirror) return first;
  const std::vector<int> partner = mirror_partners(cage.V, *mirror, tolerance);
  const int count = corners(op.kind);
  EditOp image = op;
  for (int k = 0; k < count; ++k) {
    const int p = partner[size_t(op.v[size_t(k)])];
    if (p < 0) return first;  // a corner without a partner: nothing to mirror
    image.v[size_t(k)] = p;
  }
  // The same element (its image is itself: on or across the plane) is edited once.
  std::array<int, 3> a = op.v, b = image.v;
  std::sort(a.begin(), a.begin() + count);
  std::sort(b.begin(), b.begin() + count);
  if (a == b) return first;
  for (int k = 0; k < count; ++k) {
    const int renumbered = first.map.new_of_old[size_t(image.v[size_t(k)])];
    if (renumbered < 0) return first;  // the op removed it (a collapse of the partner's edge)
    image.v[size_t(k)] = renumbered;
  }
  if (op.kind == Kind::Move) image.to = mirror->reflect(op.to);
  EditResult second;
  try {
    second = apply_plain(first.cage, image);
  } catch (const EditRefused& e) {
    throw EditRefused(std::string("its mirror image (") + edit_op_name(op.kind) + " of the partner) is refused: " +
                          e.what(),
                      false);
  }
  if (mirrored) *mirrored = true;
  return {std::move(second.cage), compose(first.map, second.map)};
}

}  // namespace cagekit
