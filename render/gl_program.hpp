// A linked OpenGL program from two embedded shaders, with uniform setters.
// Needs a current OpenGL 3.3 core context on the calling thread (the UI thread).
#pragma once
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <string>

namespace cagekit::render {

class Program {
 public:
  Program() = default;
  // Compiles and links the embedded shaders; throws std::runtime_error with the driver's log.
  Program(const char* vertex_name, const char* fragment_name);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  Program& operator=(Program&& o) noexcept;

  void use() const { glUseProgram(id_); }
  GLint location(const char* name) const { return glGetUniformLocation(id_, name); }
  void set(const char* name, int v) const { glUniform1i(location(name), v); }
  void set(const char* name, float v) const { glUniform1f(location(name), v); }
  void set(const char* name, const glm::vec2& v) const { glUniform2fv(location(name), 1, &v[0]); }
  void set(const char* name, const glm::vec3& v) const { glUniform3fv(location(name), 1, &v[0]); }
  void set(const char* name, const glm::vec4& v) const { glUniform4fv(location(name), 1, &v[0]); }
  void set(const char* name, const glm::mat3& m) const { glUniformMatrix3fv(location(name), 1, GL_FALSE, &m[0][0]); }
  void set(const char* name, const glm::mat4& m) const { glUniformMatrix4fv(location(name), 1, GL_FALSE, &m[0][0]); }

 private:
  GLuint id_ = 0;
};

}  // namespace cagekit::render
