// Reading and writing meshes (OBJ, OFF, PLY, STL) with our own readers and writers: each file is
// read once, numbers with std::from_chars (exact doubles at hundreds of MB/s); OpenMesh's readers
// read ASCII as float, slowly, and reserved what a corrupt header declared.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace cagekit {

// Reads a mesh: ASCII OFF (and COFF, NOFF, ...), OBJ, PLY (ASCII or binary) and STL (ASCII or
// binary, corners at one position merged into a vertex). Polygons are fan-triangulated; a file
// with vertices and no faces is a point cloud. The vertices and faces are the file's, in its
// order (STL: in the order positions first appear). Throws Error (one line: file name and
// problem) for a missing, unreadable, empty, truncated, corrupt or unsupported file, an unknown
// extension, NaN or infinite coordinates, coordinates beyond 1e150, and face indices out of
// range; memory is reserved only for what the file's size can hold. Triangles with a repeated
// vertex are dropped (they bound no area). Safe to call from several threads.
// `progress`, if given, is called now and then with the fraction read, 1 last, from the calling
// thread; returning false stops the reading (load_mesh then throws Cancelled).
using LoadProgress = std::function<bool(double fraction)>;
// `warnings`, if given, gets a sentence for each thing read that looks wrong but is no reason to
// refuse the file (data after the elements its header declares: ignored, as other readers do).
Mesh load_mesh(const std::string& path, const LoadProgress& progress = {}, std::vector<std::string>* warnings = nullptr);

// The refusals load_mesh makes before reading: a missing file, a folder, an unknown extension,
// an unreadable or empty file (Error, the same message). Lets a caller refuse at once what it
// then reads in the background.
void check_mesh_file(const std::string& path);

// Writes a triangle mesh; the format follows the extension (.obj .off .ply .stl, any case).
// The file is written to a temporary sibling and renamed into place, so a failure (bad path,
// full disk) never leaves a half-written file where `path` was. Throws Error on failure.
// Vertex order and faces are kept, manifold or not. OBJ, OFF and PLY are ASCII with 17 digits
// (doubles round-trip); STL is binary, float by the format.
void save_mesh(const Mesh& mesh, const std::string& path);

// True when the extension is one save_mesh/load_mesh understands.
bool is_supported_mesh_extension(const std::string& path);

// Writes `text` to `path` atomically (temporary sibling + rename). Throws Error on failure, and
// for a folder. A symbolic link stays one: its target is written.
void write_file_atomically(const std::string& path, const std::string& text);
// The file that writing `path` replaces: absolute, normalised, through a chain of symbolic
// links (a link stays one; its final target is written).
std::string file_written_by(const std::string& path);
// `a` and `b` name one file, existing or not (spelt differently, or through links).
bool same_file(const std::string& a, const std::string& b);
// Throws the error write_file_atomically would give when `path`'s folder is missing or not
// writable (by creating and removing a temporary sibling): lets a tool refuse before long work.
void check_writable(const std::string& path);

}  // namespace cagekit
