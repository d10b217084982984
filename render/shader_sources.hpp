// Shader sources built into the binary from shaders/*.glsl (see embed_shaders.cmake).
#pragma once

namespace cagekit::render {

// Source of the embedded shader file `name` (e.g. "mesh.vert.glsl"), or nullptr if unknown.
const char* shader_source(const char* name);

}  // namespace cagekit::render
